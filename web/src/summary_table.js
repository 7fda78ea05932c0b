// The verdict and summary.json as a table of checks: each line says what was checked, the
// measured value and whether it passed (the rule of `passed`, docs/outputs.md); lines that do
// not decide the verdict are marked "info".
"use strict";

function checkRow(name, value, pass, note = "") {
  const mark = pass === null ? `<span class="badge info">info</span>` : pass ? `<span class="badge pass">pass</span>` : `<span class="badge fail">fail</span>`;
  return `<tr class="${pass === false ? "failed" : ""}"><td class="check">${escapeHtml(name)}</td><td class="value">${value}</td><td class="mark">${mark}</td></tr>` + (note ? `<tr class="note"><td colspan="3">${note}</td></tr>` : "");
}

/** The FOV constraint was on and the user left the view while guiding (summary fov.required). */
function viewLost(summary) {
  const fov = summary.fov || {};
  return fov.required === true && fov.in_view_ratio !== null && fov.in_view_ratio !== undefined && fov.in_view_ratio < 1;
}

/** The reasons a run failed, as the CLI words them. */
function failureReasons(summary) {
  const reasons = [];
  const stl = summary.stl || {};
  const safety = summary.safety || {};
  const speed = summary.speed || {};
  const controller = summary.controller || {};
  if (!stl.satisfied) reasons.push("specification not satisfied");
  if (safety.collisions > 0) reasons.push(`${safety.collisions} collision steps`);
  if (speed.cap_mps !== null && speed.max_mps > speed.cap_mps * (1 + 1e-9)) reasons.push("speed over the cap");
  if (controller.failed_steps > 0) reasons.push(`${controller.failed_steps} failed steps`);
  if (viewLost(summary)) reasons.push("user out of view while guiding");
  return reasons;
}

/** A scenario labelled other than pass (summary.json's expect), as the CLI prints it; else "". */
function expectationText(summary) {
  const e = summary.expect;
  if (!e || e.outcome === "pass") return "";
  const met = e.outcome === "stress" ? "" : e.met ? " (met)" : " (NOT met)";
  return `expected: ${e.outcome}${met}: ${e.reason}`;
}

function renderVerdict(element, summary, scene) {
  const passed = summary.passed === true;
  const reasons = passed ? [] : failureReasons(summary);
  const expected = expectationText(summary);
  element.innerHTML =
    `<span class="verdict ${passed ? "pass" : "fail"}" id="verdict">${passed ? "PASSED" : "FAILED"}</span>` +
    `<span class="run-name">scenario <b>${escapeHtml(summary.scenario)}</b>, seed ${escapeHtml(summary.seed)}, ` +
    `${formatNumber(summary.duration_s, 4)} s, ${summary.steps} steps at ${formatNumber(1 / scene.sim.dt)} Hz</span>` +
    (reasons.length ? `<span class="reasons">${escapeHtml(reasons.join(", "))}</span>` : "") +
    (expected ? `<span class="expected muted" id="expected">${escapeHtml(expected)}</span>` : "");
}

function renderSummaryTable(element, summary) {
  // A section missing from summary.json (an older or hand-made file) leaves its lines out.
  const stl = summary.stl;
  const safety = summary.safety;
  const speed = summary.speed;
  const fov = summary.fov;
  const controller = summary.controller;
  const rows = [];
  if (stl) addSpecificationRows(rows, stl);
  if (safety) addSafetyRow(rows, safety);
  if (summary.contacts) addContactsRow(rows, summary.contacts);
  if (speed) {
    const capOk = speed.cap_mps === null || speed.max_mps <= speed.cap_mps * (1 + 1e-9);
    rows.push(checkRow("Speed within the cap", `max ${formatNumber(speed.max_mps, 4)} m/s, cap ${formatNumber(speed.cap_mps)} m/s`, capOk));
  }
  if (controller) rows.push(checkRow("Controller never failed", `${controller.failed_steps} failed, ${controller.relaxed_steps} relaxed, ${controller.infeasible_steps} infeasible steps`, controller.failed_steps === 0));
  if (fov) addViewRow(rows, summary);
  if (controller && controller.step_time_us) {
    const stepTime = controller.step_time_us;
    rows.push(checkRow("Controller step time", `p50 ${formatNumber(stepTime.p50)} µs, p99 ${formatNumber(stepTime.p99)} µs, max ${formatNumber(stepTime.max)} µs`, null));
  }
  if (rows.length === 0) rows.push(`<tr><td colspan="3" class="muted">summary.json has no checks</td></tr>`);
  element.innerHTML = `<table class="summary"><thead><tr><th>check</th><th>value</th><th></th></tr></thead><tbody>${rows.join("")}</tbody></table>` + (summary.cbfstl_version ? `<p class="version">cbfstl ${escapeHtml(summary.cbfstl_version)}</p>` : "");
}

function addSpecificationRows(rows, stl) {
  const specValue = stl.specification === null ? "no specification" : `ρ = ${formatNumber(stl.robustness)}` + (stl.evaluated_at_s !== null ? ` at t = ${formatSeconds(stl.evaluated_at_s)}` : " (never started: user not detected)");
  const specNote = stl.specification ? `<code>${escapeHtml(stl.specification.trim())}</code>` : "";
  rows.push(checkRow("Specification satisfied", specValue, stl.satisfied === true, specNote));
  (stl.tasks || []).forEach((task, i) => {
    const done = task.completion_time_s !== null ? `, done at ${formatSeconds(task.completion_time_s)}` : "";
    const swatch = `<span class="swatch" style="background:${taskColor(i)}"></span>`;
    rows.push(checkRow(`  task ${task.name}`, `${swatch}ρ = ${formatNumber(task.robustness)}${done}`, task.satisfied === true, `<code>${escapeHtml(task.source)}</code>`));
  });
}

function addSafetyRow(rows, safety) {
  const clearances = [
    ["obstacles", safety.min_obstacle_clearance_m],
    ["pedestrians", safety.min_pedestrian_clearance_m],
    ["user", safety.min_user_clearance_m],
  ]
    .filter(([, v]) => v !== null && v !== undefined)
    .map(([k, v]) => `${k} ${formatNumber(v)} m`)
    .join(", ");
  rows.push(checkRow("No collision", `${safety.collisions} collision steps; min clearance ${formatNumber(safety.min_clearance_m)} m`, safety.collisions === 0, clearances ? `closest approach: ${clearances}` : ""));
}

// Who touched whom (information: the pass rule counts collision steps, whoever caused them).
function addContactsRow(rows, contacts) {
  const p = contacts.pedestrians || {};
  const value = `${p.robot_moved_into} robot moved into, ${p.walked_into_robot} walked into the robot, ${p.appeared_on_robot} appeared on it`;
  rows.push(checkRow("Contacts with pedestrians", value, null, `${contacts.user} with the user, ${contacts.obstacles} with obstacles`));
}

function addViewRow(rows, summary) {
  const fov = summary.fov;
  const ratio = fov.in_view_ratio === null || fov.in_view_ratio === undefined ? "–" : `${(100 * fov.in_view_ratio).toFixed(1)} %`;
  const phase = `[${formatSeconds(fov.from_s)}, ${fov.to_s === null ? "end" : formatSeconds(fov.to_s)}]`;
  const phaseNote = fov.phase ? `guiding phase: ${escapeHtml(fov.phase)}` + (fov.required === false ? " (FOV constraint off: not a check)" : "") : "";
  rows.push(checkRow("User in view while guiding", `${ratio} of ${phase}`, fov.required === true ? !viewLost(summary) : null, phaseNote));
}
