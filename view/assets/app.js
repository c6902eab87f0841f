// The swarm view: one page for a live run (an event stream of frames) and for a replay
// (any tick on request). No library: canvas drawing only.
"use strict";

const COLORS = ["#2a9d3a", "#f0a020", "#d03030", "#aaaaaa", "#000000"];
const LINES = { exact: "#d03030", within: "#2060c0", prediction: "#999999", entropy: "#8a2be2", target: "#2a9d3a", distance: "#c07a00" };
const MARK = "#b000b0"; // an injected fault on the timeline
const state = { layout: null, points: [], frame: null, selected: null, playing: false, live: true, dots: [], shown: [] };
window.swarmView = state; // for the browser tests

const $ = (id) => document.getElementById(id);
const pct = (v) => (v === null || v === undefined ? "–" : (100 * v).toFixed(1) + " %");

async function start() {
  state.layout = await (await fetch("layout.json")).json();
  const L = state.layout;
  state.live = L.mode === "live";
  $("title").textContent = `${L.scenario} · seed ${L.seed} · ${L.robots} robots · ${L.mode}`;
  $("ticks").textContent = L.ticks;
  $("target-box").hidden = !L.targets;
  $("distance-box").hidden = !L.target_occupancy;
  fitWorld();
  $("world").addEventListener("click", pick);
  setUpZoom();
  $("pick").onchange = () => { if ($("pick").value !== "") select(Number($("pick").value)); };
  $("pick").max = L.robots - 1;
  $("world-how").textContent = L.drawn === "to-scale"
    ? "cells to scale, robots at their simulated positions"
    : "a jump world: cells keep their areas, stretched to fill the panel, and a dot's place in its cell is made up";
  $("deselect").onclick = deselect;
  $("png").onclick = exportPng;
  $("svg").onclick = exportSvg;
  document.addEventListener("keydown", (e) => { if (e.key === "Escape") deselect(); });
  state.marks = L.injected || [];
  if (state.live) {
    setUpPacing();
    setUpFaults();
    const events = new EventSource("events");
    events.onmessage = (e) => {
      const msg = JSON.parse(e.data);
      state.points.push(...msg.points);
      if (msg.frame) show(msg.frame);
      if (msg.pace) showPace(msg.pace);
      if (msg.injected) state.marks = msg.injected;
      state.connected = msg.connected;
      if (!state.frame && !msg.finished) {
        $("state").textContent = `starting: ${msg.connected} of ${L.robots} robots connected`;
        return;
      }
      if (msg.finished) { $("pacing").hidden = true; $("faults").hidden = true; state.finished = true; }
      $("state").textContent = msg.finished ? "run finished" : state.pace && state.pace.paused ? "paused" : "live";
      if (msg.finished && !msg.frame && msg.points.length === 0) { events.close(); awaitReplay(); }
    };
    events.onerror = () => { $("state").textContent = "run ended"; events.close(); awaitReplay(); };
  } else {
    const all = await (await fetch("points")).json();
    state.points = all.points;
    $("replay").hidden = false;
    $("state").textContent = "replay";
    const slider = $("slider");
    slider.max = Math.max(1, state.points.length);
    $("goto").max = slider.max;
    slider.oninput = () => go(Number(slider.value));
    $("play").onclick = togglePlay;
    $("back").onclick = () => go(Number(slider.value) - 1);
    $("forward").onclick = () => go(Number(slider.value) + 1);
    $("goto").onchange = () => go(Number($("goto").value));
    document.addEventListener("keydown", (e) => {
      if (e.target.tagName === "INPUT" || e.target.tagName === "SELECT") return;
      const keys = {
        " ": togglePlay,
        ArrowLeft: () => go(Number(slider.value) - 1),
        ArrowRight: () => go(Number(slider.value) + 1),
        "+": () => faster(1),
        "-": () => faster(-1),
      };
      if (keys[e.key]) { e.preventDefault(); keys[e.key](); }
    });
    // Switched to from the live view of the same run: its last tick first.
    const first = location.hash === "#end" ? state.points.length : 1;
    await go(first);
  }
}

// A live run's pace: pause, resume, one tick at a time, a rate; the world holds its next
// tick while paused (what the ticks hold does not change). Keys: space, →, + and −.
function setUpPacing() {
  $("pacing").hidden = false;
  $("hold").onclick = () => pace({ action: state.pace && state.pace.paused ? "resume" : "pause" });
  $("next").onclick = () => pace({ action: "step" });
  $("rate").onchange = () => {
    const v = $("rate").value;
    pace({ action: "rate", ticks_per_s: v === "" ? null : Number(v) });
  };
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT" || e.target.tagName === "SELECT") return;
    const keys = {
      " ": () => $("hold").click(),
      ArrowRight: () => { if (state.pace && state.pace.paused) pace({ action: "step" }); },
      "+": () => stepRate(1),
      "-": () => stepRate(-1),
    };
    if (keys[e.key]) { e.preventDefault(); keys[e.key](); }
  });
}

