// Headless Debian Chromium driven by playwright-core (from report/web/node_modules), set up for a
// machine without internet: no first-run, no background networking, no component updates, no
// QUIC, a fresh profile. Shared by browser_test.mjs and screenshots.mjs.
import { createRequire } from "node:module";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const require = createRequire(new URL("../web/package.json", import.meta.url));
let playwright;
try {
  playwright = require("playwright-core");
} catch {
  console.error("playwright-core not found in report/web/node_modules: run `npm ci --prefix report/web` (scripts/setup.sh does it)");
  process.exit(2);
}

export const CHROMIUM = process.env.MPCB_CHROMIUM || "/usr/bin/chromium";

/// A browser context with a fresh profile; close() removes the profile.
export async function launchBrowser({ width = 1280, height = 1000 } = {}) {
  if (!fs.existsSync(CHROMIUM)) {
    console.error(`${CHROMIUM} not found: install Debian's chromium (scripts/setup.sh does it) or set MPCB_CHROMIUM`);
    process.exit(2);
  }
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "mpcb-chromium-"));
  const context = await playwright.chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width, height },
    deviceScaleFactor: 1,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"],
  });
  const close = async () => {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return { context, close };
}

/// Opens report.html and waits until the viewer has started.
export async function openReport(context, htmlFile, errors) {
  const page = context.pages()[0] || (await context.newPage());
  page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
  page.on("console", (m) => { if (m.type() === "error") errors.push(`console error: ${m.text()}`); });
  page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) errors.push(`network request: ${r.url()}`); });
  await page.goto("file://" + path.resolve(htmlFile));
  await page.waitForSelector("body[data-ready='1']", { state: "attached", timeout: 20000 });
  return page;
}
