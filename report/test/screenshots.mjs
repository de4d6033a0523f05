// Screenshots of the replay, one per scenario, for the README. Usage:
//   node report/test/screenshots.mjs REPORT_HTML OUT_DIR [SC=t ...]
// For each scenario of the report it takes its first embedded success (else its first drive), and
// a moment where something happens: the frame of largest steering (lane change, avoidance, the
// turn), unless SC=t gives the time in seconds. Writes OUT_DIR/<SC>.png (the replay section:
// scene, controls, read-out, timeline). scripts/report_screenshots.sh wraps this.
import fs from "node:fs";
import path from "node:path";
import { launchBrowser, openReport } from "./browser.mjs";

const [htmlFile, outDir, ...overrides] = process.argv.slice(2);
if (!htmlFile || !outDir) {
  console.error("usage: node screenshots.mjs REPORT_HTML OUT_DIR [SC=t ...]");
  process.exit(2);
}
const at = Object.fromEntries(overrides.map((o) => o.split("=")).map(([k, v]) => [k, Number(v)]));
fs.mkdirSync(outDir, { recursive: true });
const errors = [];
const { context, close } = await launchBrowser({ width: 1200, height: 1200 });
try {
  const page = await openReport(context, htmlFile, errors);
  const drives = await page.evaluate(() => window.mpcbReport.drives);
  for (const sc of [...new Set(drives.map((d) => d.scenario))]) {
    const d = drives.find((x) => x.scenario === sc && x.outcome === "success") || drives.find((x) => x.scenario === sc);
    const frame = await page.evaluate(({ id, t, sc }) => {
      const r = window.mpcbReport;
      r.select(id);
      const n = r.drives.find((x) => x.id === id).frames;
      const frames = Array.from({ length: n }, (_, i) => r.frameData(i));
      if (Number.isFinite(t)) return frames.findIndex((f) => f.t >= t - 1e-9);
      // Score: steering over ±0.5 s (normalised) plus the agents in view (scene 55–90 m wide).
      const canvas = document.getElementById("scene");
      const w = sc === "TI" || sc === "SD" ? 55 : 90, h = (w * canvas.clientHeight) / canvas.clientWidth;
      const steer = frames.map((_, i) => {
        let s = 0;
        for (let j = Math.max(0, i - 5); j <= Math.min(n - 1, i + 5); ++j) s += Math.abs(frames[j].ego.delta);
        return s;
      });
      const top = Math.max(...steer, 1e-9);
      let best = 0, score = -1;
      for (let i = 0; i < n; ++i) {
        const e = frames[i].ego;
        const seen = frames[i].agents.filter((a) => Math.abs(a.x - e.x) < 0.45 * w && Math.abs(a.y - e.y) < 0.45 * h).length;
        const s = (0.8 * steer[i]) / top + Math.min(seen, 6);
        if (s > score + 1e-9) { score = s; best = i; }
      }
      return best;
    }, { id: d.id, t: at[sc], sc });
    await page.evaluate((i) => window.mpcbReport.seek(i), Math.max(0, frame));
    await page.waitForTimeout(200);  // the timeline cursor
    const file = path.join(outDir, `${sc}.png`);
    await page.locator("#replay").screenshot({ path: file });
    console.log(`screenshots: ${file} (${d.id}, frame ${frame})`);
  }
} finally {
  await close();
}
if (errors.length) { for (const e of errors) console.error(e); process.exit(1); }
