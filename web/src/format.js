// Number and time formatting, and the colours shared by the scene, the charts and the tables.
"use strict";

/** A number for people: `digits` significant digits, "–" for null/NaN, "∞" for infinities. */
function formatNumber(value, digits = 3) {
  if (value === null || value === undefined || Number.isNaN(value)) return "–";
  if (value === Infinity) return "∞";
  if (value === -Infinity) return "−∞";
  if (value === 0) return "0";
  const magnitude = Math.abs(value);
  if (magnitude >= 1e5 || magnitude < 1e-3) return value.toExponential(digits - 1);
  return Number(value.toPrecision(digits)).toString();
}

/** A time in seconds with two decimals ("12.34 s"). */
function formatSeconds(t) {
  if (t === null || t === undefined || !Number.isFinite(t)) return "–";
  return `${t.toFixed(2)} s`;
}

/** An angle in radians shown in degrees. */
function formatDegrees(radians) {
  if (radians === null || !Number.isFinite(radians)) return "–";
  const deg = ((((radians * 180) / Math.PI) % 360) + 540) % 360 - 180;
  return `${deg.toFixed(0)}°`;
}

/** Text as HTML-safe text. */
function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]);
}

const COLORS = {
  robot: "#e8590c",
  user: "#1971c2",
  pedestrian: "#7048e8",
  obstacle: "#868e96",
  wall: "#343a40",
  place: "#2b8a3e",
  region: "#1098ad",
  inView: "rgba(47, 158, 68, 0.28)",
  inViewEdge: "#2f9e44",
  outOfView: "rgba(224, 49, 49, 0.26)",
  outOfViewEdge: "#e03131",
  notDetected: "rgba(134, 142, 150, 0.18)",
  limit: "#c92a2a",
  grid: "#e9ecef",
};

/** One colour per task, in task order. */
const TASK_COLORS = ["#1971c2", "#e8590c", "#2f9e44", "#ae3ec9", "#f08c00", "#0c8599", "#c2255c", "#5c940d"];

function taskColor(index) {
  return TASK_COLORS[index % TASK_COLORS.length];
}

/** A colour with an alpha, from "#rrggbb". */
function withAlpha(hex, alpha) {
  const n = parseInt(hex.slice(1), 16);
  return `rgba(${(n >> 16) & 255}, ${(n >> 8) & 255}, ${n & 255}, ${alpha})`;
}

/** Controller status codes (docs/outputs.md). */
const STATUS_NAMES = ["solved", "relaxed", "infeasible", "solver failure", "invalid input"];

/** How each event kind is shown: a short label, a colour, and whether it is a problem. */
const EVENT_STYLES = {
  user_detected: { label: "user detected", color: "#1971c2" },
  task_activated: { label: "task active", color: "#868e96" },
  task_completed: { label: "task done", color: "#2f9e44" },
  relaxation_started: { label: "relaxation", color: "#f08c00" },
  relaxation_ended: { label: "relaxation ended", color: "#ffc078" },
  infeasible_step: { label: "infeasible", color: "#e03131" },
  solver_failure: { label: "solver failure", color: "#a61e4d" },
  invalid_input: { label: "invalid input", color: "#a61e4d" },
  collision_started: { label: "collision", color: "#c92a2a" },
  escape_started: { label: "standstill escape", color: "#7048e8" },
  escape_ended: { label: "escape ended", color: "#b197fc" },
  safety_task_relaxed: { label: "safety task relaxed", color: "#c92a2a" },
};

function eventStyle(kind) {
  return EVENT_STYLES[kind] || { label: kind.replace(/_/g, " "), color: "#495057" };
}