// Faults from the page, on the selected robot: the run's launcher signals its process
// (kill, or stop for some seconds) as a shell would; each is marked on the curves.
function setUpFaults() {
  const ask = async (body) => {
    try {
      const r = await fetch("fault", { method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(body) });
      const text = await r.text();
      $("fault-note").textContent = r.ok ? `asked: ${JSON.parse(text).queued}` : text;
    } catch (e) { $("fault-note").textContent = "the run is over"; }
  };
  $("kill").onclick = () => ask({ fault: "kill", robot: state.selected });
  $("stop").onclick = () => ask({ fault: "stop", robot: state.selected, seconds: Number($("stop-s").value) });
  // A run with robots' hosts: a button per host cuts its link.
  const hosts = state.layout.hosts || [];
  $("hosts").hidden = hosts.length === 0;
  hosts.forEach((robots, share) => {
    const b = document.createElement("button");
    b.textContent = `cut host ${share} (robots ${robots})`;
    b.title = "the run's gateway sends this host nothing more and takes nothing more from it: its robots count as lost";
    b.dataset.share = share;
    b.onclick = () => ask({ fault: "cut-host", share }).then(() => { $("pace-note").textContent = $("fault-note").textContent; });
    $("host-buttons").appendChild(b);
  });
}

async function pace(command) {
  try {
    const r = await fetch("pace", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify(command),
    });
    if (r.ok) showPace(await r.json());
    else $("pace-note").textContent = await r.text();
  } catch (e) { /* the run is over */ }
}

function showPace(p) {
  state.pace = p;
  $("hold").textContent = p.paused ? "resume" : "pause";
  $("next").disabled = !p.paused;
  $("pace-note").textContent = p.paused ? "paused: the world holds its next tick" : "";
  if (!state.live) return;
  if ($("state").textContent === "live" || $("state").textContent === "paused") {
    $("state").textContent = p.paused ? "paused" : "live";
  }
}

// One step of the rate list up (+1, faster) or down (−1); from "run's own", a step from
// 10 ticks/s.
function stepRate(by) {
  const s = $("rate");
  const from = s.selectedIndex === 0 ? 4 : s.selectedIndex;
  const i = Math.max(1, Math.min(s.options.length - 1, from + by));
  if (i !== s.selectedIndex) { s.selectedIndex = i; s.onchange(); }
}

// A live run's server goes when the run is over; the launcher may serve the run's replay
// on the same address next (`--live-linger`). Looks for it for a minute, then switches.
async function awaitReplay() {
  if (state.awaiting) return;
  state.awaiting = true;
  for (let i = 0; i < 120; i++) {
    await new Promise((r) => setTimeout(r, 500));
    try {
      const layout = await (await fetch("layout.json", { cache: "no-store" })).json();
      if (layout.mode === "replay") {
        location.hash = "end";
        location.reload();
        return;
      }
    } catch (e) { /* not up yet */ }
  }
}

async function load(tick) {
  const r = await fetch(`frame?tick=${tick}`);
  if (r.ok) show(await r.json());
}

// Shows tick `tick` of a replay (clamped to the run), from the slider, the buttons, the
// keys or the tick box.
function go(tick) {
  const slider = $("slider");
  const t = Math.max(1, Math.min(Number(slider.max), Math.round(tick) || 1));
  slider.value = t;
  $("goto").value = t;
  return load(t);
}

function togglePlay() {
  state.playing = !state.playing;
  $("play").textContent = state.playing ? "pause" : "play";
  if (state.playing) step();
}

// One step of the speed list up (+1) or down (−1).
function faster(by) {
  const s = $("speed");
  s.selectedIndex = Math.max(0, Math.min(s.options.length - 1, s.selectedIndex + by));
}

// Plays at the chosen ticks per second: at high speeds a step skips ticks rather than
// asking for frames faster than the page can draw them (one per ~16 ms).
function step() {
  if (!state.playing) return;
  const slider = $("slider");
  const rate = Number($("speed").value);
  const every = Math.max(16, 1000 / rate);
  const stride = Math.max(1, Math.round((rate * every) / 1000));
  const next = Number(slider.value) + stride;
  if (Number(slider.value) >= Number(slider.max)) {
    state.playing = false;
    $("play").textContent = "play";
    return;
  }
  const started = performance.now();
  go(next).then(() => setTimeout(step, Math.max(0, every - (performance.now() - started))));
}

