// The run data embedded in the page (format cbfstl-report-data/1, docs/outputs.md), with the
// look-ups the views need: the state at any time (interpolated between animation frames), a
// chart column's value at a time, the task windows in world time, and the events grouped.
"use strict";

/** Index of the last element of the sorted array `xs` that is <= x (0 if none). */
function floorIndex(xs, x) {
  let lo = 0;
  let hi = xs.length - 1;
  if (hi < 0 || x <= xs[0]) return 0;
  if (x >= xs[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x) lo = mid;
    else hi = mid;
  }
  return lo;
}

function lerp(a, b, s) {
  return a + (b - a) * s;
}

/**
 * Linear interpolation at time t on the time axis `times`: the frames i <= j around t and
 * pick(entity, key), the interpolated entity[key][.] (a null on one side: the nearer frame's).
 */
function interpolator(times, t) {
  const i = floorIndex(times, t);
  const j = Math.min(i + 1, times.length - 1);
  const span = times[j] - times[i];
  const s = span > 0 ? Math.min(1, Math.max(0, (t - times[i]) / span)) : 0;
  const pick = (entity, key) => {
    const values = entity[key];
    if (!values) return null;
    const a = values[i];
    const b = values[j];
    if (a === null) return b === null || s < 0.5 ? null : b;
    if (b === null) return s < 0.5 ? a : null;
    return lerp(a, b, s);
  };
  return { i, j, pick };
}

class RunData {
  constructor(data) {
    if (!data || data.format !== "cbfstl-report-data/1") {
      throw new Error("report data: unknown format " + (data && data.format));
    }
    this.scene = data.scene;
    this.summary = data.summary;
    this.events = data.events;
    this.series = data.series;
    this.frames = data.frames;
    this.crowd = data.crowd;
    const times = this.frames.time;
    this.startTime = times[0];
    this.endTime = times[times.length - 1];
    this.taskNames = (this.scene.tasks || []).map((task) => task.name);
  }

  /** World time of spec-clock time s, or null before detection. */
  worldTimeOfSpec(s) {
    const start = this.scene.spec_start;
    return start === null || start === undefined || s === null ? null : start + s;
  }

  /** Each task's window in world time: {name, index, from, to} (to may be Infinity). */
  taskWindows() {
    const windows = [];
    (this.scene.tasks || []).forEach((task, index) => {
      if (!task.window) return;
      const from = this.worldTimeOfSpec(task.window[0]);
      if (from === null) return;
      const to = task.window[1] === null ? Infinity : this.worldTimeOfSpec(task.window[1]);
      windows.push({ name: task.name, text: task.text, index, from, to });
    });
    return windows;
  }

  /** A chart column (array over series.time), or undefined. */
  column(name) {
    return this.series.columns[name];
  }

  /** The value of a chart column at time t (the sample at or before t). */
  valueAt(name, t) {
    const column = this.column(name);
    if (!column) return null;
    return column[floorIndex(this.series.time, t)];
  }

  /** The state at time t, linearly interpolated between the two frames around it. */
  stateAt(t) {
    const f = this.frames;
    const { i, j, pick } = interpolator(f.time, t);
    const s = (t - f.time[i]) / (f.time[j] - f.time[i] || 1);
    const robot = {
      x: pick(f.robot, "x"),
      y: pick(f.robot, "y"),
      theta: pick(f.robot, "theta"),
      vx: pick(f.robot, "vx"),
      vy: pick(f.robot, "vy"),
    };
    const nearest = s < 0.5 ? i : j;
    const user = {
      x: pick(f.user, "x"),
      y: pick(f.user, "y"),
      vx: pick(f.user, "vx"),
      vy: pick(f.user, "vy"),
      heading: pick(f.user, "heading"),
      detected: f.user.detected ? f.user.detected[nearest] === 1 : true,
      inView: f.user.in_view ? f.user.in_view[nearest] === 1 : false,
    };
    // The crowd has its own, coarser time axis.
    const crowd = interpolator(this.crowd.time, t);
    const people = this.crowd.people.map((p) => {
      const x = crowd.pick(p, "x");
      const y = crowd.pick(p, "y");
      if (x === null || y === null) return null;
      return { x, y, vx: crowd.pick(p, "vx") || 0, vy: crowd.pick(p, "vy") || 0 };
    });
    return { time: t, frame: i, crowdFrame: crowd.i, robot, user, people };
  }

  /** Indices of the crowd's frames in [from, to]. */
  crowdFrameRange(from, to) {
    const f = this.crowd.time;
    return [floorIndex(f, from), floorIndex(f, to)];
  }

  /**
   * The events, with runs of the same per-step kind (infeasible steps, solver failures) merged
   * into one span: {kind, time, end, count, details, events}.
   */
  groupedEvents() {
    const groups = [];
    for (const event of this.events) {
      const last = groups[groups.length - 1];
      const perStep = event.kind === "infeasible_step" || event.kind === "solver_failure" || event.kind === "invalid_input";
      if (perStep && last && last.kind === event.kind && event.step - last.lastStep <= 5) {
        last.end = event.time;
        last.lastStep = event.step;
        last.count += 1;
        continue;
      }
      // A collision spans its contact (details.end_s); every other event is a moment.
      const details = event.details || {};
      const end = event.kind === "collision_started" && typeof details.end_s === "number" ? details.end_s : event.time;
      groups.push({ kind: event.kind, time: event.time, end, lastStep: event.step, count: 1, details });
    }
    return groups;
  }
}
