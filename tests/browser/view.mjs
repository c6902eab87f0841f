// The live view and the replay in a real browser: Debian's chromium driven by
// playwright-core (no browser download). Usage:
//   node tests/browser/view.mjs SWARM_BINARY WORK_DIR SCREENSHOT_DIR
// Live: a ring10 run with --live; waits until the page's tick counter passes 100, checks
// the accuracy shown against trace.csv at that tick, clicks a robot and checks its
// posterior panel, saves a screenshot. Replay: `swarm view` of a finished track4 run, the
// same checks at a tick chosen with the slider, then play. Between them, a live run the
// page pauses and steps from the keyboard and then follows into its replay on the same
// address (--live-linger).
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import fs from "node:fs";
import net from "node:net";
import path from "node:path";

const [swarm, work, shots] = process.argv.slice(2);
fs.mkdirSync(work, { recursive: true });
fs.mkdirSync(shots, { recursive: true });

const freePort = () =>
  new Promise((resolve) => {
    const s = net.createServer();
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });

const exited = (child) => new Promise((resolve) => child.on("exit", (code, signal) => resolve({ code, signal })));

function traceExact(dir, tick) {
  const lines = fs.readFileSync(path.join(dir, "trace.csv"), "utf8").trim().split("\n").slice(1);
  let right = 0, scored = 0;
  for (const line of lines) {
    const [t, , truth, estimate] = line.split(",");
    if (Number(t) !== tick || estimate === "") continue;
    scored += 1;
    if (truth === estimate) right += 1;
  }
  return right / scored;
}

// Clicks robot `robot` where the page drew it. The click is dispatched in the same turn of
// the page's event loop as the dot is looked up, so a live frame arriving in between
// cannot move the robot away from under it; where dots overlap, the page picks the nearest,
// which may be another robot: the panel must then show that one.
async function clickRobot(page, robot) {
  const picked = await page.evaluate((r) => {
    const dot = window.swarmView.dots.find((d) => d[2] === r);
    const c = document.getElementById("world"), rect = c.getBoundingClientRect();
    c.dispatchEvent(new MouseEvent("click", {
      bubbles: true,
      clientX: rect.left + dot[0] * rect.width / c.width,
      clientY: rect.top + dot[1] * rect.height / c.height,
    }));
    return window.swarmView.selected;
  }, robot);
  await page.waitForFunction((r) => document.getElementById("robot-id").textContent === String(r), picked);
  await page.waitForFunction(() => Number(document.getElementById("posterior").dataset.cells || 0) > 0);
  return page.evaluate(() => ({
    robot: Number(document.getElementById("robot-id").textContent),
    cells: Number(document.getElementById("posterior").dataset.cells),
    info: document.getElementById("robot-info").textContent,
  }));
}

// Sets a replay's slider to tick 150.
async function go150(page) {
  await page.evaluate(() => {
    const s = document.getElementById("slider");
    s.value = 150;
    s.dispatchEvent(new Event("input"));
  });
  await page.waitForFunction(() => document.getElementById("tick").textContent === "150");
}