function show(frame) {
  const started = performance.now();
  state.frame = frame;
  state.aggregate = aggregate(frame); // once per frame; a zoom or pan redraws without it
  state.shown.push(frame.tick); // for the browser tests: which ticks were drawn
  if (state.shown.length > 1000) state.shown.shift();
  const p = state.points.find((q) => q.tick === frame.tick);
  $("tick").textContent = frame.tick;
  $("exact").textContent = pct(p && p.exact);
  $("exact").dataset.value = p && p.exact !== null ? String(p.exact) : "";
  $("within").textContent = pct(p && p.within_one);
  $("prediction").textContent = pct(p && p.prediction_only);
  $("entropy").textContent = p && p.mean_entropy !== null ? p.mean_entropy.toFixed(3) : "–";
  $("target").textContent = pct(p && p.at_target);
  $("distance").textContent = p && p.distance !== null && p.distance !== undefined ? p.distance.toFixed(3) : "–";
  $("distance").dataset.value = p && p.distance !== null && p.distance !== undefined ? String(p.distance) : "";
  for (const k of ["lost", "late", "rejected", "gaps"]) $(k).textContent = frame[k];
  $("dead").textContent = frame.dead.length;
  drawWorld();
  drawOccupancy();
  drawCurves();
  if (state.selected !== null) showRobot(state.selected);
  state.frameTimes.push(performance.now() - started);
  if (state.frameTimes.length > 500) state.frameTimes.shift();
}
state.frameTimes = []; // ms per frame shown (every panel drawn), the newest last

// The world canvas takes the cells' aspect: 900 px wide, at most 520 high (the page
// stretches a jump world's cells to that).
// On a phone's screen, 560 px wide (its text then stays legible when the canvas shrinks).
function fitWorld() {
  const [x0, y0, x1, y1] = state.layout.bounds, c = $("world");
  const aspect = (y1 - y0) / Math.max(1e-9, x1 - x0);
  const [wide, high] = window.innerWidth < 600 ? [560, 360] : [900, 520];
  c.height = Math.max(140, Math.min(high, Math.round((wide - 32) * aspect) + 32));
  c.width = aspect * (wide - 32) + 32 > high ? Math.round((high - 32) / aspect) + 32 : wide;
  // Per cell, once: its bounding box and its area (the layout's units).
  state.boxes = state.layout.cells.map((poly) => {
    const xs = poly.map((p) => p[0]), ys = poly.map((p) => p[1]);
    let area = 0;
    poly.forEach(([x, y], i) => {
      const [u, v] = poly[(i + 1) % poly.length];
      area += x * v - u * y;
    });
    return { minx: Math.min(...xs), maxx: Math.max(...xs), miny: Math.min(...ys), maxy: Math.max(...ys), area: Math.abs(area) / 2 };
  });
}

// The world canvas's zoom (1 = every cell in view, up to 64) and pan (canvas pixels).
state.view = { zoom: 1, dx: 0, dy: 0 };

function transform(canvas, view = { zoom: 1, dx: 0, dy: 0 }) {
  const [x0, y0, x1, y1] = state.layout.bounds;
  const pad = 16;
  const fit = Math.min((canvas.width - 2 * pad) / (x1 - x0), (canvas.height - 2 * pad) / (y1 - y0));
  return {
    s: fit * view.zoom, // pixels per unit, zoom included
    x: (x) => (pad + (x - x0) * fit) * view.zoom + view.dx,
    y: (y) => (canvas.height - pad - (y - y0) * fit) * view.zoom + view.dy,
  };
}

// Zooms the world by `factor` about the canvas point (cx, cy); at zoom 1 the pan resets.
function zoomAt(factor, cx, cy) {
  const v = state.view, z = Math.max(1, Math.min(64, v.zoom * factor));
  if (z === 1) Object.assign(v, { zoom: 1, dx: 0, dy: 0 });
  else Object.assign(v, { dx: cx - ((cx - v.dx) / v.zoom) * z, dy: cy - ((cy - v.dy) / v.zoom) * z, zoom: z });
  $("world").style.touchAction = v.zoom === 1 ? "" : "none"; // a zoomed world pans by touch
  $("zoom-level").textContent = v.zoom === 1 ? "" : `×${v.zoom < 10 ? v.zoom.toFixed(1) : Math.round(v.zoom)}`;
  if (state.frame) drawWorld();
}

// Wheel zooms about the pointer, dragging pans, a double click zooms in; buttons for
// screens without a wheel.
function setUpZoom() {
  const c = $("world");
  const at = (e) => {
    const r = c.getBoundingClientRect();
    return [(e.clientX - r.left) * (c.width / r.width), (e.clientY - r.top) * (c.height / r.height)];
  };
  c.addEventListener("wheel", (e) => {
    e.preventDefault();
    zoomAt(e.deltaY < 0 ? 1.25 : 0.8, ...at(e));
  }, { passive: false });
  c.addEventListener("dblclick", (e) => zoomAt(2, ...at(e)));
  let drag = null;
  c.addEventListener("pointerdown", (e) => { drag = { from: at(e), moved: false }; });
  c.addEventListener("pointermove", (e) => {
    if (!drag || state.view.zoom === 1) return;
    const [x, y] = at(e);
    const [dx, dy] = [x - drag.from[0], y - drag.from[1]];
    if (!drag.moved && dx * dx + dy * dy < 16) return;
    drag.moved = true;
    state.view.dx += dx;
    state.view.dy += dy;
    drag.from = [x, y];
    if (state.frame) drawWorld();
  });
  c.addEventListener("pointerup", () => { state.dragged = drag && drag.moved; drag = null; });
  $("zoom-in").onclick = () => zoomAt(2, c.width / 2, c.height / 2);
  $("zoom-out").onclick = () => zoomAt(0.5, c.width / 2, c.height / 2);
  $("zoom-fit").onclick = () => zoomAt(0, 0, 0);
}

