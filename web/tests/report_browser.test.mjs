// Browser test of a cbfstl report: opens report.html in Debian's chromium (headless, no
// network: every request that is not file:// is aborted and counted as a failure) and checks
// what a reader relies on: the scene is drawn, play advances the time, scrubbing moves the
// robot, every chart has data, hovering shows values, a click on a chart moves the animation,
// labels are legible (none overprints another, limit lines and bands are inside the plots), and
// nothing logs an error. Saves screenshots (first screen and whole page) as artifacts and
// prints the load time.
//
//   node web/tests/report_browser.test.mjs REPORT.html SCREENSHOT.png [--loads N] [--max-load-ms MS]
//
// Exit code 0 when every check passed; prints "N passed, M failed".
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";
import path from "node:path";

const args = process.argv.slice(2);
const reportPath = args[0];
const screenshotPath = args[1];
const maxLoadIndex = args.indexOf("--max-load-ms");
const maxLoadMs = maxLoadIndex >= 0 ? Number(args[maxLoadIndex + 1]) : null;
const loadsIndex = args.indexOf("--loads");
const loadCount = loadsIndex >= 0 ? Number(args[loadsIndex + 1]) : 1;
if (!reportPath || !screenshotPath) {
  console.error("usage: report_browser.test.mjs REPORT.html SCREENSHOT.png [--loads N] [--max-load-ms MS]");
  process.exit(2);
}

/** The first two boxes {x, y, w, h} of `boxes` that overlap, or null. */
function firstIntersection(boxes) {
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i];
      const b = boxes[j];
      if (a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h) return [a, b];
    }
  }
  return null;
}

