// uPlot plugins the charts share: shaded task windows with their names above the plot, shaded
// bands of values, event markers on the time axis, horizontal limit lines, and the playback
// cursor (moved without redrawing the chart). The labels of one chart share one LabelLayout,
// which the browser test reads back (u.cbfstlLabels, u.cbfstlLimits, u.cbfstlBands).
"use strict";

const LABEL_FONT_PX = 11; // chart labels [CSS px]
const WINDOW_ROW_PX = 13; // one row of task names above a chart [CSS px]

/** Starts each drawing of a chart with an empty label layout, for the plugins after it. */
function labelLayoutPlugin() {
  return {
    hooks: {
      drawClear: [
        (u) => {
          u.cbfstlLabels = new LabelLayout();
          u.cbfstlLimits = [];
          u.cbfstlBands = [];
        },
      ],
    },
  };
}

let measureContext = null;
/** A label's width at the chart font [CSS px]. */
function labelWidth(text) {
  measureContext = measureContext || document.createElement("canvas").getContext("2d");
  measureContext.font = `${LABEL_FONT_PX}px system-ui, sans-serif`;
  return Math.ceil(measureContext.measureText(text).width);
}

/**
 * Where the window names go, in rows above the plot (CSS px from the plot's left edge, `xOf`
 * maps a time there): each at its window's start, in the first row where it meets no name
 * before it; a name that would start inside an earlier one follows it in the same row while
 * it still fits in its own window (task2 and task3 with one window read "task2 task3").
 */
function windowLabelRows(windows, xOf, width) {
  const gap = 6;
  const rowEnds = [];
  const placed = [];
  const ordered = windows.filter((w) => w.label).sort((a, b) => a.from - b.from);
  for (const w of ordered) {
    const x0 = xOf(w.from);
    const x1 = Number.isFinite(w.to) ? xOf(w.to) : width;
    if (x1 < 0 || x0 > width) continue;
    const textWidth = labelWidth(w.label);
    const start = Math.min(Math.max(x0, 0) + 3, Math.max(0, width - textWidth));
    let row = rowEnds.findIndex((end) => end + gap <= start);
    let x = start;
    if (row < 0) {
      row = rowEnds.findIndex((end) => end + gap + textWidth <= Math.min(x1, width));
      if (row >= 0) x = rowEnds[row] + gap;
    }
    if (row < 0) {
      row = rowEnds.length;
      rowEnds.push(0);
    }
    rowEnds[row] = x + textWidth;
    placed.push({ window: w, x, row, width: textWidth });
  }
  return { placed, rows: rowEnds.length };
}

/** The plot's width and a time-to-position map [CSS px], before or after the first layout. */
function plotGeometry(u) {
  const ratio = uPlot.pxRatio;
  if (u.bbox && u.bbox.width > 0 && u.scales.x.min !== null && u.scales.x.min !== undefined) {
    return { width: u.bbox.width / ratio, xOf: (t) => u.valToPos(t, "x") };
  }
  // Before the first layout: the whole time range across the chart less its y axis.
  const time = u.data && u.data[0];
  const width = Math.max(100, u.width - 70);
  if (!time || time.length === 0) return { width, xOf: () => 0 };
  const t0 = time[0];
  const span = Math.max(1e-9, time[time.length - 1] - t0);
  return { width, xOf: (t) => ((t - t0) / span) * width };
}

/**
 * Shades each window {from, to, color} under the series and writes the task's name above the
 * plot, in as many rows as the names need (the chart's top padding grows to fit them), so that
 * the names cover neither the data, the event markers nor one another.
 */
function windowsPlugin(windows) {
  const rowsFor = (u) => {
    const g = plotGeometry(u);
    return windowLabelRows(windows, g.xOf, g.width).rows;
  };
  return {
    opts: (u, opts) => ({ ...opts, padding: [(self) => rowsFor(self) * WINDOW_ROW_PX + 6, null, null, null] }),
    hooks: {
      drawClear: [
        (u) => {
          const ctx = u.ctx;
          const ratio = uPlot.pxRatio;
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
          }
          ctx.restore();
          const g = plotGeometry(u);
          const { placed, rows } = windowLabelRows(windows, g.xOf, g.width);
          if (rows * WINDOW_ROW_PX + 6 !== u._padding[0]) {
            // Zoomed so that the names need another number of rows: lay the chart out again.
            requestAnimationFrame(() => u.setSize({ width: u.width, height: u.height }));
          }
          const stripTop = top / ratio - rows * WINDOW_ROW_PX - 3;
          ctx.save();
          ctx.font = `${LABEL_FONT_PX * ratio}px system-ui, sans-serif`;
          ctx.textAlign = "left";
          ctx.textBaseline = "top";
          for (const p of placed) {
            const box = { x: left / ratio + p.x, y: stripTop + p.row * WINDOW_ROW_PX, w: p.width, h: WINDOW_ROW_PX };
            u.cbfstlLabels.place([box], { text: p.window.label, kind: "window" });
            ctx.fillStyle = p.window.color;
            ctx.fillText(p.window.label, box.x * ratio, (box.y + 1) * ratio);
          }
          ctx.restore();
        },
      ],
    },
  };
}