// A robot's spot inside its cell for jump worlds: fixed per robot, spread over the cell's
// bounding box (a jump world has no positions; the page makes these up).
function spot(robot, cell) {
  const b = state.boxes[cell];
  const h1 = ((robot * 2654435761) >>> 0) / 4294967296, h2 = ((robot * 40503 + 12345) % 997) / 997;
  return [b.minx + (0.1 + 0.8 * h1) * (b.maxx - b.minx), b.miny + (0.1 + 0.8 * h2) * (b.maxy - b.miny)];
}

// Per cell: robots truly there by how their estimate stands (status 0 right, 1 one cell
// off, 2 wrong, 3 none, 4 dead), and how many robots believe they are there.
function aggregate(frame) {
  const cells = frame.true_counts.map((here, j) => ({ here, believe: frame.estimated_counts[j], status: [0, 0, 0, 0, 0] }));
  for (const [truth, , status] of frame.robots) cells[truth].status[status] += 1;
  return cells;
}

// Whether cell `j`'s robots fit as dots of `radius` px at scale `s` (px per unit): each
// dot wants a square of its diameter plus a pixel, the cell gives half its area.
const fits = (j, here, radius, s) => here * (2 * radius + 2) ** 2 <= 0.5 * state.boxes[j].area * s * s;

// The world: cells shaded by their true occupancy; robots as dots where they fit at this
// zoom, else the cell's aggregate (a bar of right / one off / wrong / none / dead and its
// counts). One fill per colour, not per robot: 5,000 dots are five paths.
function drawWorld() {
  const started = performance.now();
  const c = $("world"), g = c.getContext("2d"), L = state.layout, t = transform(c, state.view);
  g.clearRect(0, 0, c.width, c.height);
  const f = state.frame;
  const cells = state.aggregate;
  const most = Math.max(1, ...f.true_counts);
  const radius = L.walk ? Math.max(2, L.radius * t.s) : 4;
  const dotted = cells.map((a, j) => fits(j, a.here, radius, t.s));
  g.font = FONT;
  L.cells.forEach((poly, j) => {
    g.beginPath();
    poly.forEach(([x, y], i) => (i ? g.lineTo(t.x(x), t.y(y)) : g.moveTo(t.x(x), t.y(y))));
    g.closePath();
    g.fillStyle = `rgba(40, 90, 200, ${0.05 + 0.35 * f.true_counts[j] / most})`;
    g.fill();
    g.strokeStyle = "#555";
    g.stroke();
    const b = state.boxes[j];
    g.fillStyle = "#333";
    g.textAlign = "center";
    g.fillText(String(j), t.x((b.minx + b.maxx) / 2), t.y(b.maxy) - 3);
    if (!dotted[j]) cellSummary(g, cells[j], t.x(b.minx), t.x(b.maxx), t.y((b.miny + b.maxy) / 2));
  });
  g.textAlign = "left";
  state.dots = [];
  const batches = COLORS.map(() => []);
  const w = c.width, h = c.height;
  f.robots.forEach(([truth, , status], i) => {
    if (!dotted[truth] && i !== state.selected) return;
    const [x, y] = L.walk && f.positions ? f.positions[i] : spot(i, truth);
    const px = t.x(x), py = t.y(y);
    if (px < -radius || py < -radius || px > w + radius || py > h + radius) return;
    state.dots.push([px, py, i]);
    batches[status].push(px, py);
  });
  batches.forEach((xy, status) => {
    if (!xy.length) return;
    g.beginPath();
    for (let k = 0; k < xy.length; k += 2) {
      g.moveTo(xy[k] + radius, xy[k + 1]);
      g.arc(xy[k], xy[k + 1], radius, 0, 2 * Math.PI);
    }
    g.fillStyle = COLORS[status];
    g.fill();
  });
  const chosen = state.dots.find((d) => d[2] === state.selected);
  if (chosen) {
    g.beginPath();
    g.arc(chosen[0], chosen[1], radius + 2, 0, 2 * Math.PI);
    g.lineWidth = 2;
    g.strokeStyle = "#000";
    g.stroke();
    g.lineWidth = 1;
  }
  state.drawn = { dots: state.dots.length, summarised: dotted.filter((d) => !d).length };
  const crowded = state.drawn.summarised > 0;
  if (crowded !== state.crowded) {
    state.crowded = crowded;
    $("world-note").textContent = crowded ? "a crowded cell shows its counts and a bar of its robots' estimates: zoom in to see them" : "";
  }
  state.drawTimes.push(performance.now() - started);
  if (state.drawTimes.length > 500) state.drawTimes.shift();
}
state.drawTimes = []; // ms per world redraw, the newest last: the frame budget's measure
state.redraw = () => { if (state.frame) drawWorld(); }; // for the browser tests' timing