let passed = 0;
let failed = 0;
function check(name, ok, detail = "") {
  if (ok) passed++;
  else failed++;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ": " + detail : ""}`);
}

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox"],
});
try {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const blocked = [];
  await page.route("**/*", (route) => {
    const url = route.request().url();
    if (url.startsWith("file://")) return route.continue();
    blocked.push(url);
    return route.abort();
  });
  const errors = [];
  page.on("console", (msg) => {
    if (msg.type() === "error") errors.push(msg.text());
  });
  page.on("pageerror", (error) => errors.push(String(error)));

  // Load time: from goto() until the page is built and its first frame painted (two animation
  // frames later). With --loads N: one warm-up load (it also starts the renderer process, which
  // is not the page's cost), then N measured loads, judged by their median.
  const url = pathToFileURL(path.resolve(reportPath)).href;
  const loads = [];
  const total = loadCount > 1 ? loadCount + 1 : 1;
  for (let i = 0; i < total; i++) {
    const started = Date.now();
    await page.goto(url, { waitUntil: "load", timeout: 30000 });
    await page.waitForSelector("body[data-ready='true']", { timeout: 30000 });
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    loads.push(Date.now() - started);
  }
  if (total > 1) console.log(`warm-up load: ${loads.shift()} ms`);
  const timings = await page.evaluate(() => window.cbfstlReport.timings);
  const sorted = [...loads].sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)];
  console.log(`load: ${loads.join(", ")} ms (median ${median} ms); last load, ms after navigation start: ` + `script ${timings.start.toFixed(0)}, data parsed ${timings.parsed.toFixed(0)}, scene ${timings.scene.toFixed(0)}, charts ${timings.charts.toFixed(0)}`);
  if (maxLoadMs !== null) check(`opens in under ${maxLoadMs} ms (median of ${loadCount})`, median < maxLoadMs, `${median} ms`);

  // The scene canvas is drawn: a good share of its pixels are not the white background.
  const inked = () =>
    page.evaluate(() => {
      const canvas = document.getElementById("scene");
      const pixels = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
      let ink = 0;
      let hash = 0;
      for (let i = 0; i < pixels.length; i += 4) {
        if (pixels[i] < 245 || pixels[i + 1] < 245 || pixels[i + 2] < 245) ink++;
        hash = (hash * 31 + pixels[i] + 7 * pixels[i + 1] + 13 * pixels[i + 2]) | 0;
      }
      return { share: ink / (pixels.length / 4), hash };
    });
  const first = await inked();
  check("scene canvas is drawn", first.share > 0.02, `${(100 * first.share).toFixed(1)} % of pixels inked`);

  const state = () => page.evaluate(() => window.cbfstlReport.state());
  const before = await state();
  await page.click("#play");
  // Wait for the clock to move rather than for a fixed time: a loaded machine drops frames.
  await page
    .waitForFunction((t0) => window.cbfstlReport.state().time > t0 + 0.5, before.time, { timeout: 15000 })
    .catch(() => {});
  const playing = await state();
  await page.click("#play");
  const paused = await state();
  check("play advances the time", playing.time > before.time + 0.5, `${before.time.toFixed(2)} s -> ${playing.time.toFixed(2)} s`);
  check("pause stops it", paused.playing === false);
  const readout = await page.textContent("#time-readout");
  check("the time readout follows", readout.includes(paused.time.toFixed(2)), readout);

  const scrub = async (fraction) => {
    await page.evaluate((f) => {
      const slider = document.getElementById("time-slider");
      slider.value = String(Number(slider.min) + f * (Number(slider.max) - Number(slider.min)));
      slider.dispatchEvent(new Event("input", { bubbles: true }));
    }, fraction);
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    return { ...(await state()), pixels: await inked() };
  };
  const early = await scrub(0.1);
  const late = await scrub(0.6);
  const moved = Math.hypot(late.robot.x - early.robot.x, late.robot.y - early.robot.y);
  check("scrubbing moves the robot", moved > 10 && late.pixels.hash !== early.pixels.hash, `${moved.toFixed(0)} px between t = ${early.time.toFixed(1)} s and ${late.time.toFixed(1)} s`);

  const charts = await page.evaluate(() => window.cbfstlReport.chartStats());
  check("the charts are built", charts.length >= 8, charts.map((c) => c.id).join(", "));
  for (const chart of charts) check(`chart ${chart.id} has data`, chart.points > 0, `${chart.series} series, ${chart.points} points`);
  const heads = await page.$$eval(".playhead", (els) => els.filter((e) => !e.hidden).length);
  check("every chart shows the animation cursor", heads === charts.length, `${heads} of ${charts.length}`);

  // Hover over the robot: the tooltip names it and gives its values.
  const box = await page.locator("#scene").boundingBox();
  await page.mouse.move(box.x + late.robot.x, box.y + late.robot.y);
  const tooltip = await page.locator("#scene-tooltip");
  const tip = (await tooltip.isVisible()) ? await tooltip.textContent() : "";
  check("hover shows the robot's values", tip.includes("robot") && tip.includes("speed"), tip.slice(0, 80));
  await page.mouse.move(box.x + 5, box.y + box.height - 5);

  // The verdict and the checks are on the first screen, beside the scene.
  const verdict = await page.locator("#verdict").boundingBox();
  const table = await page.locator("table.summary").boundingBox();
  check("verdict and checks within the first screen", verdict && table && verdict.y + verdict.height < 900 && table.y < 900 && box.y + box.height <= 900);

  // Hovering a chart fills in the legends of every chart (their cursors are synced); that must
  // not move anything on the page, or the pointer ends up over something else.
  const over = page.locator("#chart-speed .u-over");
  await over.scrollIntoViewIfNeeded();
  const plot = await over.boundingBox();
  await page.mouse.move(plot.x + plot.width * 0.25, plot.y + plot.height / 2);
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const hovered = await over.boundingBox();
  check("hovering a chart moves no chart", hovered.x === plot.x && hovered.y === plot.y, `top ${plot.y} -> ${hovered.y}`);

  // A click on a chart moves the animation there, the first time: one click, no retry. The
  // clock moves once the click is handled.
  const endTime = await page.evaluate(() => window.cbfstlReport.playback.endTime);
  const clickAt = async (fraction) => {
    const t0 = (await state()).time;
    await over.click({ position: { x: plot.width * fraction, y: plot.height / 2 } });
    await page.waitForFunction((t) => window.cbfstlReport.state().time !== t, t0, { timeout: 5000 }).catch(() => {});
    return (await state()).time;
  };
  for (const fraction of [0.25, 0.7]) {
    const clicked = await clickAt(fraction);
    const wanted = before.time + fraction * (endTime - before.time);
    check(`a click on a chart at ${fraction} of its width moves the animation there`, Math.abs(clicked - wanted) < 0.02 * wanted + 0.5, `t = ${clicked.toFixed(1)} s, expected about ${wanted.toFixed(1)} s`);
  }
  // The page moving between press and release (a legend re-wrapping, say) loses no click, even
  // when the chart is then no longer under the pointer.
  await page.mouse.move(plot.x + plot.width * 0.4, plot.y + plot.height / 2);
  await page.mouse.down();
  await page.evaluate((shift) => {
    document.getElementById("charts").style.marginTop = `${shift}px`;
  }, Math.ceil(plot.height + 40));
  await page.mouse.up();
  await page.evaluate(() => {
    document.getElementById("charts").style.marginTop = "";
  });
  const shifted = (await state()).time;
  const wantedShifted = before.time + 0.4 * (endTime - before.time);
  check("a click survives the page moving under it", Math.abs(shifted - wantedShifted) < 0.02 * wantedShifted + 0.5, `t = ${shifted.toFixed(1)} s, expected about ${wantedShifted.toFixed(1)} s`);
  await page.evaluate(() => window.scrollTo(0, 0));

  // Legibility of the charts: no two labels (task names, limit labels) overprint, each inside
  // its canvas; every limit line is inside the plotted range; the FOV distance band is shaded.
  const layouts = await page.evaluate(() => window.cbfstlReport.chartLayout());
  for (const chart of layouts) {
    const clash = firstIntersection(chart.labels);
    check(`chart ${chart.id}: labels do not overprint`, clash === null && chart.labels.every((l) => !l.overlaps), clash ? `"${clash[0].text}" and "${clash[1].text}"` : `${chart.labels.length} labels`);
    const outside = chart.labels.filter((l) => l.x < 0 || l.y < 0 || l.x + l.w > chart.canvas.w || l.y + l.h > chart.canvas.h);
    check(`chart ${chart.id}: labels inside the chart`, outside.length === 0, outside.map((l) => l.text).join(", "));
    const missed = chart.limits.filter((l) => !(l.inside && l.y >= chart.plot.y - 0.5 && l.y <= chart.plot.y + chart.plot.h + 0.5));
    check(`chart ${chart.id}: limit lines inside the plot`, missed.length === 0, missed.map((l) => `${l.label} = ${l.value}`).join(", ") || `${chart.limits.length} lines`);
  }
  const wheels = layouts.find((c) => c.id === "wheels");
  check("the wheel-limit lines are drawn", wheels && wheels.limits.filter((l) => l.inside).length === 2, wheels ? JSON.stringify(wheels.limits) : "no wheels chart");
  const distance = layouts.find((c) => c.id === "distance");
  const band = distance && distance.bands[0];
  check("the distance chart's d_max and detection-range labels are both legible", distance && distance.labels.some((l) => /d_max/.test(l.text)) && distance.labels.some((l) => /detection range/.test(l.text)), distance ? distance.labels.map((l) => l.text).join(" | ") : "");
  check("the FOV distance band has height and a visible shade", band && band.height > 5 && band.alpha >= 0.1, band ? `${band.height.toFixed(0)} px, alpha ${band.alpha}` : "no band");
  if (band) {
    // Its pixels differ from the same column just above the band (both in one task window, away
    // from the curve and the labels).
    const shade = await page.evaluate(({ band, plot }) => {
      const canvas = document.querySelector("#chart-distance canvas");
      const ctx = canvas.getContext("2d");
      const ratio = canvas.width / canvas.getBoundingClientRect().width;
      const x = Math.round((plot.x + plot.w * 0.5) * ratio);
      const pixel = (y) => [...ctx.getImageData(x, Math.round(y * ratio), 1, 1).data];
      return { inside: pixel(band.top + band.height / 4), above: pixel(band.top - 6) };
    }, { band, plot: distance.plot });
    const differs = shade.inside.some((v, i) => Math.abs(v - shade.above[i]) > 8);
    check("the FOV distance band is visible on the chart", differs, `inside ${shade.inside}, above ${shade.above}`);
  }

  // Legibility of the scene: at several moments (the start, with the robot on its place and the
  // user beside it, and later ones) no two labels overprint and every place is named.
  const placeNames = await page.evaluate(() => window.cbfstlReport.run.scene.world.places.map((p) => p.name));
  for (const fraction of [0, 0.1, 0.45, 0.6]) {
    const at = await scrub(fraction);
    const labels = await page.evaluate(() => window.cbfstlReport.view.labelBoxes);
    const clash = firstIntersection(labels);
    const missing = ["robot", "user", ...placeNames].filter((name) => !labels.some((l) => l.text === name));
    check(`scene at t = ${at.time.toFixed(1)} s: labels do not overprint`, clash === null && missing.length === 0, clash ? `"${clash[0].text}" and "${clash[1].text}"` : missing.length ? `missing ${missing.join(", ")}` : `${labels.length} labels`);
  }

  // A moment while guiding for the picture: 45 % of the run.
  await scrub(0.45);
  await page.screenshot({ path: screenshotPath });
  await page.screenshot({ path: screenshotPath.replace(/\.png$/, "-full.png"), fullPage: true });
  console.log(`screenshots: ${screenshotPath}, ${screenshotPath.replace(/\.png$/, "-full.png")}`);

  check("no network request", blocked.length === 0, blocked.slice(0, 3).join(" "));
  check("no console error", errors.length === 0, errors.slice(0, 3).join(" | "));
} catch (error) {
  check("the test ran to the end", false, String(error));
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
