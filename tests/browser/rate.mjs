// What a connected browser costs a run: the same run (no trace, seed 1) with and without
// `--live` and a page open in chromium, alternated, each REPEATS times; prints the robot
// updates per second of each and the ratio of the medians. Usage:
//   node tests/browser/rate.mjs SWARM_BINARY SCENARIO TICKS REPEATS WORK_DIR
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import fs from "node:fs";
import net from "node:net";
import path from "node:path";

const [swarm, scenario, ticks, repeats, work] = process.argv.slice(2);
fs.mkdirSync(work, { recursive: true });
const freePort = () =>
  new Promise((resolve) => {
    const s = net.createServer();
    s.listen(0, "127.0.0.1", () => { const { port } = s.address(); s.close(() => resolve(port)); });
  });
const exited = (child) => new Promise((resolve) => child.on("exit", (code) => resolve(code)));
const rate = (dir) => JSON.parse(fs.readFileSync(path.join(dir, "report.json"), "utf8")).timing.robot_updates_per_s;
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"],
});
const rates = { plain: [], watched: [] };
try {
  for (let i = 0; i < Number(repeats); i++) {
    for (const kind of ["plain", "watched"]) {
      const dir = path.join(work, `${kind}-${i}`);
      const args = ["run", "--scenario", scenario, "--ticks", ticks, "--no-trace", "--quiet", "--out", dir];
      let page = null;
      if (kind === "watched") {
        const port = await freePort();
        args.push("--live", `127.0.0.1:${port}`);
        const run = spawn(swarm, args, { stdio: "inherit" });
        page = await browser.newPage();
        for (let k = 0; ; k++) {
          try { await page.goto(`http://127.0.0.1:${port}/`); break; } catch (e) { if (k > 200) throw e; await new Promise((r) => setTimeout(r, 50)); }
        }
        if ((await exited(run)) !== 0) throw new Error(`${kind} run failed`);
        await page.close();
      } else {
        if ((await exited(spawn(swarm, args, { stdio: "inherit" }))) !== 0) throw new Error("plain run failed");
      }
      rates[kind].push(rate(dir));
      console.log(`${kind} ${i}: ${rates[kind].at(-1).toFixed(0)} robot updates/s`);
    }
  }
} finally {
  await browser.close();
}
const ratio = median(rates.watched) / median(rates.plain);
console.log(`${scenario}, ${ticks} ticks: median ${median(rates.plain).toFixed(0)} without a browser, ${median(rates.watched).toFixed(0)} with one: ${ratio.toFixed(3)}x`);
