// End to end in headless Chromium: `pfnav serve` with the built dashboard, driven by
// playwright-core as a user would: load the page, start a mission and see the token move
// through the places and the robot move in the arena, pause, step, fire a transition by hand,
// inject a fall and see the robust net take it, replay a run log and scrub through it.
// Screenshots go to build/e2e/.
//   node e2e/dashboard.test.mjs            (PFNAV_BINARY: the pfnav to serve with)
import { spawn } from "node:child_process";
import { existsSync, mkdirSync } from "node:fs";
import { dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const binary = process.env.PFNAV_BINARY ?? resolve(root, "build/default/src/cli/pfnav");
const artifacts = process.env.PFNAV_E2E_ARTIFACTS ?? resolve(root, "build/e2e");
const port = 20000 + (process.pid % 20000);
const chromiumPath = process.env.CHROMIUM ?? "/usr/bin/chromium";
// Exit 77 (CTest: skipped) when what the test needs is not there; scripts/setup provides it.
for (const [what, path] of [["Chromium", chromiumPath], ["the dashboard build", resolve(here, "../dist/index.html")],
  ["pfnav", binary]]) {
  if (!existsSync(path)) {
    console.log(`dashboard e2e: skipped: no ${what} at ${path} (run scripts/setup)`);
    process.exit(77);
  }
}
const base = `http://127.0.0.1:${port}`;
mkdirSync(artifacts, { recursive: true });

// The corridor: a mission long enough (minutes at 20×) to pause and step it before it ends.
const server = spawn(binary, ["serve", "--port", String(port), "--assets", resolve(here, "../dist"),
  "--speed", "20", "--world", "corridor"], { stdio: ["ignore", "inherit", "inherit"] });
let browser;
const fail = (message) => { throw new Error(message); };
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function waitForServer() {
  for (let i = 0; i < 100; ++i) {
    try { if ((await fetch(`${base}/api/state`)).ok) return; } catch {}
    await sleep(100);
  }
  fail("pfnav serve did not come up");
}

// Pairs of the page's elements matching `selector` whose boxes overlap (by more than half a pixel
// each way: touching edges are no overlap), as "A / B" texts.
async function overlappingLabels(page, selector) {
  return page.$$eval(selector, (nodes) => {
    const boxes = nodes.map((n) => ({ r: n.getBoundingClientRect(), text: n.textContent.trim() }))
      .filter((b) => b.r.width > 0 && b.r.height > 0);
    const found = [];
    for (let i = 0; i < boxes.length; ++i)
      for (let j = i + 1; j < boxes.length; ++j) {
        const a = boxes[i].r, b = boxes[j].r;
        if (a.left + 0.5 < b.right && b.left + 0.5 < a.right && a.top + 0.5 < b.bottom && b.top + 0.5 < a.bottom)
          found.push(`${boxes[i].text} / ${boxes[j].text}`);
      }
    return found;
  });
}

// Every place and transition carries its id and its meaning, and no two labels overlap.
async function checkNetLabels(page, places, transitions) {
  const labels = await page.$$eval("#net .label", (ls) => ls.map((l) => l.textContent));
  if (labels.length !== places + transitions) fail(`${labels.length} net labels for ${places + transitions} nodes`);
  const p2 = await page.textContent('#net .place[data-id="P2"] .label');
  if (!/^P2.*search/i.test(p2)) fail(`P2's label does not say what it is: ${p2}`);
  const overlaps = await overlappingLabels(page, "#net .label");
  if (overlaps.length) fail(`net labels overlap: ${overlaps.slice(0, 5).join("; ")}`);
}

async function checkArenaLabels(page) {
  const overlaps = await overlappingLabels(page, "#arena text, #arena-legend li, #path-legend .path-key");
  if (overlaps.length) fail(`arena labels overlap: ${overlaps.slice(0, 5).join("; ")}`);
}

async function run() {
  await waitForServer();
  browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(base + "/");
  await page.waitForFunction(() => document.querySelectorAll("#net .place").length === 22);
  await page.waitForFunction(() => document.querySelectorAll("#arena .obstacle").length === 2);
  if ((await page.textContent("#place")) !== "P1") fail("the mission does not start in P1");
  // The robust net: labelled, laid out without overlaps; T1 (P1 → P2) enabled by the marking,
  // and its guard shown with the values of its variables.
  await checkNetLabels(page, 22, 53);
  await checkArenaLabels(page);
  await page.waitForSelector('#net .transition.enabled[data-id="T1"]');
  if (await page.$('#net .transition.enabled[data-id="T2"]')) fail("T2 is shown enabled without a token in P2");
  // Too large to read whole, the robust net is shown around the marked place (P1 in the middle
  // of the panel); the wheel zooms (and stops the following), a double click shows it whole.
  if ((await page.getAttribute("#net", "data-following")) !== "true") fail("the robust net is not followed");
  const centred = await page.evaluate(() => {
    const panel = document.querySelector("#net").getBoundingClientRect();
    const p1 = document.querySelector('#net .place[data-id="P1"] circle').getBoundingClientRect();
    return Math.abs(p1.x + p1.width / 2 - (panel.x + panel.width / 2)) < 5 &&
      Math.abs(p1.y + p1.height / 2 - (panel.y + panel.height / 2)) < 5 && p1.width >= 18;
  });
  if (!centred) fail("P1 is not shown centred and readable");
  await page.screenshot({ path: `${artifacts}/00-following.png` });
  const before = await page.getAttribute("#net", "viewBox");
  await page.hover("#net");
  await page.mouse.wheel(0, -300);
  await page.waitForFunction((v) => document.querySelector("#net").getAttribute("viewBox") !== v, before);
  if ((await page.getAttribute("#net", "data-following")) !== "false") fail("zooming did not stop the following");
  await page.dblclick("#net");
  if ((await page.getAttribute("#net", "viewBox")) !== (await page.getAttribute("#net", "data-fit")))
    fail("a double click does not show the whole net");
  await page.click('#net .transition[data-id="T2"] rect', { force: true });
  await page.waitForFunction(() => /guard: target_visible.*now target_visible = 0/.test(document.querySelector("#net-detail").textContent));
  // The rays: a hit ends in a dot, a beam that sees nothing within 130 cm is dashed.
  const rays = await page.$$eval("#arena .ray", (rs) => rs.map((r) => r.classList.contains("far")));
  const dots = await page.$$eval("#arena .ray-hit", (ds) => ds.filter((d) => d.style.display !== "none").length);
  if (rays.length !== 3 || dots !== rays.filter((far) => !far).length) fail(`rays ${rays} and hit dots ${dots} disagree`);
  // The time series: a real chart with its axes and legend.
  for (const text of ["front IR (cm)", "target (px)", "FIS walk (cm)"])
    if (!(await page.textContent("#series .u-legend")).includes(text)) fail(`the chart's legend lacks ${text}`);
  // The FIS panel: each rule's text, each input's term degrees, the control surface.
  const rules = await page.$$eval("#fis .rule-list li", (ls) => ls.map((l) => l.textContent));
  if (rules.length !== 36 || !rules.every((r) => /^if front is \w+ and left is \w+ and right is \w+ then action is \w+/.test(r)))
    fail(`the FIS panel does not list the 36 rules as text: ${rules.slice(0, 2)}`);
  if (!/front: \w+ \d\.\d\d/.test(await page.textContent("#fis .fis-terms"))) fail("no term degrees in the FIS panel");
  if (!(await page.textContent("#fis .surface-note")).includes("action over front (→) × left (↑), right ="))
    fail("the control surface does not say what it shows");
  await page.screenshot({ path: `${artifacts}/01-loaded.png`, fullPage: true });

  // Start: the token leaves P1 and the robot moves.
  const x0 = await page.getAttribute("#arena .robot", "data-x");
  await page.click("#start");
  await page.waitForFunction(() => document.querySelector("#place").textContent !== "P1");
  await page.waitForFunction((x) => document.querySelector("#arena .robot").dataset.x !== x, x0,
    { timeout: 20000 });
  // Sampled until two places are seen: a loaded CI machine may keep one place for seconds.
  const visited = new Set();
  for (let i = 0; i < 400 && visited.size < 2; ++i) {
    visited.add(await page.textContent("#place"));
    await sleep(100);
  }
  if (visited.size < 2) fail(`the token did not move through the places in 40 s: ${[...visited]}`);
  // The map mission's own map is drawn under the arena; the path is coloured by place.
  await page.waitForFunction(() => (document.querySelector("#arena image.map")?.getAttribute("href") ?? "").startsWith("data:image/png"),
    null, { timeout: 20000 });
  await page.waitForSelector("#path-legend .path-key");
  await checkArenaLabels(page);
  await page.screenshot({ path: `${artifacts}/02-running.png`, fullPage: true });

  // Pause: nothing moves; step: one cycle.
  await page.click("#pause");
  await page.waitForFunction(() => document.querySelector("#status").dataset.running === "false");
  await sleep(300);
  const paused = Number(await page.textContent("#cycle"));
  await sleep(400);
  if (Number(await page.textContent("#cycle")) !== paused) fail("the mission ran while paused");
  await page.click("#step");
  await page.waitForFunction((c) => Number(document.querySelector("#cycle").textContent) === c + 1,
    paused);

  // Reset keeps the served world; then fire T1 by hand: the token goes to P2, and the header and
  // the event list say so.
  await page.click("#reset");
  await page.waitForFunction(() => document.querySelector("#cycle").textContent === "0");
  if ((await page.textContent("#world")) !== "corridor") fail("Reset changed the served world");
  await page.waitForFunction(() => document.querySelectorAll("#arena .obstacle").length === 2);
  await page.selectOption("#transition", "T1");
  await page.click("#fire");
  await page.waitForFunction(() =>
    document.querySelector('#net .place[data-id="P2"]').classList.contains("marked"));
  await page.waitForFunction(() => document.querySelector("#place").textContent === "P2");
  await page.waitForFunction(() => document.querySelector("#events").textContent.includes("T1: P1 → P2"));
  await page.screenshot({ path: `${artifacts}/03-fired-T1.png`, fullPage: true });
  // A transition that is not enabled: the page says so.
  await page.selectOption("#transition", "T9");
  await page.click("#fire");
  await page.waitForFunction(() => document.querySelector("#error").textContent.includes("not enabled"));

  // A fall while searching: the robust net goes to P11 (getting up).
  await page.click("#fall");
  await page.click("#step");
  await page.waitForFunction(() =>
    document.querySelector('#net .place[data-id="P11"]').classList.contains("marked"));
  await page.waitForSelector("#arena .fall");  // marked where it fell, and listed
  await page.waitForFunction(() => document.querySelector("#events").textContent.includes("fall"));
  await page.screenshot({ path: `${artifacts}/04-fallen.png`, fullPage: true });

  // Replay a run log of another world: scrub to its start and to its end.
  const log = `${artifacts}/replayed.log`;
  const made = spawn(binary, ["run", "--world", "config2", "--seed", "2", "--log", log],
    { stdio: "ignore" });
  await new Promise((r) => made.on("exit", r));
  await page.setInputFiles("#replay-file", log);
  await page.waitForFunction(() => document.querySelector("#replay-status").textContent.startsWith("replaying"));
  await page.waitForFunction(() => document.querySelectorAll("#arena .obstacle").length === 4);  // config2
  const cycles = Number(await page.getAttribute("#scrub", "max")) + 1;
  if (cycles < 20) fail(`the replayed log has only ${cycles} cycles`);
  if (!(await page.textContent("#events")).includes("T10")) fail("the replay's end is not the knock-down");
  await page.screenshot({ path: `${artifacts}/05-replay-end.png`, fullPage: true });
  await page.$eval("#scrub", (e) => { e.value = "0"; e.dispatchEvent(new Event("input")); });
  await page.waitForFunction(() => document.querySelector("#replay-status").textContent.startsWith("replaying: cycle 1 "));
  if ((await page.textContent("#events")).includes("T10")) fail("scrubbing back did not rewind");
  await page.screenshot({ path: `${artifacts}/06-replay-start.png`, fullPage: true });
  await page.click("#live");
  await page.waitForFunction(() => document.querySelector("#replay-status").textContent === "live");
  if (errors.length) fail(`page errors: ${errors.join("; ")}`);
  await paperNet(page);
  await harshLink(page);
}

// Starts `pfnav serve ARGS...` on another port and loads the dashboard from it; the server is
// stopped when `body` ends.
async function withServer(page, offset, args, body) {
  const p = port + offset;
  const server = spawn(binary, ["serve", "--port", String(p), "--assets", resolve(here, "../dist"), ...args],
    { stdio: ["ignore", "inherit", "inherit"] });
  try {
    for (let i = 0; i < 100; ++i) {
      try { if ((await fetch(`http://127.0.0.1:${p}/api/state`)).ok) break; } catch {}
      await sleep(100);
    }
    await page.goto(`http://127.0.0.1:${p}/`);
    await body();
  } finally {
    server.kill("SIGTERM");
  }
}

// Over a link with every fault at once: the link panel's statistics, its losses among the events.
async function harshLink(page) {
  await withServer(page, 2, ["--link", "inproc", "--link-faults", "harsh", "--speed", "100", "--start"], async () => {
    await page.waitForFunction(() => !document.querySelector("#link-panel").hidden);
    await page.waitForFunction(() => document.querySelector("#events").textContent.includes("link lost"),
      null, { timeout: 60000 });
    if (!(await page.textContent("#link")).includes("retransmissions")) fail("the link panel lacks its statistics");
    await page.screenshot({ path: `${artifacts}/08-harsh-link.png`, fullPage: true });
  });
}

// The paper's mission in the cluttered arena, fast: its net laid out and labelled, and the
// collisions its wall follower makes marked in the arena and listed among the events.
async function paperNet(page) {
  await withServer(page, 1, ["--mission", "paper", "--world", "cluttered", "--seed", "3", "--speed", "1000", "--start"], async () => {
    await page.waitForFunction(() => document.querySelectorAll("#net .place").length === 10);
    await checkNetLabels(page, 10, 14);
    // The paper's wall follower runs its FIS: the rules that fire are shown active.
    await page.waitForSelector("#fis .rule-list li.active", { timeout: 30000 });
    await page.waitForSelector("#arena .collision", { timeout: 60000 });
    await page.waitForFunction(() => document.querySelector("#events").textContent.includes("collision"));
    await checkArenaLabels(page);
    await page.screenshot({ path: `${artifacts}/07-paper-net-collisions.png`, fullPage: true });
  });
}

try {
  await run();
  console.log(`dashboard e2e: passed (screenshots in ${artifacts})`);
} catch (e) {
  console.error(`dashboard e2e: FAILED: ${e.stack}`);
  process.exitCode = 1;
  const pages = browser?.contexts().flatMap((c) => c.pages()) ?? [];
  if (pages[0]) await pages[0].screenshot({ path: `${artifacts}/failure.png` }).catch(() => {});
} finally {
  await browser?.close();
  server.kill("SIGTERM");
}
