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

// A phone's screenshot (390 x 844, twice the pixels) of a replay at `tick`.
async function phoneShot(browser, url, tick, file) {
  const phone = await browser.newPage({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  await phone.goto(url);
  await phone.waitForFunction(() => !document.getElementById("replay").hidden);
  await phone.fill("#goto", tick);
  await phone.press("#goto", "Enter");
  await phone.waitForFunction((t) => document.getElementById("tick").textContent === t, tick);
  await phone.waitForTimeout(300);
  await phone.screenshot({ path: file });
  await phone.close();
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

// Robots drawn in an exported SVG: the page fills its dots one path per colour, each dot
// two half-circle arcs, the first of them with a positive sweep.
function svgDots(svg) {
  let n = 0;
  for (const [, d] of svg.matchAll(/<path d="([^"]*)" fill="(?!none)/g)) n += (d.match(/a[\d.]+ [\d.]+ 0 1 0 [\d.]+ 0/g) || []).length;
  return n;
}

// Per cell at `tick` of a run's trace: robots there, robots estimating they are there, and
// robots there whose estimate is right.
function traceCells(dir, tick, cells) {
  const out = Array.from({ length: cells }, () => ({ here: 0, believe: 0, right: 0 }));
  const truths = [];
  for (const line of fs.readFileSync(path.join(dir, "trace.csv"), "utf8").trim().split("\n").slice(1)) {
    const [t, robot, truth, estimate] = line.split(",");
    if (Number(t) !== tick) continue;
    truths[Number(robot)] = Number(truth);
    out[Number(truth)].here += 1;
    if (estimate !== "") {
      out[Number(estimate)].believe += 1;
      if (estimate === truth) out[Number(truth)].right += 1;
    }
  }
  return { cells: out, truths };
}

// Quantiles of a list of milliseconds, as text.
function spread(ms) {
  const s = [...ms].sort((a, b) => a - b), q = (f) => s[Math.min(s.length - 1, Math.floor(f * s.length))];
  return `median ${q(0.5).toFixed(1)} ms, 95th percentile ${q(0.95).toFixed(1)} ms, max ${s[s.length - 1].toFixed(1)} ms over ${s.length} redraws`;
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
  // A fault from the page: kill the selected robot; the run counts it dead, the curves
  // mark it, and the report lists it (checked once the run is over).
  await page.click("#kill");
  await page.waitForFunction(() => document.getElementById("dead").textContent === "1", null, { timeout: 30000 });
  const marked = await page.evaluate(() => ({ marks: window.swarmView.marks, note: document.getElementById("fault-note").textContent }));
  check("live: kill from the page, the robot dead and marked on the timeline", marked.marks.length === 1 && marked.marks[0].what === `kill robot ${robot.robot}` && marked.note.includes(`kill robot ${robot.robot}`), JSON.stringify(marked));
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
  const injected = JSON.parse(fs.readFileSync(path.join(liveDir, "report.json"), "utf8")).injected || [];
  check("live: the report lists the fault injected from the page", injected.length === 1 && injected[0].what === `kill robot ${robot.robot}` && injected[0].outcome === "signalled", JSON.stringify(injected));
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
  const heldRobot = await clickRobot(after, 5);
  check("live: the robot panel is of the tick the header shows", heldRobot.info.startsWith(`tick ${stepped}:`), `header ${stepped}, panel "${heldRobot.info}"`);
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
  const dots = svgDots(svg);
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
  await replay.setViewportSize({ width: 1280, height: 800 });
  await replay.waitForTimeout(300);
  await replay.screenshot({ path: path.join(shots, "view-track4.png") });
  await phoneShot(browser, `http://127.0.0.1:${viewPort}/`, "170", path.join(shots, "view-track4-phone.png"));
  view.kill("SIGINT");
  await exited(view);

  // A swarm that spreads: the page shows the distance of the occupancy to its target, as
  // the trace has it, and no at-target figure.
  const spreadDir = path.join(work, "replay-spread");
  const spreading = spawn(swarm, ["run", "--scenario", "ring10-spread", "--ticks", "60", "--quiet", "--out", spreadDir], { stdio: "inherit" });
  check("ring10-spread run", (await exited(spreading)).code === 0, "exit 0");
  const spreadPort = await freePort();
  const spreadView = spawn(swarm, ["view", spreadDir, "--addr", `127.0.0.1:${spreadPort}`, "--for-seconds", "120"], { stdio: ["ignore", "ignore", "inherit"] });
  const spreadPage = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  for (let i = 0; ; i++) {
    try { await spreadPage.goto(`http://127.0.0.1:${spreadPort}/`); break; } catch (e) { if (i > 100) throw e; await new Promise((r) => setTimeout(r, 100)); }
  }
  await spreadPage.waitForFunction(() => Number(document.getElementById("slider").max) === 60);
  const target = JSON.parse(fs.readFileSync(path.join(spreadDir, "report.json"), "utf8")).control.target_occupancy;
  for (const tick of [17, 60]) {
    await spreadPage.fill("#goto", String(tick));
    await spreadPage.press("#goto", "Enter");
    await spreadPage.waitForFunction((t) => document.getElementById("tick").textContent === String(t), tick);
    const shown = await spreadPage.evaluate(() => ({
      distance: Number(document.getElementById("distance").dataset.value),
      distanceBox: getComputedStyle(document.getElementById("distance-box")).display,
      targetBox: getComputedStyle(document.getElementById("target-box")).display,
    }));
    const { cells: here } = traceCells(spreadDir, tick, 10);
    const robots = here.reduce((a, c) => a + c.here, 0);
    const expected = 0.5 * here.reduce((a, c, j) => a + Math.abs(c.here / robots - target[j]), 0);
    check(`spread: the distance to the target occupancy at tick ${tick}, as the trace has it`, Math.abs(shown.distance - expected) < 1e-9 && shown.distanceBox !== "none" && shown.targetBox === "none", `page ${shown.distance}, trace ${expected}, boxes ${shown.distanceBox}/${shown.targetBox}`);
  }
  spreadView.kill("SIGINT");
  await exited(spreadView);

  // 5,000 robots (ring10 at its density, one process: the view reads the same trace): the
  // cells show their aggregates, robots appear where zooming makes room for them, a robot
  // is picked by index, and every redraw is timed (measured here, not asserted).
  const bigDir = path.join(work, "replay-5000");
  const big = spawn(swarm, ["run", "--robots", "5000", "--keep-density", "--ticks", "40", "--in-process", "--quiet", "--out", bigDir], { stdio: "inherit" });
  check("5,000-robot run", (await exited(big)).code === 0, "exit 0");
  const bigPort = await freePort();
  const bigView = spawn(swarm, ["view", bigDir, "--addr", `127.0.0.1:${bigPort}`, "--for-seconds", "120"], { stdio: ["ignore", "ignore", "inherit"] });
  const crowd = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  for (let i = 0; ; i++) {
    try { await crowd.goto(`http://127.0.0.1:${bigPort}/`); break; } catch (e) { if (i > 100) throw e; await new Promise((r) => setTimeout(r, 100)); }
  }
  await crowd.waitForFunction(() => Number(document.getElementById("slider").max) === 40);
  await crowd.fill("#goto", "40");
  await crowd.press("#goto", "Enter");
  await crowd.waitForFunction(() => document.getElementById("tick").textContent === "40");
  const shownCells = await crowd.evaluate(() => window.swarmView.aggregate);
  const { cells: trueCells, truths } = traceCells(bigDir, 40, 10);
  const agree = shownCells.every((c, j) => c.here === trueCells[j].here && c.believe === trueCells[j].believe && c.status[0] === trueCells[j].right && c.status.reduce((a, b) => a + b) === c.here);
  check("5,000 robots: every cell's aggregate at the last tick as the trace has it", agree, shownCells.map((c, j) => `${j}: ${c.here} here, ${c.believe} estimated, ${c.status[0]} right`).join("; "));
  const whole = await crowd.evaluate(() => ({ ...window.swarmView.drawn, how: document.getElementById("world-how").textContent }));
  check("5,000 robots: at full view every cell is its aggregate and the page says a jump world's dots are made up", whole.dots === 0 && whole.summarised === 10 && whole.how.includes("made up"), JSON.stringify(whole));
  const [bigSvg] = await Promise.all([crowd.waitForEvent("download"), crowd.click("#svg")]);
  const bigText = fs.readFileSync(await bigSvg.path(), "utf8");
  const worldPart = bigText.slice(bigText.indexOf('data-panel="world"'), bigText.indexOf('data-panel="occupancy"'));
  const worldElements = (worldPart.match(/<(path|rect|text)/g) || []).length;
  check("5,000 robots: the world panel is drawn with a few elements per cell, not one per robot", worldElements > 10 && worldElements <= 20 * 10, `${worldElements} SVG elements for 10 cells`);
  await crowd.screenshot({ path: path.join(shots, "view-5000.png") });
  await phoneShot(browser, `http://127.0.0.1:${bigPort}/`, "40", path.join(shots, "view-5000-phone.png"));
  const fullTimes = await crowd.evaluate(() => {
    const v = window.swarmView;
    v.drawTimes.length = 0;
    for (let i = 0; i < 60; i++) v.redraw();
    return [...v.drawTimes];
  });
  // Zoom in with the wheel on cell 7's middle until its robots are dots.
  const middle = await crowd.evaluate(() => {
    const c = document.getElementById("world"), r = c.getBoundingClientRect();
    const poly = window.swarmView.layout.cells[7], [x0, y0, x1, y1] = window.swarmView.layout.bounds;
    const cx = (poly[0][0] + poly[1][0]) / 2, cy = (poly[0][1] + poly[2][1]) / 2;
    const s = Math.min((c.width - 32) / (x1 - x0), (c.height - 32) / (y1 - y0));
    return [r.left + (16 + (cx - x0) * s) * r.width / c.width, r.top + (c.height - 16 - (cy - y0) * s) * r.height / c.height];
  });
  await crowd.mouse.move(middle[0], middle[1]);
  for (let i = 0; i < 6; i++) { await crowd.mouse.wheel(0, -100); await crowd.waitForTimeout(50); }
  await crowd.waitForFunction(() => window.swarmView.drawn.dots > 0);
  const zoomed = await crowd.evaluate(() => {
    const v = window.swarmView, c = document.getElementById("world");
    const inView = v.dots.every(([x, y]) => x >= -8 && y >= -8 && x <= c.width + 8 && y <= c.height + 8);
    const cellsOf = [...new Set(v.dots.map(([, , i]) => v.frame.robots[i][0]))];
    return { zoom: v.view.zoom, dots: v.dots.length, inView, cellsOf };
  });
  check("5,000 robots: zoomed in on cell 7 its robots are dots, and only robots in view are drawn", zoomed.zoom > 2 && zoomed.dots > 0 && zoomed.dots < 5000 && zoomed.inView && zoomed.cellsOf.includes(7), JSON.stringify(zoomed));
  await crowd.screenshot({ path: path.join(shots, "view-5000-zoomed.png") });
  const zoomTimes = await crowd.evaluate(() => {
    const v = window.swarmView;
    v.drawTimes.length = 0;
    for (let i = 0; i < 60; i++) { v.view.dx += i % 2 ? 3 : -3; v.redraw(); }
    return v.drawTimes;
  });
  const clicked = await clickRobot(crowd, zoomed.cellsOf.includes(7) ? (await crowd.evaluate(() => window.swarmView.dots.find(([, , i]) => window.swarmView.frame.robots[i][0] === 7)[2])) : 0);
  check("5,000 robots: a robot clicked when zoomed in shows its posterior", clicked.cells === 10 && clicked.info.includes(`true cell ${truths[clicked.robot]}`), JSON.stringify(clicked));
  await crowd.fill("#pick", "4321");
  await crowd.press("#pick", "Enter");
  await crowd.waitForFunction(() => document.getElementById("robot-id").textContent === "4321");
  await crowd.waitForFunction(() => document.getElementById("robot-info").textContent.startsWith("tick 40"));
  const typed = await crowd.evaluate(() => document.getElementById("robot-info").textContent);
  check("5,000 robots: a robot picked by its index, its true cell as the trace has it", typed.includes(`true cell ${truths[4321]},`), typed);
  // Every tick of the run in turn, each frame drawn whole (world, occupancy, curves and
  // the picked robot's panel), zoomed out.
  await crowd.click("#zoom-fit");
  const frameTimes = await crowd.evaluate(async () => {
    const v = window.swarmView;
    v.frameTimes.length = 0;
    for (let t = 1; t <= 40; t++) {
      const s = document.getElementById("goto");
      s.value = t;
      s.dispatchEvent(new Event("change"));
      await new Promise((r) => setTimeout(r, 30));
    }
    return [...v.frameTimes];
  });
  console.log(`info 5,000 robots, a whole frame (every panel): ${spread(frameTimes)}`);
  console.log(`info 5,000 robots, world redraw at full view: ${spread(fullTimes)}`);
  console.log(`info 5,000 robots, world redraw zoomed in: ${spread(zoomTimes)}`);
  bigView.kill("SIGINT");
  await exited(bigView);
} finally {
  await browser.close();
}