// The page's tick once it has not changed for 800 ms (at most 10 s).
async function settledTick(page) {
  let last = -1;
  let since = Date.now();
  for (const end = Date.now() + 10000; Date.now() < end; ) {
    const now = await page.evaluate(() => Number(document.getElementById("tick").textContent));
    if (now !== last) { last = now; since = Date.now(); } else if (Date.now() - since >= 800) return now;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error("the page's tick never settled");
}

function check(what, ok, detail) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}: ${detail}`);
  if (!ok) process.exitCode = 1;
}

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"],
});
try {
  // Live.
  const liveDir = path.join(work, "live-ring10");
  const port = await freePort();
  const run = spawn(swarm, ["run", "--ticks", "100000", "--live", `127.0.0.1:${port}`, "--quiet", "--out", liveDir], { stdio: "inherit" });
  const runExit = exited(run);
  const page = await browser.newPage({ viewport: { width: 1000, height: 1100 } });
  for (let i = 0; ; i++) {
    try { await page.goto(`http://127.0.0.1:${port}/`); break; } catch (e) { if (i > 100) throw e; await new Promise((r) => setTimeout(r, 100)); }
  }
  await page.waitForFunction(() => Number(document.getElementById("tick").textContent) > 100, null, { timeout: 60000 });
  const shown = await page.evaluate(() => ({
    tick: Number(document.getElementById("tick").textContent),
    exact: Number(document.getElementById("exact").dataset.value),
  }));
  const connected = await page.evaluate(() => window.swarmView.connected);
  check("live: the start-up count, every robot connected once the ticks come", connected === 45, `${connected} of 45`);
  const robot = await clickRobot(page, 7);
  check("live: posterior panel", robot.cells === 10 && robot.info.includes("true cell"), JSON.stringify(robot));
  // ring10's robots do not act: no "at target" anywhere on the page.
  const targetShown = await page.evaluate(() => getComputedStyle(document.getElementById("target-box")).display);
  check("live: no at-target figure in a run without targets", targetShown === "none", `display ${targetShown}`);
  await page.waitForTimeout(500);
  // The screenshots of the guides: a laptop's screen and a phone's.
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(shots, "live-ring10.png") });
  const phone = await browser.newPage({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  await phone.goto(`http://127.0.0.1:${port}/`);
  await phone.waitForFunction(() => Number(document.getElementById("tick").textContent) > 0, null, { timeout: 30000 });
  await phone.waitForTimeout(500);
  await phone.screenshot({ path: path.join(shots, "live-ring10-phone.png") });
  await phone.close();
  run.kill("SIGINT");
  await runExit;
  const expected = traceExact(liveDir, shown.tick);
  check("live: accuracy shown", Math.abs(shown.exact - expected) < 1e-9, `tick ${shown.tick}: page ${shown.exact}, trace ${expected}`);

  // A live run the page follows to its end and then to its replay on the same address
  // (--live-linger), showing the last tick first.
  const lingerDir = path.join(work, "linger-ring10");
  const lingerPort = await freePort();
  const lingering = spawn(swarm, ["run", "--ticks", "300", "--tick-rate", "50", "--live", `127.0.0.1:${lingerPort}`, "--live-linger", "60", "--quiet", "--out", lingerDir], { stdio: "inherit" });
  const lingerExit = exited(lingering);
  const after = await browser.newPage({ viewport: { width: 1000, height: 1100 } });
  for (let i = 0; ; i++) {
    try { await after.goto(`http://127.0.0.1:${lingerPort}/`); break; } catch (e) { if (i > 100) throw e; await new Promise((r) => setTimeout(r, 100)); }
  }
  await after.waitForFunction(() => document.getElementById("state").textContent === "live", null, { timeout: 30000 });
  // Held from the page: space pauses, → lets out one tick each, space resumes.
  await after.keyboard.press("Space");
  await after.waitForFunction(() => document.getElementById("state").textContent === "paused", null, { timeout: 10000 });
  const held = await settledTick(after);
  await after.keyboard.press("ArrowRight");
  await after.waitForFunction((t) => Number(document.getElementById("tick").textContent) === t + 1, held, { timeout: 10000 });
  await after.keyboard.press("ArrowRight");
  await after.waitForFunction((t) => Number(document.getElementById("tick").textContent) === t + 2, held, { timeout: 10000 });
  await after.keyboard.press("ArrowRight");
  await after.waitForFunction((t) => Number(document.getElementById("tick").textContent) === t + 3, held, { timeout: 10000 });
  const stepped = await settledTick(after);
  check("live: space pauses the run and → steps it one tick at a time", held < 300 && stepped === held + 3, `held at ${held}, after three steps ${stepped}`);
  await after.keyboard.press("Space");
  await after.waitForFunction(() => document.getElementById("state").textContent !== "paused", null, { timeout: 10000 });
  await after.waitForFunction(() => document.getElementById("state").textContent === "replay" && document.getElementById("tick").textContent === "300", null, { timeout: 60000 });
  const last = await after.evaluate(() => Number(document.getElementById("exact").dataset.value));
  const lastExpected = traceExact(lingerDir, 300);
  check("live to replay: the last tick first, as the trace has it", Math.abs(last - lastExpected) < 1e-9, `tick 300: page ${last}, trace ${lastExpected}`);
  lingering.kill("SIGINT");
  const lingerCode = (await lingerExit).code;
  check("live to replay: Ctrl-C ends the lingering launcher, exit 0", lingerCode === 0, `exit ${lingerCode}`);

  // Replay of a finished walk run.
  const viewDir = path.join(work, "replay-track4");
  const done = spawn(swarm, ["run", "--scenario", "track4", "--ticks", "300", "--quiet", "--out", viewDir], { stdio: "inherit" });
  check("track4 run", (await exited(done)).code === 0, "exit 0");
  const viewPort = await freePort();
  const view = spawn(swarm, ["view", viewDir, "--addr", `127.0.0.1:${viewPort}`, "--for-seconds", "120"], { stdio: ["ignore", "ignore", "inherit"] });
  const replay = await browser.newPage({ viewport: { width: 1000, height: 1100 } });
  for (let i = 0; ; i++) {
    try { await replay.goto(`http://127.0.0.1:${viewPort}/`); break; } catch (e) { if (i > 100) throw e; await new Promise((r) => setTimeout(r, 100)); }
  }
  await replay.waitForFunction(() => !document.getElementById("replay").hidden && Number(document.getElementById("slider").max) === 300);
  await replay.evaluate(() => {
    const s = document.getElementById("slider");
    s.value = 150;
    s.dispatchEvent(new Event("input"));
  });
  await replay.waitForFunction(() => document.getElementById("tick").textContent === "150");
  const replayed = await replay.evaluate(() => Number(document.getElementById("exact").dataset.value));
  const replayExpected = traceExact(viewDir, 150);
  check("replay: accuracy shown", Math.abs(replayed - replayExpected) < 1e-9, `tick 150: page ${replayed}, trace ${replayExpected}`);
  const walker = await clickRobot(replay, 3);
  check("replay: posterior panel", walker.cells === 4 && walker.info.includes("true cell"), JSON.stringify(walker));
  // Replay controls: step forward and back (buttons and arrow keys), type a tick, deselect.
  const tickNow = () => replay.evaluate(() => Number(document.getElementById("tick").textContent));
  await replay.click("#forward");
  await replay.waitForFunction(() => document.getElementById("tick").textContent === "151");
  await replay.keyboard.press("ArrowRight");
  await replay.keyboard.press("ArrowRight");
  await replay.waitForFunction(() => document.getElementById("tick").textContent === "153");
  await replay.click("#back");
  await replay.waitForFunction(() => document.getElementById("tick").textContent === "152");
  check("replay: one tick forward, two by keys, one back", (await tickNow()) === 152, `tick ${await tickNow()}`);
  await replay.fill("#goto", "42");
  await replay.press("#goto", "Enter");
  await replay.waitForFunction(() => document.getElementById("tick").textContent === "42");
  const at42 = await replay.evaluate(() => Number(document.getElementById("exact").dataset.value));
  check("replay: a typed tick, as the trace has it", Math.abs(at42 - traceExact(viewDir, 42)) < 1e-9, `tick 42: page ${at42}, trace ${traceExact(viewDir, 42)}`);
  // Export of the frame on screen: one SVG drawn by the page's own code (one dot per
  // robot, every panel, the tick), and one PNG of the panels' pixels.
  const [svgDownload] = await Promise.all([replay.waitForEvent("download"), replay.click("#svg")]);
  const svg = fs.readFileSync(await svgDownload.path(), "utf8");
  fs.writeFileSync(path.join(shots, "view-track4-frame.svg"), svg);
  const robots = await replay.evaluate(() => window.swarmView.layout.robots);
  const dots = (svg.match(/<path d="M[^"]*a[^"]*" fill="(?!none)/g) || []).length;
  const panels = (svg.match(/data-panel="/g) || []).length;
  check("replay: the frame as SVG, one dot per robot and every panel", svg.startsWith("<svg") && dots === robots && panels === 4 && svg.includes("tick 42</title>") && svgDownload.suggestedFilename().endsWith("tick42.svg"), `${dots} dots of ${robots} robots, ${panels} panels, ${svgDownload.suggestedFilename()}`);
  const [pngDownload] = await Promise.all([replay.waitForEvent("download"), replay.click("#png")]);
  const png = fs.readFileSync(await pngDownload.path());
  check("replay: the frame as PNG", png.subarray(1, 4).toString() === "PNG" && png.length > 10000, `${png.length} bytes, ${pngDownload.suggestedFilename()}`);
  await replay.click("#deselect");
  const cleared = await replay.evaluate(() => ({ id: document.getElementById("robot-id").textContent, selected: window.swarmView.selected, hidden: document.getElementById("deselect").hidden }));
  check("replay: deselect", cleared.id === "–" && cleared.selected === null && cleared.hidden, JSON.stringify(cleared));
  // At 1,000 ticks a second a step skips ticks (the page draws at most ~60 frames a
  // second): the rest of the run is far fewer frames than ticks.
  await replay.selectOption("#speed", "1000");
  await replay.evaluate(() => { window.swarmView.shown = []; });
  await replay.click("#play");
  await replay.waitForFunction(() => document.getElementById("tick").textContent === "300", null, { timeout: 60000 });
  const drawn = await replay.evaluate(() => window.swarmView.shown.length);
  check("replay: 1,000 ticks/s plays to the end in strides", drawn > 0 && drawn < 40, `ticks 42..300 in ${drawn} frames`);
  await replay.selectOption("#speed", "10");
  await go150(replay);
  await replay.click("#play");
  await replay.waitForFunction(() => Number(document.getElementById("tick").textContent) >= 170, null, { timeout: 30000 });
  await replay.click("#play");
  await clickRobot(replay, 3);
  await replay.screenshot({ path: path.join(shots, "view-track4.png"), fullPage: true });
  view.kill("SIGINT");
  await exited(view);
} finally {
  await browser.close();
}