// One cell's aggregate, centred at y between x0 and x1: a bar split by how the estimates
// of the robots there stand, and (where there is room) how many are there and how many
// believe they are.
function cellSummary(g, cell, x0, x1, y) {
  const width = Math.min(160, 0.8 * (x1 - x0));
  if (width < 8 || cell.here === 0) return;
  const left = (x0 + x1 - width) / 2;
  let at = left;
  cell.status.forEach((n, status) => {
    g.fillStyle = COLORS[status];
    g.fillRect(at, y - 5, (width * n) / cell.here, 10);
    at += (width * n) / cell.here;
  });
  g.fillStyle = "#222";
  const wide = width >= 60;
  if (width >= 20) g.fillText(wide ? `${cell.here} here` : String(cell.here), (x0 + x1) / 2, y - 10);
  if (wide) g.fillText(`${cell.believe} estimated`, (x0 + x1) / 2, y + 22);
}

const FONT = "13px system-ui, sans-serif";

// A colour key along the top of a chart: [[colour, label, outlined], ...]; a second row
// when one does not fit the canvas.
function key(g, entries, from) {
  let at = from, row = 0;
  g.font = FONT;
  for (const [color, label, outlined] of entries) {
    const width = 26 + g.measureText(label).width;
    if (at > from && at + width > g.canvas.width) [at, row] = [from, row + 1];
    const y = 6 + 15 * row;
    if (outlined) {
      g.strokeStyle = color;
      g.lineWidth = 2;
      g.strokeRect(at + 1, y + 1, 12, 10);
      g.lineWidth = 1;
    } else {
      g.fillStyle = color;
      g.fillRect(at, y, 14, 12);
    }
    g.fillStyle = "#333";
    g.fillText(label, at + 18, y + 10);
    at += width;
  }
}

// A value axis on the left: gridlines and labels at 0, a half and the top (`top` in the
// chart's units, `fmt` to write one).
function valueAxis(g, left, right, bottom, height, top, fmt) {
  g.font = FONT;
  g.textAlign = "right";
  for (const f of [0, 0.5, 1]) {
    const y = bottom - height * f;
    g.strokeStyle = f === 0 ? "#888" : "#e4e4e4";
    g.beginPath();
    g.moveTo(left, y);
    g.lineTo(right, y);
    g.stroke();
    g.fillStyle = "#555";
    g.fillText(fmt(top * f), left - 4, y + 4);
  }
  g.textAlign = "left";
}

// The frame of a per-cell chart: its value axis up to `most`, the cells along the bottom,
// the colour key and the value's name. Returns where the bars go.
function cellChart(canvas, m, most, opts) {
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  const fmt = opts.fmt || ((v) => v.toFixed(0));
  g.font = FONT;
  // Room on the left for the axis's widest number and the value's name.
  const left = Math.max(44, 26 + Math.ceil(g.measureText(fmt(most)).width)), right = 8, top = 30, bottom = 36;
  const w = (canvas.width - left - right) / m, h = canvas.height - top - bottom;
  const base = canvas.height - bottom;
  valueAxis(g, left, canvas.width - right, base, h, most, fmt);
  g.font = FONT;
  g.fillStyle = "#333";
  g.textAlign = "center";
  // Cell labels: every one when they fit, else every k-th.
  const every = Math.max(1, Math.ceil(28 / w));
  for (let j = 0; j < m; j += every) g.fillText(String(j), left + j * w + w / 2, base + 15);
  g.fillText("cell", left + (canvas.width - left - right) / 2, canvas.height - 4);
  g.textAlign = "left";
  if (opts.key) key(g, opts.key, left);
  if (opts.title) {
    g.save();
    g.translate(12, top + h / 2);
    g.rotate(-Math.PI / 2);
    g.textAlign = "center";
    g.fillText(opts.title, 0, 0);
    g.restore();
  }
  return { g, left, w, h, base };
}

