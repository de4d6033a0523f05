// An animated GIF of one replay, for slides. Usage:
//   node report/test/export_gif.mjs REPORT_HTML DRIVE_ID OUT.gif [FROM_S TO_S] [--fps N] [--width PX]
// Plays DRIVE_ID (e.g. TI_0) of the report frame by frame in headless Chromium, grabs the scene
// canvas (scaled to --width, default 640) at --fps (default 10, at most the log's frame rate) and
// encodes it with gifenc (report/web/node_modules). FROM_S/TO_S cut a time window.
import fs from "node:fs";
import { createRequire } from "node:module";
import { launchBrowser, openReport } from "./browser.mjs";

const require = createRequire(new URL("../web/package.json", import.meta.url));
const { GIFEncoder, quantize, applyPalette } = require("gifenc");

const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(name);
  if (i < 0) return dflt;
  const v = Number(args[i + 1]);
  args.splice(i, 2);
  return v;
};
const fps = opt("--fps", 10), width = opt("--width", 640);
const [htmlFile, driveId, outFile, from, to] = args;
if (!htmlFile || !driveId || !outFile) {
  console.error("usage: node export_gif.mjs REPORT_HTML DRIVE_ID OUT.gif [FROM_S TO_S] [--fps N] [--width PX]");
  process.exit(2);
}
const errors = [];
const { context, close } = await launchBrowser({ width: 1200, height: 700 });
try {
  const page = await openReport(context, htmlFile, errors);
  const info = await page.evaluate((id) => {
    const r = window.mpcbReport;
    const d = r.drives.find((x) => x.id === id);
    if (!d) return null;
    r.select(id);
    return { frames: d.frames, times: Array.from({ length: d.frames }, (_, i) => r.frameData(i).t) };
  }, driveId);
  if (!info) throw new Error(`drive ${driveId} is not in the report`);
  const t0 = from !== undefined ? Number(from) : info.times[0];
  const t1 = to !== undefined ? Number(to) : info.times.at(-1);
  const picks = [];
  for (let t = t0; t <= t1 + 1e-9; t += 1 / fps) {
    const i = info.times.findIndex((x) => x >= t - 1e-9);
    if (i >= 0 && picks.at(-1) !== i) picks.push(i);
  }
  const gif = GIFEncoder();
  let w = 0, h = 0;
  for (const i of picks) {
    const frame = await page.evaluate(({ i, width }) => {
      window.mpcbReport.seek(i);
      const c = document.getElementById("scene");
      const o = document.createElement("canvas");
      o.width = width;
      o.height = Math.round((width * c.height) / c.width);
      const g = o.getContext("2d");
      g.drawImage(c, 0, 0, o.width, o.height);
      const bytes = g.getImageData(0, 0, o.width, o.height).data;  // raw RGBA, sent as base64
      let bin = "";
      for (let k = 0; k < bytes.length; k += 0x8000) bin += String.fromCharCode.apply(null, bytes.subarray(k, k + 0x8000));
      return { w: o.width, h: o.height, data: btoa(bin) };
    }, { i, width });
    w = frame.w;
    h = frame.h;
    const rgba = new Uint8Array(Buffer.from(frame.data, "base64"));
    const palette = quantize(rgba, 256);
    gif.writeFrame(applyPalette(rgba, palette), w, h, { palette, delay: Math.round(1000 / fps) });
  }
  gif.finish();
  fs.writeFileSync(outFile, gif.bytes());
  console.log(`export_gif: ${outFile} (${picks.length} frames, ${w}×${h}, ${(fs.statSync(outFile).size / 1024).toFixed(0)} KiB)`);
} finally {
  await close();
}
if (errors.length) { for (const e of errors) console.error(e); process.exit(1); }