/** Shades each band {from, to, color, alpha} of y values (the FOV distance band). */
function bandsPlugin(bands) {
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
          for (const band of bands) {
            if (!Number.isFinite(band.from) || !Number.isFinite(band.to)) continue;
            const y0 = u.valToPos(band.to, "y", true);
            const y1 = u.valToPos(band.from, "y", true);
            ctx.fillStyle = withAlpha(band.color, band.alpha);
            ctx.fillRect(left, y0, width, y1 - y0);
            const ratio = uPlot.pxRatio;
            u.cbfstlBands.push({ label: band.label, top: y0 / ratio, height: (y1 - y0) / ratio, alpha: band.alpha });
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

/**
 * Horizontal lines {value, color, label, dash} (limits, zero). Lines that fall on the same
 * pixel row are drawn once with their labels joined ("d_max = detection range"); each label
 * goes at the right end above its line, else below it, else farther left, wherever it covers
 * no other label, on a light backing so that the curves under it do not hide it.
 */
function limitsPlugin(lines) {
  return {
    hooks: {
      draw: [
        (u) => {
          const ctx = u.ctx;
          const ratio = uPlot.pxRatio;
          const { left, top, width, height } = u.bbox;
          const groups = [];
          for (const line of lines) {
            if (line.value === null || line.value === undefined || !Number.isFinite(line.value)) continue;
            const y = u.valToPos(line.value, "y", true);
            const inside = y >= top - 0.5 && y <= top + height + 0.5;
            u.cbfstlLimits.push({ label: line.label, value: line.value, y: y / ratio, inside });
            if (!inside) continue;
            const same = groups.find((g) => Math.abs(g.y - y) < 1.5 * ratio);
            if (same) same.labels.push(line.label);
            else groups.push({ y, line, labels: [line.label] });
          }
          ctx.save();
          for (const { y, line } of groups) {
            ctx.strokeStyle = line.color;
            ctx.lineWidth = 1.5 * ratio;
            ctx.setLineDash(line.dash || [6, 4]);
            ctx.beginPath();
            ctx.moveTo(left, y);
            ctx.lineTo(left + width, y);
            ctx.stroke();
          }
          ctx.setLineDash([]);
          ctx.font = `${LABEL_FONT_PX * ratio}px system-ui, sans-serif`;
          ctx.textAlign = "left";
          ctx.textBaseline = "middle";
          const plot = { x: left / ratio, y: top / ratio, w: width / ratio, h: height / ratio };
          const layout = u.cbfstlLabels;
          for (const { y, line, labels } of groups) {
            const text = labels.filter((l) => l).join(" = ");
            if (!text) continue;
            const w = labelWidth(text) + 6;
            const h = 14;
            const yc = y / ratio;
            const candidates = [];
            for (let x = plot.x + plot.w - w - 4; x >= plot.x; x -= w + 10) {
              candidates.push({ x, y: yc - h - 1, w, h }, { x, y: yc + 1, w, h });
            }
            const inPlot = candidates.filter((c) => c.y >= plot.y && c.y + c.h <= plot.y + plot.h);
            let box = layout.place(inPlot, { text, kind: "limit" });
            if (!box) {
              box = inPlot[0] || candidates[0];
              layout.placed.push({ text, kind: "limit", ...box, overlaps: true });
            }
            ctx.fillStyle = "rgba(255, 255, 255, 0.8)";
            ctx.fillRect(box.x * ratio, box.y * ratio, box.w * ratio, box.h * ratio);
            ctx.fillStyle = line.color;
            ctx.fillText(text, (box.x + 3) * ratio, (box.y + h / 2) * ratio);
          }
          ctx.restore();
        },
      ],
    },
  };
}

const CLICK_SLOP_PX = 4; // a press that moves less than this is a click, more a drag-to-zoom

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
          // A click is a press and a release less than CLICK_SLOP_PX apart, anywhere: not the
          // browser's click event, which needs both on the same element and so was lost when
          // the page moved between them (a legend re-wrapping as the synced cursors filled it
          // in). The time is read where the press was, against the plot's box at that moment.
          let press = null;
          u.over.addEventListener("pointerdown", (e) => {
            if (e.button !== 0) return;
            const box = u.over.getBoundingClientRect();
            press = { x: e.clientX, y: e.clientY, time: u.posToVal(e.clientX - box.left, "x") };
          });
          window.addEventListener("pointerup", (e) => {
            if (press && Math.hypot(e.clientX - press.x, e.clientY - press.y) < CLICK_SLOP_PX) playback.setTime(press.time);
            press = null;
          });
          window.addEventListener("pointercancel", () => {
            press = null;
          });
        },
      ],
      ready: [(u) => u.cbfstlPlacePlayhead()],
      setSize: [(u) => u.cbfstlPlacePlayhead && u.cbfstlPlacePlayhead()],
      setScale: [(u, key) => key === "x" && u.cbfstlPlacePlayhead && u.cbfstlPlacePlayhead()],
    },
  };
}