// Bars per cell, one group per series; `opts.key` the colour key, `opts.mark` a cell to
// outline (the estimate), `opts.top` the axis's top (else the largest value), `opts.fmt`
// how to write a value, `opts.title` the value's name.
function bars(canvas, groups, colors, opts = {}) {
  const most = opts.top || Math.max(1e-9, ...groups.flat());
  const { g, left, w, h, base } = cellChart(canvas, groups[0].length, most, opts);
  groups.forEach((values, k) => {
    values.forEach((v, j) => {
      const bh = h * v / most;
      const x = left + j * w + k * w / groups.length + 1, bw = w / groups.length - 2;
      g.fillStyle = colors[k](j);
      g.fillRect(x, base - bh, bw, bh);
      if (opts.mark === j) {
        g.strokeStyle = "#000";
        g.lineWidth = 2;
        g.strokeRect(x - 1, base - Math.max(bh, 2) - 1, bw + 2, Math.max(bh, 2) + 2);
        g.lineWidth = 1;
      }
    });
  });
}

// Per cell two bars: the robots truly there, stacked by how their estimates stand, and
// the robots that estimate they are there. One element per cell and series, whatever N.
function drawOccupancy() {
  const f = state.frame, cells = state.aggregate;
  // The axis tops at an even number, so that its middle line is a whole robot.
  const most = 2 * Math.ceil(Math.max(1, ...f.true_counts, ...f.estimated_counts) / 2);
  const names = ["right", "one off", "wrong", "none", "dead"];
  const shown = [0, 1, 2, 3, 4].filter((s) => s < 3 || cells.some((c) => c.status[s] > 0));
  const entries = shown.map((s) => [COLORS[s], names[s]]).concat([[ESTIMATED, "estimated"]]);
  const { g, left, w, h, base } = cellChart($("occupancy"), cells.length, most, { key: entries, title: "robots" });
  const bw = w / 2 - 2;
  cells.forEach((cell, j) => {
    let y = base;
    cell.status.forEach((n, s) => {
      const bh = h * n / most;
      g.fillStyle = COLORS[s];
      g.fillRect(left + j * w + 1, y - bh, bw, bh);
      y -= bh;
    });
    const eh = h * cell.believe / most;
    g.fillStyle = ESTIMATED;
    g.fillRect(left + j * w + w / 2 + 1, base - eh, bw, eh);
  });
}
const ESTIMATED = "#2860c8";

// A click picks the nearest robot drawn within 12 px; in a cell drawn as its aggregate it
// says how to reach one (zoom, or type an index).
function pick(event) {
  if (state.dragged) { state.dragged = false; return; }
  const c = $("world"), r = c.getBoundingClientRect();
  const x = (event.clientX - r.left) * (c.width / r.width), y = (event.clientY - r.top) * (c.height / r.height);
  let best = null, dist = 12 * 12;
  for (const [px, py, i] of state.dots) {
    const d = (px - x) ** 2 + (py - y) ** 2;
    if (d < dist) [best, dist] = [i, d];
  }
  if (best !== null) select(best);
  else if (state.drawn && state.drawn.summarised > 0) {
    $("world-note").textContent = "too many robots here to draw: zoom in (wheel, double click or +) to see them, or type a robot's index";
  }
}

// Selects robot `robot` (from a click or the index box) and shows its panel.
function select(robot) {
  if (!Number.isInteger(robot) || robot < 0 || robot >= state.layout.robots) {
    $("robot-info").textContent = `no robot ${robot}: the indices are 0 to ${state.layout.robots - 1}`;
    return;
  }
  state.selected = robot;
  $("pick").value = robot;
  if (state.frame) {
    drawWorld();
    showRobot(robot);
  }
}

function deselect() {
  state.drawPosterior = null;
  state.selected = null;
  $("robot-id").textContent = "–";
  $("robot-info").textContent = "click a robot";
  $("pick").value = "";
  $("faults").hidden = true;
  $("fault-note").textContent = "";
  $("posterior").dataset.cells = 0;
  $("deselect").hidden = true;
  const c = $("posterior");
  c.getContext("2d").clearRect(0, 0, c.width, c.height);
  drawWorld();
}

async function showRobot(robot) {
  const tick = state.frame.tick;
  const r = await fetch(`robot/${robot}?tick=${tick}`);
  if (!r.ok) return;
  const info = await r.json();
  if (state.selected !== robot) return; // deselected meanwhile
  $("robot-id").textContent = robot;
  $("deselect").hidden = false;
  $("faults").hidden = !state.live || state.finished;
  const est = info.estimate === null ? "none" : info.estimate;
  const target = info.target === null ? "" : `, target ${info.target}`;
  $("robot-info").textContent = `tick ${info.tick}: true cell ${info.truth}, estimate ${est}${target}`;
  $("robot-info").dataset.truth = info.truth;
  const post = info.posterior || [];
  $("posterior").dataset.cells = post.length;
  if (post.length) {
    state.drawPosterior = () => bars($("posterior"), [post], [(j) => (j === info.truth ? "#2a9d3a" : "#7a7a7a")], {
      key: [["#2a9d3a", "true cell"], ["#7a7a7a", "other cells"], ["#000", "estimate", true]],
      mark: info.estimate === null ? undefined : info.estimate,
      fmt: (v) => v.toFixed(2),
      title: "probability",
    });
    state.drawPosterior();
  }
}

