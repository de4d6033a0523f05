// Browser test of the report (ctest: report_browser). Usage:
//   node report/test/browser_test.mjs RESULTS_DIR REPORT_HTML SCREENSHOT_PNG [BASELINE_DIR]
// Opens REPORT_HTML (made from RESULTS_DIR by `mpcb report`) in headless Chromium and checks that
// the table holds the numbers of RESULTS_DIR/summary.json, that the timing figure holds its state
// dimensions, that the replay plays, that moving the slider changes the scene and the read-out to
// the logged values, and that the page loads nothing from the network. Saves a screenshot.
import fs from "node:fs";
import path from "node:path";
import { launchBrowser, openReport } from "./browser.mjs";

const [resultsDir, htmlFile, shotFile, baselineDir] = process.argv.slice(2);
if (!resultsDir || !htmlFile || !shotFile) {
  console.error("usage: node browser_test.mjs RESULTS_DIR REPORT_HTML SCREENSHOT_PNG");
  process.exit(2);
}
const watchdog = setTimeout(() => { console.error("browser test: timed out after 60 s"); process.exit(1); }, 60000);

let passed = 0, failed = 0;
function check(ok, what) {
  if (ok) passed++;
  else { failed++; console.error(`FAIL: ${what}`); }
}
const near = (a, b, tol) => Math.abs(a - b) <= tol * Math.max(1, Math.abs(b));

