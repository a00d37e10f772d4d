// Opens a race report in headless Chromium as a person would and checks that it works:
// no console errors, the five plots and both replay canvases render, and the scrubber moves the cars.
//   node web/test/report_test.mjs REPORT.html SCREENSHOT.png [--tracks]
// --tracks: the race tracked (lanes.method tracks): a sixth plot (NPC speed, true and tracked)
// and the tracker's boxes in the close-up, each on an NPC.
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";

const [report, screenshot, flag] = process.argv.slice(2);
const tracks = flag === "--tracks";
const plotCount = tracks ? 6 : 5;
if (!report || !screenshot) {
  console.error("usage: report_test.mjs REPORT.html SCREENSHOT.png");
  process.exit(2);
}
const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
};

const browser = await chromium.launch({ executablePath, args: ["--no-sandbox"] });
try {
  const page = await browser.newPage({ viewport: { width: 1360, height: 1000 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("requestfailed", (r) => errors.push("request failed: " + r.url()));
  const external = [];
  page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) external.push(r.url()); });
  await page.goto(pathToFileURL(report).href, { waitUntil: "load" });

  check(errors.length === 0, `no console errors (${errors.join(" | ") || "none"})`);
  check(external.length === 0, `nothing fetched from the network (${external.length} requests)`);
  const plots = await page.locator(".uplot").count();
  check(plots === plotCount, `${plotCount} uPlot plots rendered (${plots})`);
  const plotCanvases = await page.evaluate(() =>
    [...document.querySelectorAll(".uplot canvas")].filter((c) => c.width > 100 && c.height > 100).length);
  check(plotCanvases === plotCount, `each plot has a drawn canvas (${plotCanvases})`);
  const title = await page.textContent("#title");
  check(/slipstream race report: /.test(title), `title names the scenario (${title})`);
  const rows = await page.locator("#score tr").count();
  check(rows >= 7, `score table filled (${rows} rows)`);

  // Non-background pixels in a canvas: the drawing really happened.
  const inked = (id) => page.evaluate((canvasId) => {
    const c = document.getElementById(canvasId);
    const px = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < px.length; i += 4) if (px[i] > 0) ++n;
    return n;
  }, id);
  check((await inked("map")) > 2000, "the track map is drawn");

  const before = await page.evaluate(() => window.slipstreamReport.state());
  const tEnd = Number(await page.getAttribute("#scrubber", "max"));
  check(tEnd > 10, `the scrubber spans the race (${tEnd} s)`);
  // Drag the scrubber as a user would: the range input, then its input event.
  const box = await page.locator("#scrubber").boundingBox();
  await page.mouse.click(box.x + box.width * 0.5, box.y + box.height / 2);
  const after = await page.evaluate(() => window.slipstreamReport.state());
  check(after.t > 0.3 * tEnd && after.t < 0.7 * tEnd, `clicking mid-scrubber moves to mid-race (t = ${after.t})`);
  const moved = after.cars.filter((c, i) => Math.hypot(c.x - before.cars[i].x, c.y - before.cars[i].y) > 50).length;
  check(moved === after.cars.length, `every car moved (${moved}/${after.cars.length})`);
  const clock = await page.textContent("#clock");
  check(clock === `${after.t.toFixed(1)} s`, `the clock shows the scrubber time (${clock})`);
  const scanInfo = await page.textContent("#scan-info");
  check(/^scan at /.test(scanInfo), `the close-up shows a scan (${scanInfo})`);
  check((await inked("closeup")) > 500, "the close-up is drawn");
  if (tracks) {
    // The first scan after the first second with three or more tracks, replayed there.
    const at = await page.evaluate(() => {
      const d = JSON.parse(document.getElementById("race-data").textContent).tracks;
      const k = d.cars.findIndex((cars, i) => d.t[i] > 1 && cars.length >= 3);
      if (k < 0) return null;
      window.slipstreamReport.render(d.t[k]);
      return d.t[k];
    });
    const shown = await page.evaluate(() => window.slipstreamReport.state());
    const onNpc = shown.tracks.filter((tr) =>
      shown.cars.slice(1).some((c) => Math.hypot(c.x - tr.x, c.y - tr.y) < 3)).length;
    check(at !== null && onNpc === shown.tracks.length,
      `the close-up's tracks at ${at} s lie on NPCs (${onNpc} of ${shown.tracks.length})`);
    const visible = await page.isVisible("#plot-npc-speed");
    check(visible, "the NPC speed plot is shown");
  }
  await page.screenshot({ path: screenshot, fullPage: true });
  check(errors.length === 0, `still no console errors after scrubbing (${errors.join(" | ") || "none"})`);
} finally {
  await browser.close();
}
if (failures.length) {
  console.error(`report_test: ${failures.length} check(s) failed`);
  process.exit(1);
}
console.log("report_test: all checks passed");
