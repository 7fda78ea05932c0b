// uPlot plugins the charts share: shaded task windows, event markers on the time axis,
// horizontal limit lines, and the playback cursor (moved without redrawing the chart).
"use strict";

/** Shades each window {from, to, color} under the series, with the task's name on top. */
function windowsPlugin(windows) {
  return {
    hooks: {
      drawClear: [
        (u) => {
          const ctx = u.ctx;
          const { left, top, width, height } = u.bbox;
          ctx.save();
          ctx.beginPath();
          ctx.rect(left, top, width, height);
          ctx.clip();
          for (const w of windows) {
            const x0 = u.valToPos(w.from, "x", true);
            const x1 = Number.isFinite(w.to) ? u.valToPos(w.to, "x", true) : left + width;
            ctx.fillStyle = withAlpha(w.color, 0.1);
            ctx.fillRect(x0, top, x1 - x0, height);
            ctx.strokeStyle = withAlpha(w.color, 0.6);
            ctx.lineWidth = 1;
            ctx.setLineDash([4, 3]);
            ctx.beginPath();
            ctx.moveTo(x0, top);
            ctx.lineTo(x0, top + height);
            ctx.moveTo(x1, top);
            ctx.lineTo(x1, top + height);
            ctx.stroke();
            ctx.setLineDash([]);
            if (w.label) {
              ctx.fillStyle = w.color;
              ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
              ctx.textBaseline = "top";
              ctx.fillText(w.label, x0 + 3 * devicePixelRatio, top + 2 * devicePixelRatio + (w.row || 0) * 12 * devicePixelRatio);
            }
          }
          ctx.restore();
        },
      ],
    },
  };
}

/** Vertical markers at the events' times (a band for a run of steps). */
function eventsPlugin(groups) {
  return {
    hooks: {
      draw: [
        (u) => {
          const ctx = u.ctx;
          const { top, height } = u.bbox;
          ctx.save();
          for (const g of groups) {
            const x0 = u.valToPos(g.time, "x", true);
            const x1 = u.valToPos(g.end, "x", true);
            ctx.strokeStyle = eventColor(g);
            ctx.fillStyle = withAlpha(eventColor(g), 0.25);
            if (x1 - x0 > 2) ctx.fillRect(x0, top, x1 - x0, height);
            ctx.lineWidth = 1.5 * devicePixelRatio;
            ctx.beginPath();
            ctx.moveTo(x0, top);
            ctx.lineTo(x0, top + height);
            ctx.stroke();
            // A small triangle on the time axis.
            ctx.fillStyle = eventColor(g);
            ctx.beginPath();
            ctx.moveTo(x0, top + height);
            ctx.lineTo(x0 - 4 * devicePixelRatio, top + height + 6 * devicePixelRatio);
            ctx.lineTo(x0 + 4 * devicePixelRatio, top + height + 6 * devicePixelRatio);
            ctx.closePath();
            ctx.fill();
          }
          ctx.restore();
        },
      ],
    },
  };
}

/** Horizontal lines {value, color, label, scale} (limits, zero). */
function limitsPlugin(lines) {
  return {
    hooks: {
      draw: [
        (u) => {
          const ctx = u.ctx;
          const { left, width } = u.bbox;
          ctx.save();
          for (const line of lines) {
            if (line.value === null || !Number.isFinite(line.value)) continue;
            const y = u.valToPos(line.value, line.scale || "y", true);
            if (y < u.bbox.top || y > u.bbox.top + u.bbox.height) continue;
            ctx.strokeStyle = line.color;
            ctx.lineWidth = 1.5 * devicePixelRatio;
            ctx.setLineDash(line.dash || [6, 4]);
            ctx.beginPath();
            ctx.moveTo(left, y);
            ctx.lineTo(left + width, y);
            ctx.stroke();
            ctx.setLineDash([]);
            if (line.label) {
              ctx.fillStyle = line.color;
              ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
              ctx.textAlign = "right";
              ctx.textBaseline = "bottom";
              ctx.fillText(line.label, left + width - 4 * devicePixelRatio, y - 2 * devicePixelRatio);
            }
          }
          ctx.restore();
        },
      ],
    },
  };
}

/** The animation's time as a line over the plot; a click on the plot moves the animation. */
function playheadPlugin(playback) {
  return {
    hooks: {
      init: [
        (u) => {
          const head = document.createElement("div");
          head.className = "playhead";
          u.over.appendChild(head);
          const place = () => {
            const x = u.valToPos(playback.time, "x");
            head.style.transform = `translateX(${x}px)`;
            head.hidden = !(x >= 0 && x <= u.over.clientWidth);
          };
          u.cbfstlPlacePlayhead = place;
          playback.onChange(place);
          let downX = null;
          u.over.addEventListener("mousedown", (e) => {
            downX = e.clientX;
          }, true);
          u.over.addEventListener("click", (e) => {
            // A click, not the end of a drag-to-zoom.
            if (downX !== null && Math.abs(e.clientX - downX) < 3) {
              const box = u.over.getBoundingClientRect();
              playback.setTime(u.posToVal(e.clientX - box.left, "x"));
            }
            downX = null;
          });
        },
      ],
      ready: [(u) => u.cbfstlPlacePlayhead()],
      setSize: [(u) => u.cbfstlPlacePlayhead && u.cbfstlPlacePlayhead()],
      setScale: [(u, key) => key === "x" && u.cbfstlPlacePlayhead && u.cbfstlPlacePlayhead()],
    },
  };
}