const summary = JSON.parse(fs.readFileSync(path.join(resultsDir, "summary.json"), "utf8"));
const html = fs.readFileSync(htmlFile, "utf8");
check(!/<script[^>]*\bsrc\s*=/i.test(html), "the HTML has no <script src> (offline only)");
check(!/<script[^>]*\bsrc\s*=\s*["']?\s*https?:/i.test(html), "the HTML has no http script src");
check(!/<link[^>]*href\s*=\s*["']?\s*https?:/i.test(html), "the HTML links no http stylesheet");

const errors = [];
const { context, close } = await launchBrowser();
try {
  const page = await openReport(context, htmlFile, errors);

  // ---- The header names the configuration; the set-up table holds each set-up's success rates.
  const meta = await page.locator("#meta").innerText();
  const hashOf = (s) => s.configuration_hash ?? "not recorded";
  check(meta.includes(`configuration ${hashOf(summary)}`), `header shows configuration ${hashOf(summary)}`);
  const setups = [["ours", "ours", summary]];
  if (baselineDir) {
    const base = JSON.parse(fs.readFileSync(path.join(baselineDir, "summary.json"), "utf8"));
    setups.unshift(["baseline", "paper's set-up (gap acceptance off)", base]);
    check(base.configuration.gap_acceptance.enabled === false, "the baseline ran with gap acceptance off");
    const diff = await page.locator("#setups-differences").innerText();
    check(diff.includes("gap_acceptance.enabled"), `the differences name gap_acceptance.enabled (${diff})`);
  }
  const rowIds = await page.locator("#setups-table tr[data-setup]").evaluateAll((rows) => rows.map((r) => r.dataset.setup));
  check(JSON.stringify(rowIds) === JSON.stringify(setups.map(([id]) => id)), `set-up rows ${rowIds}`);
  for (const [id, label, s] of setups) {
    const row = page.locator(`#setups-table tr[data-setup="${id}"]`);
    check((await row.locator("td[data-field=label]").innerText()) === label, `set-up row label ${label}`);
    check((await row.locator("td[data-field=configuration_hash]").innerText()) === hashOf(s), `${label}: configuration hash`);
    for (const [sc, r] of Object.entries(s.scenarios)) {
      const text = await row.locator(`td[data-sc="${sc}"]`).innerText();
      check(near(parseFloat(text), 100 * r.success_rate, 0.0006) && text.includes(`(${r.successes}/${r.drives})`),
        `${label}: ${sc} success rate ${text}`);
    }
  }

  // ---- Table II holds the run's numbers.
  const cell = (sc, field) => page.locator(`#table-ii td[data-sc="${sc}"][data-field="${field}"]`).innerText();
  for (const [sc, s] of Object.entries(summary.scenarios)) {
    check((await cell(sc, "drives")) === String(s.drives), `${sc}: drives ${s.drives}`);
    check((await cell(sc, "successes")) === String(s.successes), `${sc}: successes ${s.successes}`);
    check(near(parseFloat(await cell(sc, "success_rate")), 100 * s.success_rate, 0.0006), `${sc}: success rate ${100 * s.success_rate} %`);
    const [lo, hi] = (await cell(sc, "success_interval")).split(" – ").map(parseFloat);
    check(lo <= 100 * s.success_rate && 100 * s.success_rate <= hi && hi <= 100 && (s.drives < 2 || hi - lo > 1),
      `${sc}: 95 % interval ${lo} – ${hi} around ${100 * s.success_rate} %`);
    check((await cell(sc, "primitives_used")) === String(s.primitives_used.length), `${sc}: ${s.primitives_used.length} primitives used`);
    check((await cell(sc, "mpc_sets")) === String(s.mpc_sets.length), `${sc}: ${s.mpc_sets.length} MPC sets`);
    check((await cell(sc, "failures")) === String(s.failures.length), `${sc}: ${s.failures.length} failures`);
    check((await cell(sc, "safe_plan")) === `${s.safe_plan.existed} (of ${s.safe_plan.checked})`, `${sc}: safe plans ${s.safe_plan.existed} of ${s.safe_plan.checked}`);
    const build = (await cell(sc, "build_ms")).split("/").map(parseFloat);
    check(near(build[0], s.build_ms.mean, 0.05) && near(build[2], s.build_ms.max, 0.05), `${sc}: build time mean/max`);
    const solve = (await cell(sc, "solve_ms")).split("/").map(parseFloat);
    check(near(solve[0], s.solve_ms.mean, 0.05) && near(solve[2], s.solve_ms.max, 0.05), `${sc}: solve time mean/max`);
    const work = (await cell(sc, "work_per_cycle")).split("/").map(parseFloat);
    check(near(work[0], s.work_per_cycle.mean, 0.006) && work[1] === s.work_per_cycle.p99 && work[2] === s.work_per_cycle.max,
      `${sc}: solver work per cycle mean/p99/max`);
    for (const f of s.failures) {
      const row = page.locator(`#failures-table tr[data-failure="${sc}_${f.seed}"]`);
      check((await row.count()) === 1, `${sc}: failure seed ${f.seed} listed`);
      if (await row.count()) check((await row.locator("td[data-field=reason]").innerText()) === f.reason, `${sc}: failure ${f.seed} reason ${f.reason}`);
      const verdict = !f.safe_plan ? "–" : f.safe_plan.exists ? "existed" : "none found";
      if (await row.count()) check((await row.locator("td[data-field=safe_plan]").innerText()) === verdict, `${sc}: failure ${f.seed} safe plan ${verdict}`);
    }
  }

  // ---- The timing figure shows every state dimension of the run.
  const nxRun = [...new Set(Object.values(summary.scenarios).flatMap((s) => s.by_state_dim.map((b) => b.nx)))].sort((a, b) => a - b);
  const nxFig = await page.evaluate(() => Array.from(document.getElementById("fig-time").data[0].x));
  check(JSON.stringify(nxFig) === JSON.stringify(nxRun), `timing figure x = state dimensions ${nxRun}`);
  check((await page.locator("#fig-time .main-svg").count()) > 0, "timing figure rendered");

  // ---- The replay: a drive is shown, plays, the slider moves the scene.
  const canvas = page.locator("#scene");
  const drive = await canvas.getAttribute("data-drive");
  check(!!drive, "a drive is selected");
  const log = JSON.parse(fs.readFileSync(path.join(resultsDir, "drives", `${drive}.json`), "utf8"));
  const pixels = () => page.evaluate(() => document.getElementById("scene").toDataURL());
  const egoPixel = await page.evaluate(() => {
    const c = document.getElementById("scene");
    return Array.from(c.getContext("2d").getImageData(c.width >> 1, c.height >> 1, 1, 1).data);
  });
  check(egoPixel[0] > 150 && egoPixel[1] < 100 && egoPixel[2] < 100, `the red ego is at the centre of the view (pixel ${egoPixel})`);
  check((await canvas.getAttribute("data-frame")) === "0", "replay starts at frame 0");
  const before = await pixels();
  await page.click("#play");
  await page.waitForTimeout(900);
  const playing = await page.evaluate(() => window.mpcbReport.state());
  check(playing.playing && playing.frame > 0, `playing advances the frame (frame ${playing.frame})`);
  await page.click("#play");
  const paused = Number(await canvas.getAttribute("data-frame"));
  await page.waitForTimeout(300);
  check(Number(await canvas.getAttribute("data-frame")) === paused, "pause stops the replay");
  check((await pixels()) !== before, "the scene changed while playing");

  const n = log.frames.length;
  const mid = Math.floor(n / 2);
  await page.locator("#slider").focus();
  await page.keyboard.press("End");
  check((await canvas.getAttribute("data-frame")) === String(n - 1), "slider End key shows the last frame");
  const atEnd = await pixels();
  await page.locator("#slider").evaluate((e, v) => { e.value = String(v); e.dispatchEvent(new Event("input", { bubbles: true })); }, mid);
  check((await canvas.getAttribute("data-frame")) === String(mid), `slider moved to frame ${mid}`);
  check((await pixels()) !== atEnd, "moving the slider changed the scene");
  const f = log.frames[mid];
  check(near(Number(await canvas.getAttribute("data-t")), f.t, 1e-3), `scene time ${f.t}`);
  check(near(Number(await page.locator("#ro-v").getAttribute("data-value")), f.ego.v, 1e-5), `speed read-out ${f.ego.v}`);
  check((await page.locator("#ro-set").innerText()) === f.primitives, `primitive set read-out ${f.primitives}`);
  check((await page.locator("#ro-nx").innerText()) === String(f.nx), `state dimension read-out ${f.nx}`);
  check((await page.locator("#fig-timeline .main-svg").count()) > 0, "timeline rendered");
  check((await page.locator("#ro-applied").innerText()) === (f.fallback ? (f.fallback_kind || "fallback").replaceAll("_", " ") : "the plan"),
        `applied read-out at frame ${mid}`);
  const onFallback = log.frames.findIndex((fr) => fr.fallback > 0 && fr.fallback_kind);
  if (onFallback >= 0) {
    await page.evaluate((i) => window.mpcbReport.seek(i), onFallback);
    const kind = log.frames[onFallback].fallback_kind.replaceAll("_", " ");
    check((await page.locator("#ro-applied").innerText()) === kind, `a frame on the fallback reads "${kind}"`);
  }

  // ---- The drive picker switches drives.
  const ids = await page.evaluate(() => window.mpcbReport.drives.map((d) => d.id));
  const other = ids.find((id) => id.split("_")[0] !== drive.split("_")[0]);
  if (other) {
    await page.selectOption("#pick-scenario", other.split("_")[0]);
    check((await canvas.getAttribute("data-drive")).split("_")[0] === other.split("_")[0], `picker switched to scenario ${other.split("_")[0]}`);
  }
  await page.evaluate((id) => window.mpcbReport.select(id), drive);
  await page.evaluate((i) => window.mpcbReport.seek(i), mid);
  await page.screenshot({ path: shotFile, fullPage: true });
  check(fs.statSync(shotFile).size > 10000, `screenshot saved to ${shotFile}`);
} catch (e) {
  check(false, `test aborted: ${e.message.split("\n")[0]}`);
} finally {
  await close();
}
for (const e of errors) console.error(`FAIL: ${e}`);
failed += errors.length;
clearTimeout(watchdog);
console.log(`browser test: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
