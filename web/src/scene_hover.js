// Hover over the scene: a tooltip with the values of what is under the pointer (robot, user,
// pedestrian, place, region, obstacle) at the current time, or the pointer's coordinates.
"use strict";

class SceneHover {
  constructor(view, run, playback, tooltip) {
    this.view = view;
    this.run = run;
    this.playback = playback;
    this.tooltip = tooltip;
    this.pointer = null;
    view.canvas.addEventListener("mousemove", (e) => {
      const box = view.canvas.getBoundingClientRect();
      this.pointer = { x: e.clientX - box.left, y: e.clientY - box.top };
      this.update();
    });
    view.canvas.addEventListener("mouseleave", () => {
      this.pointer = null;
      this.update();
    });
    playback.onChange(() => this.update());
  }

  /** The drawn item nearest the pointer within its radius (entities win over the world). */
  itemAt(px, py) {
    let best = null;
    let bestScore = Infinity;
    const priority = { robot: 0, user: 0, pedestrian: 0, place: 1, obstacle: 2, region: 3 };
    for (const item of this.view.hitItems) {
      const d = Math.hypot(item.x - px, item.y - py);
      if (d > item.r + 6) continue;
      const score = priority[item.kind] * 1000 + d;
      if (score < bestScore) {
        best = item;
        bestScore = score;
      }
    }
    return best;
  }

  rows(item) {
    const t = this.playback.time;
    const state = this.view.state;
    const v = (name) => this.run.valueAt(name, t);
    switch (item.kind) {
      case "robot": {
        const r = state.robot;
        const status = v("status");
        return [
          ["position", `${formatNumber(r.x)}, ${formatNumber(r.y)} m`],
          ["heading", formatDegrees(r.theta)],
          ["speed", `${formatNumber(v("robot.speed"))} m/s (cap ${formatNumber(this.run.scene.robot.max_speed)})`],
          ["controller", status === null ? "–" : STATUS_NAMES[status] || String(status)],
          ["obstacle barrier", formatNumber(v("barrier.obstacles"))],
          ["people barrier", formatNumber(v("barrier.people"))],
          ["STL barrier", formatNumber(v("barrier.stl"))],
        ];
      }
      case "user": {
        const u = state.user;
        return [
          ["position", `${formatNumber(u.x)}, ${formatNumber(u.y)} m`],
          ["distance to robot", `${formatNumber(v("user.distance"))} m`],
          ["detected", u.detected ? "yes" : "not yet"],
          ["in view", u.inView ? "yes" : "no"],
          ["FOV rows h1, h2", `${formatNumber(v("fov.h1"))}, ${formatNumber(v("fov.h2"))} m`],
        ];
      }
      case "pedestrian": {
        const p = item.p;
        const r = state.robot;
        const radius = (this.run.scene.pedestrians[item.index] || {}).radius || 0.25;
        const gap = Math.hypot(p.x - r.x, p.y - r.y) - radius - this.run.scene.robot.radius;
        return [
          ["position", `${formatNumber(p.x)}, ${formatNumber(p.y)} m`],
          ["speed", `${formatNumber(Math.hypot(p.vx, p.vy))} m/s`],
          ["clearance to robot", `${formatNumber(gap)} m`],
        ];
      }
      default:
        return item.detail ? [["", item.detail]] : [];
    }
  }

  update() {
    const tip = this.tooltip;
    if (!this.pointer || !this.view.state) {
      tip.hidden = true;
      return;
    }
    const { x, y } = this.pointer;
    const item = this.itemAt(x, y);
    let html;
    if (item) {
      html = `<b>${escapeHtml(item.name)}</b>` + this.rows(item).map(([k, val]) => `<div>${k ? `<span class="k">${escapeHtml(k)}</span> ` : ""}${escapeHtml(val)}</div>`).join("");
    } else {
      const w = this.view.toWorld(x, y);
      html = `<span class="k">x</span> ${w.x.toFixed(2)} m, <span class="k">y</span> ${w.y.toFixed(2)} m`;
    }
    tip.innerHTML = html;
    tip.hidden = false;
    const box = this.view.canvas.getBoundingClientRect();
    const left = Math.min(x + 14, box.width - tip.offsetWidth - 4);
    const top = y + 14 + tip.offsetHeight > box.height ? y - tip.offsetHeight - 10 : y + 14;
    tip.style.left = `${Math.max(0, left)}px`;
    tip.style.top = `${Math.max(0, top)}px`;
  }
}