function drawCurves() {
  const c = $("curves"), g = c.getContext("2d"), L = state.layout;
  g.clearRect(0, 0, c.width, c.height);
  const pad = 28, left = 44, bottom = 40, upto = state.frame.tick;
  // Live: the run so far fills the width; a replay shows the whole run.
  const span = state.live ? Math.max(100, upto) : L.ticks;
  const width = c.width - left - pad, height = c.height - pad - bottom;
  const x = (k) => left + width * (k - 1) / Math.max(1, span - 1);
  const y = (v) => c.height - bottom - height * v;
  valueAxis(g, left, c.width - pad, c.height - bottom, height, 1, (v) => v.toFixed(1));
  // Ticks along the bottom: at most eight, at round numbers.
  const stepOf = (n) => {
    const p = 10 ** Math.max(0, Math.floor(Math.log10(n)) - 1);
    return [1, 2, 5, 10, 20, 50].map((f) => f * p).find((s) => n / s <= 8);
  };
  const stride = stepOf(Math.max(1, span));
  g.font = FONT;
  g.fillStyle = "#555";
  g.textAlign = "center";
  for (let k = stride; k <= span; k += stride) {
    g.fillRect(x(k), c.height - bottom, 1, 4);
    g.fillText(String(k), x(k), c.height - bottom + 16);
  }
  g.fillText("tick", left + width / 2, c.height - 6);
  g.textAlign = "left";
  const lnM = Math.log(L.cells.length);
  const series = [
    ["exact", (p) => p.exact],
    ["within", (p) => p.within_one],
    ["prediction", (p) => p.prediction_only],
    ["entropy", (p) => (p.mean_entropy === null ? null : p.mean_entropy / lnM)],
    ["target", (p) => p.at_target],
    ["distance", (p) => p.distance],
  ];
  // At most one point per pixel column: the mean of the ticks that fall in it.
  const columns = Math.max(1, c.width - 2 * pad);
  const perColumn = Math.max(1, Math.ceil(span / columns));
  for (const [name, get] of series) {
    g.beginPath();
    let on = false, sum = 0, n = 0, first = 0;
    const flush = () => {
      if (n > 0) {
        const k = first + (n - 1) / 2;
        on ? g.lineTo(x(k), y(sum / n)) : g.moveTo(x(k), y(sum / n));
        on = true;
      }
      sum = 0; n = 0;
    };
    for (const p of state.points) {
      if (p.tick > upto) break;
      if ((p.tick - 1) % perColumn === 0) { flush(); first = p.tick; }
      const v = get(p);
      if (v === null || v === undefined) { flush(); on = false; continue; }
      sum += v; n += 1;
    }
    flush();
    g.strokeStyle = LINES[name];
    g.stroke();
  }
  // Injected faults: a line at the tick each was done.
  g.fillStyle = MARK;
  for (const m of state.marks) if (m.tick <= span) g.fillRect(Math.round(x(Math.max(1, m.tick))), pad, 2, height);
  // The cursor: the tick on show.
  g.fillStyle = "rgba(0, 0, 0, 0.45)";
  g.fillRect(Math.round(x(upto)), pad, 1, height);
  const entries = [["exact", "exact"], ["within", "within one"], ["prediction", "prediction only"], ["entropy", "entropy / ln M"], ["target", "at target"], ["distance", "distance to the target occupancy"]]
    .filter(([name]) => (name !== "target" || L.targets) && (name !== "distance" || L.target_occupancy))
    .map(([name, label]) => [LINES[name], label])
    .concat(state.marks.length ? [[MARK, `injected fault (${state.marks.map((m) => m.what).join(", ").slice(0, 60)})`]] : []);
  key(g, entries, left);
}

start();

// Export: the frame on screen as one PNG (the panels' pixels) or one SVG (the same
// drawing code, replayed into SVG elements by a stand-in for the canvas's 2-D context).
const PANELS = [["world", 0, 0], ["occupancy", 0, 1], ["posterior", 1, 1], ["curves", 0, 2]];

function panelPlaces() {
  const gap = 12;
  const w = (id) => $(id).width, h = (id) => $(id).height;
  const rows = [h("world"), Math.max(h("occupancy"), h("posterior")), h("curves")];
  const y = [0, rows[0] + gap, rows[0] + rows[1] + 2 * gap];
  const width = Math.max(w("world"), w("occupancy") + gap + w("posterior"), w("curves"));
  const places = PANELS.map(([id, col, row]) => [id, col ? w("occupancy") + gap : 0, y[row]]);
  return { places, width, height: y[2] + rows[2] };
}

function download(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

function exportName(ext) {
  const L = state.layout;
  return `swarm-${L.scenario}-seed${L.seed}-tick${state.frame ? state.frame.tick : 0}.${ext}`;
}

function exportPng() {
  const { places, width, height } = panelPlaces();
  const out = document.createElement("canvas");
  out.width = width;
  out.height = height;
  const g = out.getContext("2d");
  g.fillStyle = "#fff";
  g.fillRect(0, 0, width, height);
  for (const [id, x, y] of places) g.drawImage($(id), x, y);
  out.toBlob((blob) => download(blob, exportName("png")), "image/png");
}

const esc = (t) => String(t).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
const num = (v) => Math.round(v * 100) / 100;

// The subset of CanvasRenderingContext2D the page draws with, writing SVG.
class SvgContext {
  constructor(width, height) {
    this.width = width;
    this.height = height;
    this.parts = [];
    this.path = "";
    this.fillStyle = "#000";
    this.strokeStyle = "#000";
    this.lineWidth = 1;
    this.font = FONT;
    this.textAlign = "start";
    this.transform = "";
    this.stack = [];
    this.canvas = { width, height };
    this.measurer = document.createElement("canvas").getContext("2d");
  }
  at() { return this.transform ? ` transform="${this.transform.trim()}"` : ""; }
  clearRect() {}
  beginPath() { this.path = ""; }
  moveTo(x, y) { this.path += `M${num(x)} ${num(y)}`; }
  lineTo(x, y) { this.path += `L${num(x)} ${num(y)}`; }
  closePath() { this.path += "Z"; }
  arc(x, y, r) { this.path += `M${num(x - r)} ${num(y)}a${num(r)} ${num(r)} 0 1 0 ${num(2 * r)} 0a${num(r)} ${num(r)} 0 1 0 ${num(-2 * r)} 0`; }
  fill() { this.parts.push(`<path d="${this.path}" fill="${esc(this.fillStyle)}"${this.at()}/>`); }
  stroke() { this.parts.push(`<path d="${this.path}" fill="none" stroke="${esc(this.strokeStyle)}" stroke-width="${this.lineWidth}"${this.at()}/>`); }
  fillRect(x, y, w, h) { this.parts.push(`<rect x="${num(x)}" y="${num(y)}" width="${num(w)}" height="${num(h)}" fill="${esc(this.fillStyle)}"${this.at()}/>`); }
  strokeRect(x, y, w, h) { this.parts.push(`<rect x="${num(x)}" y="${num(y)}" width="${num(w)}" height="${num(h)}" fill="none" stroke="${esc(this.strokeStyle)}" stroke-width="${this.lineWidth}"${this.at()}/>`); }
  fillText(text, x, y) {
    const anchor = { center: "middle", right: "end", end: "end" }[this.textAlign] || "start";
    const size = (/(\d+)px/.exec(this.font) || [0, 13])[1];
    this.parts.push(`<text x="${num(x)}" y="${num(y)}" font-size="${size}" font-family="sans-serif" text-anchor="${anchor}" fill="${esc(this.fillStyle)}"${this.at()}>${esc(text)}</text>`);
  }
  measureText(text) { this.measurer.font = this.font; return this.measurer.measureText(text); }
  save() { this.stack.push([this.fillStyle, this.strokeStyle, this.lineWidth, this.font, this.textAlign, this.transform]); }
  restore() { [this.fillStyle, this.strokeStyle, this.lineWidth, this.font, this.textAlign, this.transform] = this.stack.pop(); }
  translate(x, y) { this.transform += ` translate(${num(x)} ${num(y)})`; }
  rotate(a) { this.transform += ` rotate(${num((a * 180) / Math.PI)})`; }
}

// Runs `draw` with the canvas `id` drawing into `ctx` instead of its own pixels.
function drawInto(id, ctx, draw) {
  const c = $(id);
  c.getContext = () => ctx;
  try { draw(); } finally { delete c.getContext; }
}

function exportSvg() {
  if (!state.frame) return;
  const { places, width, height } = panelPlaces();
  const redraw = { world: drawWorld, occupancy: drawOccupancy, posterior: state.drawPosterior, curves: drawCurves };
  const groups = [];
  for (const [id, x, y] of places) {
    if (!redraw[id]) continue;
    const ctx = new SvgContext($(id).width, $(id).height);
    drawInto(id, ctx, redraw[id]);
    groups.push(`<g transform="translate(${x} ${y})" data-panel="${id}"><rect width="${ctx.width}" height="${ctx.height}" fill="#fff" stroke="#ddd"/>${ctx.parts.join("")}</g>`);
  }
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}"><title>${esc($("title").textContent)}, tick ${state.frame.tick}</title><rect width="100%" height="100%" fill="#fff"/>${groups.join("")}</svg>`;
  download(new Blob([svg], { type: "image/svg+xml" }), exportName("svg"));
}

