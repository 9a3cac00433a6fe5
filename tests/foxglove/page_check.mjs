#!/usr/bin/env node
// Headless-Chromium check of the live view page that alphanav's foxglove_server serves at "/".
//
// usage: node page_check.mjs http://127.0.0.1:PORT/ OUT_DIR [--timeout-s 120] [--goal X,Y]
//        [--tolerance-m 0.25]
//
// Drives the system's Debian Chromium (/usr/bin/chromium, or $CHROMIUM) with puppeteer-core,
// reads the page's test hook `window.alphanav`, takes screenshots (OUT_DIR/live_view_1.png,
// live_view_2.png, live_view_3.png and a copy of the last as live_view.png) and checks their
// pixels with pngjs. Every wait has a deadline of --timeout-s seconds (per step). Exit 0 on
// success; otherwise "FAIL: <step>: <reason>" on stderr, a dump of window.alphanav, and
// OUT_DIR/page_check_failure.png, exit 1.

import fs from "node:fs";
import path from "node:path";
import puppeteer from "puppeteer-core";
import { PNG } from "pngjs";

const USAGE = "usage: node page_check.mjs http://127.0.0.1:PORT/ OUT_DIR [--timeout-s 120] [--goal X,Y] [--tolerance-m 0.25]";

function usageError(msg) {
  process.stderr.write(`page_check: ${msg}\n${USAGE}\n`);
  process.exit(2);
}

function parseXY(text, flag) {
  const parts = String(text).split(",").map((s) => Number(s.trim()));
  if (parts.length !== 2 || !parts.every(Number.isFinite)) usageError(`${flag} expects X,Y (two numbers), got '${text}'`);
  return { x: parts[0], y: parts[1] };
}

function parseArgs(argv) {
  const opts = { url: undefined, outDir: undefined, timeoutS: 120, goal: { x: 1.0, y: 0.5 }, toleranceM: 0.25 };
  const positional = [];
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) usageError(`${a} needs a value`);
      return argv[++i];
    };
    if (a === "--help" || a === "-h") {
      process.stdout.write(`${USAGE}\n`);
      process.exit(0);
    } else if (a === "--timeout-s") {
      opts.timeoutS = Number(value());
      if (!(opts.timeoutS > 0)) usageError("--timeout-s must be a positive number");
    } else if (a === "--goal") {
      opts.goal = parseXY(value(), a);
    } else if (a === "--tolerance-m") {
      opts.toleranceM = Number(value());
      if (!(opts.toleranceM > 0)) usageError("--tolerance-m must be a positive number");
    } else if (a.startsWith("--")) {
      usageError(`unknown option ${a}`);
    } else {
      positional.push(a);
    }
  }
  if (positional.length !== 2) usageError("expected the page URL and OUT_DIR");
  [opts.url, opts.outDir] = positional;
  if (!/^https?:\/\//.test(opts.url)) usageError(`URL must start with http:// (got ${opts.url})`);
  return opts;
}

const opts = parseArgs(process.argv.slice(2));
const TIMEOUT_MS = opts.timeoutS * 1000;
const VIEWPORT = { width: 1000, height: 700, deviceScaleFactor: 1 };

// Colours the page draws (exact), as [r, g, b].
const COLOURS = {
  free: [0xff, 0xff, 0xff],
  unknown: [0xc8, 0xd2, 0xdc],
  lethal: [0x00, 0x00, 0x00],
  inscribed: [0x5a, 0x1e, 0x82],
  costLow: [0xff, 0xf0, 0xb4],
  costHigh: [0xd2, 0x3c, 0x00],
  plan: [0xff, 0x00, 0xff],
  trajectory: [0xff, 0x8c, 0x00],
  robot: [0x1e, 0x90, 0xff],
  goal: [0x00, 0xa0, 0x00],
};
// Per-channel tolerance: exact for the filled costmap cells, +-8 for antialiased strokes/shapes.
const TOLERANCE = { free: 0, unknown: 0, lethal: 0, inscribed: 0, costLow: 0, costHigh: 0, plan: 8, trajectory: 8, robot: 8, goal: 8 };

class CheckFailure extends Error {
  constructor(step, message) {
    super(message);
    this.step = step;
  }
}

const t0 = Date.now();
const elapsed = () => ((Date.now() - t0) / 1000).toFixed(1).padStart(6);
const ok = (msg) => process.stdout.write(`[${elapsed()}s] ok: ${msg}\n`);
const info = (msg) => process.stdout.write(`[${elapsed()}s] .. ${msg}\n`);
const warn = (msg) => process.stdout.write(`[${elapsed()}s] WARNING: ${msg}\n`);

const xyOf = (p) => (p == null ? null : Array.isArray(p) ? { x: Number(p[0]), y: Number(p[1]) } : { x: Number(p.x), y: Number(p.y) });
const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);
const fmtXY = (p, digits = 3) => (p ? `(${p.x.toFixed(digits)}, ${p.y.toFixed(digits)})` : "null");

/** window.alphanav without functions, plan abbreviated, for failure dumps. */
function dumpState(s) {
  if (s == null) return "window.alphanav is not defined";
  return JSON.stringify(
    s,
    (k, v) => {
      if (Array.isArray(v) && v.length > 8) return [...v.slice(0, 3), `... ${v.length - 6} more ...`, ...v.slice(-3)];
      return v;
    },
    2,
  );
}

// ---------------------------------------------------------------------------------------------
// Page access
// ---------------------------------------------------------------------------------------------

let page = null;
let lastState = null;

/** Snapshot of window.alphanav: every non-function property (own or inherited getter). */
async function readState() {
  const s = await page.evaluate(() => {
    const a = window.alphanav;
    if (a == null) return null;
    const keys = new Set([
      ...Object.keys(a),
      "state",
      "serverName",
      "capabilities",
      "topics",
      "received",
      "decodeErrors",
      "robot",
      "plan",
      "stats",
      "goalsSent",
      "lastGoal",
    ]);
    const out = {};
    for (const k of keys) {
      let v;
      try {
        v = a[k];
      } catch (err) {
        v = `<getter threw ${err}>`;
      }
      if (typeof v === "function" || v === undefined) continue;
      try {
        out[k] = JSON.parse(JSON.stringify(v, (_k, x) => (typeof x === "bigint" ? x.toString() : x)));
      } catch (err) {
        out[k] = `<not serialisable: ${err}>`;
      }
    }
    out.__functions = [...new Set([...Object.keys(a), "mapToClient", "clientToMap"])].filter((k) => typeof a[k] === "function");
    return out;
  });
  lastState = s;
  return s;
}

function checkDecodeErrors(s) {
  const errs = s?.decodeErrors;
  if (errs && typeof errs === "object" && Object.keys(errs).length > 0) {
    throw new CheckFailure("decodeErrors", `the page reports decode errors: ${JSON.stringify(errs)}`);
  }
}

/** Poll window.alphanav (every 200 ms) until pred(state) is truthy, or the deadline. */
async function waitState(step, what, pred, { timeoutMs = TIMEOUT_MS, describe } = {}) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const s = await readState();
    checkDecodeErrors(s);
    const v = s ? await pred(s) : null;
    if (v) return { s, v };
    if (Date.now() >= deadline) {
      const seen = describe ? describe(s) : "";
      throw new CheckFailure(step, `timed out after ${(timeoutMs / 1000).toFixed(0)} s waiting for ${what}${seen ? `\n  seen: ${seen}` : ""}`);
    }
    await new Promise((r) => setTimeout(r, 200));
  }
}

async function mapToClient(p) {
  return page.evaluate((x, y) => {
    const r = window.alphanav.mapToClient(x, y);
    return r == null ? null : { x: Number(r.x), y: Number(r.y) };
  }, p.x, p.y);
}

async function clientToMap(p) {
  return page.evaluate((x, y) => {
    if (typeof window.alphanav.clientToMap !== "function") return undefined;
    const r = window.alphanav.clientToMap(x, y);
    return r == null ? null : { x: Number(r.x), y: Number(r.y) };
  }, p.x, p.y);
}

/** Bounding rect of the largest canvas/svg on the page, clipped to the viewport (analysis region). */
async function mapRegion() {
  const r = await page.evaluate(() => {
    let best = null;
    for (const el of document.querySelectorAll("canvas, svg")) {
      const b = el.getBoundingClientRect();
      const area = b.width * b.height;
      if (area > 0 && (!best || area > best.area)) best = { area, left: b.left, top: b.top, right: b.right, bottom: b.bottom, tag: el.tagName.toLowerCase(), id: el.id };
    }
    return best;
  });
  const full = { x0: 0, y0: 0, x1: VIEWPORT.width, y1: VIEWPORT.height, what: "whole viewport (no canvas/svg found)" };
  if (!r) return full;
  const reg = {
    x0: Math.max(0, Math.floor(r.left)),
    y0: Math.max(0, Math.floor(r.top)),
    x1: Math.min(VIEWPORT.width, Math.ceil(r.right)),
    y1: Math.min(VIEWPORT.height, Math.ceil(r.bottom)),
  };
  if (reg.x1 - reg.x0 < 50 || reg.y1 - reg.y0 < 50) return full;
  reg.what = `<${r.tag}${r.id ? ` id=${r.id}` : ""}> at x ${reg.x0}..${reg.x1}, y ${reg.y0}..${reg.y1}`;
  return reg;
}

// ---------------------------------------------------------------------------------------------
// Screenshot analysis
// ---------------------------------------------------------------------------------------------

function analyse(pngBytes, region) {
  const png = PNG.sync.read(Buffer.from(pngBytes));
  const counts = Object.fromEntries(Object.keys(COLOURS).map((k) => [k, 0]));
  let costShades = 0;
  let rx = 0;
  let ry = 0;
  const { x0, y0 } = region;
  const x1 = Math.min(region.x1, png.width);
  const y1 = Math.min(region.y1, png.height);
  const [lr, lg, lb] = COLOURS.costLow;
  const [hr, hg, hb] = COLOURS.costHigh;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * png.width + x) * 4;
      const r = png.data[i];
      const g = png.data[i + 1];
      const b = png.data[i + 2];
      for (const [name, [cr, cg, cb]] of Object.entries(COLOURS)) {
        const t = TOLERANCE[name];
        if (Math.abs(r - cr) <= t && Math.abs(g - cg) <= t && Math.abs(b - cb) <= t) {
          counts[name]++;
          if (name === "robot") {
            rx += x;
            ry += y;
          }
        }
      }
      // Anything on the line between the two cost shades (inclusive) counts as a cost shade.
      if (r <= lr && r >= hr && g <= lg && g >= hg && b <= lb && b >= hb) {
        const f = (lr - r) / (lr - hr);
        if (Math.abs(lg + f * (hg - lg) - g) <= 6 && Math.abs(lb + f * (hb - lb) - b) <= 6) costShades++;
      }
    }
  }
  const centroid = counts.robot > 0 ? { x: rx / counts.robot, y: ry / counts.robot } : null;
  return { width: png.width, height: png.height, counts, costShades, centroid };
}

function countsText(a) {
  return Object.entries(a.counts)
    .map(([k, v]) => `${k} ${v}`)
    .join(", ") + `, cost shades ${a.costShades}`;
}

async function screenshot(name, region, { quiet = false } = {}) {
  const file = path.join(opts.outDir, name);
  const bytes = await page.screenshot({ path: file, type: "png" });
  const a = analyse(bytes, region);
  const shot = { file, a, text: `${name}: ${a.width}x${a.height} px; in ${region.what}: ${countsText(a)}; robot centroid ${a.centroid ? fmtXY(a.centroid, 1) : "none"}` };
  if (!quiet) info(shot.text);
  return shot;
}

/** what: subset of "costmap", "plan", "robot" that must be visible in the screenshot. */
/** Take screenshot `name` until accept(shot) stops throwing, or the deadline (then rethrow). */
async function retryShot(step, name, region, accept, timeoutMs = TIMEOUT_MS) {
  const deadline = Date.now() + timeoutMs;
  for (let attempt = 1; ; attempt++) {
    const shot = await screenshot(name, region, { quiet: attempt > 1 });
    try {
      accept(shot);
      if (attempt > 1) info(`${shot.text} (attempt ${attempt})`);
      return shot;
    } catch (err) {
      if (!(err instanceof CheckFailure) || Date.now() >= deadline) {
        if (attempt > 1) info(shot.text);
        if (err instanceof CheckFailure) err.message += ` (after ${attempt} screenshots in ${(timeoutMs / 1000).toFixed(0)} s)`;
        throw err;
      }
      if (attempt === 1) info(`${name} not as required yet (${err.message}); re-taking until the deadline`);
      checkDecodeErrors(await readState());
      await new Promise((r) => setTimeout(r, 500));
    }
  }
}

function requireDrawn(step, shot, what = ["costmap", "plan", "robot"]) {
  const { counts } = shot.a;
  const problems = [];
  if (what.includes("costmap") && !(counts.lethal > 500)) problems.push(`lethal #000000 pixels ${counts.lethal} (need > 500: costmap not drawn?)`);
  if (what.includes("plan") && !(counts.plan > 50)) problems.push(`plan #ff00ff pixels ${counts.plan} (need > 50: plan not drawn?)`);
  if (what.includes("robot") && !(counts.robot > 30)) problems.push(`robot #1e90ff pixels ${counts.robot} (need > 30: robot not drawn?)`);
  if (problems.length) throw new CheckFailure(step, `${path.basename(shot.file)}: ${problems.join("; ")}`);
}

// ---------------------------------------------------------------------------------------------
// Main
// ---------------------------------------------------------------------------------------------

const consoleLines = [];
const pageErrors = [];

async function main(browser) {
  page = await browser.newPage();
  await page.setViewport(VIEWPORT);
  page.setDefaultTimeout(TIMEOUT_MS);
  page.on("console", (m) => {
    const line = `${m.type()}: ${m.text()}`;
    consoleLines.push(line);
    if (consoleLines.length > 200) consoleLines.shift();
    if (m.type() === "error") info(`page console ${line}${m.location()?.url ? ` (${m.location().url})` : ""}`);
  });
  page.on("pageerror", (err) => {
    pageErrors.push(String(err?.stack ?? err));
    warn(`uncaught exception in the page: ${err?.message ?? err}`);
  });
  page.on("requestfailed", (req) => info(`page request failed: ${req.url()} ${req.failure()?.errorText ?? ""}`));

  info(`loading ${opts.url} (viewport ${VIEWPORT.width}x${VIEWPORT.height}, timeout ${opts.timeoutS} s per step)`);
  let resp;
  try {
    resp = await page.goto(opts.url, { waitUntil: "domcontentloaded", timeout: TIMEOUT_MS });
  } catch (err) {
    throw new CheckFailure("load", `GET ${opts.url} failed: ${err.message}`);
  }
  if (!resp || !resp.ok()) throw new CheckFailure("load", `GET ${opts.url} -> ${resp ? `${resp.status()} ${resp.statusText()}` : "no response"}`);
  ok(`page loaded: HTTP ${resp.status()} ${resp.headers()["content-type"] ?? ""}, title '${await page.title()}'`);

  // 1. connected, costmap received, plan and robot known.
  const { s: s1 } = await waitState(
    "live",
    "state 'connected', received['/costmap'] >= 1, plan.length >= 2 and robot != null",
    (s) => s.state === "connected" && (s.received?.["/costmap"] ?? 0) >= 1 && Array.isArray(s.plan) && s.plan.length >= 2 && s.robot != null,
    {
      describe: (s) =>
        s == null
          ? "window.alphanav is not defined"
          : `state '${s.state}', received /costmap ${s.received?.["/costmap"]}, plan length ${s.plan?.length}, robot ${JSON.stringify(s.robot)}`,
    },
  );
  for (const f of ["mapToClient", "clientToMap"]) {
    if (!s1.__functions.includes(f)) throw new CheckFailure("hook", `window.alphanav.${f} is not a function (functions: ${s1.__functions.join(", ")})`);
  }
  ok(
    `connected to '${s1.serverName}' (capabilities ${JSON.stringify(s1.capabilities)}), ${Object.keys(s1.topics ?? {}).length} topics, ` +
      `received ${JSON.stringify(s1.received)}`,
  );
  const robot1 = xyOf(s1.robot);
  info(`robot ${fmtXY(robot1)} yaw ${Number(s1.robot.yaw).toFixed(2)}, plan ${s1.plan.length} points ending at ${fmtXY(xyOf(s1.plan.at(-1)))}, stats ${JSON.stringify(s1.stats)}`);

  const region = await mapRegion();
  info(`pixel analysis region: ${region.what}`);
  // The hook can be ahead of the canvas by a frame or two: re-take until drawn (deadline).
  const shot1 = await retryShot("screenshot 1", "live_view_1.png", region, (shot) => requireDrawn("screenshot 1", shot));
  const c1 = shot1.a.centroid;
  ok(`live_view_1.png: costmap (${shot1.a.counts.lethal} lethal px), plan (${shot1.a.counts.plan} px) and robot (${shot1.a.counts.robot} px, centroid ${fmtXY(c1, 1)}) drawn`);
  // The robot as of just after screenshot 1: the baseline for the motion check.
  const robotShot1 = xyOf((await readState()).robot) ?? robot1;
  {
    // The screenshot was taken between the two robot readings: compare with the closer one.
    const cands = [];
    for (const r of [robot1, robotShot1]) {
      const p = await mapToClient(r);
      if (p) cands.push({ p, d: dist(p, c1) });
    }
    if (cands.length === 0) {
      warn(`mapToClient(${fmtXY(robot1)}) of the robot returned null`);
    } else {
      const best = cands.reduce((a, b) => (b.d < a.d ? b : a));
      (best.d > 30 ? warn : info)(`mapToClient(robot) = ${fmtXY(best.p, 1)} px, ${best.d.toFixed(1)} px from the drawn robot's centroid`);
    }
  }

  // 2. the robot moves: >= 0.1 m in window.alphanav.robot, and its blue blob by >= 3 px.
  const px1 = await mapToClient(robotShot1);
  const { s: s2 } = await waitState(
    "motion",
    "window.alphanav.robot to move >= 0.1 m (and >= 4 px by mapToClient) from the first screenshot",
    async (s) => {
      const r = xyOf(s.robot);
      if (!r || dist(r, robotShot1) < 0.1) return false;
      if (px1 == null) return true;
      const p = await mapToClient(r);
      return p == null || dist(p, px1) >= 4;
    },
    { describe: (s) => `robot now ${JSON.stringify(s?.robot)}, at first screenshot ${fmtXY(robotShot1)}` },
  );
  const robot2 = xyOf(s2.robot);
  const shot2 = await retryShot("motion", "live_view_2.png", region, (shot) => {
    requireDrawn("screenshot 2", shot, ["robot"]);
    const m = dist(c1, shot.a.centroid);
    if (m < 3) {
      throw new CheckFailure(
        "motion",
        `robot moved ${dist(robotShot1, robot2).toFixed(3)} m ${fmtXY(robotShot1)} -> ${fmtXY(robot2)} but its #1e90ff centroid moved only ${m.toFixed(2)} px ` +
          `(${fmtXY(c1, 1)} -> ${fmtXY(shot.a.centroid, 1)}); need >= 3 px`,
      );
    }
  });
  const c2 = shot2.a.centroid;
  const moved = dist(c1, c2);
  const m1 = await clientToMap(c1);
  const m2 = await clientToMap(c2);
  const drawnM = m1 && m2 ? ` (~${dist(m1, m2).toFixed(2)} m via clientToMap)` : "";
  ok(
    `robot moved ${dist(robotShot1, robot2).toFixed(3)} m per window.alphanav.robot ${fmtXY(robotShot1)} -> ${fmtXY(robot2)}; ` +
      `drawn robot centroid moved ${moved.toFixed(1)} px ${fmtXY(c1, 1)} -> ${fmtXY(c2, 1)}${drawnM}`,
  );

  // 3. click a goal on the map.
  const goal = opts.goal;
  const pt = await mapToClient(goal);
  if (pt == null || !Number.isFinite(pt.x) || !Number.isFinite(pt.y)) throw new CheckFailure("click", `mapToClient(${goal.x}, ${goal.y}) returned ${JSON.stringify(pt)}`);
  if (pt.x < 0 || pt.y < 0 || pt.x >= VIEWPORT.width || pt.y >= VIEWPORT.height) {
    throw new CheckFailure("click", `mapToClient(${goal.x}, ${goal.y}) = ${fmtXY(pt, 1)} is outside the ${VIEWPORT.width}x${VIEWPORT.height} viewport`);
  }
  const back = await clientToMap(pt);
  if (back) info(`clientToMap(${fmtXY(pt, 1)}) = ${fmtXY(back)} (round trip error ${dist(back, goal).toFixed(4)} m)`);
  const before = (await readState()).goalsSent ?? 0;
  const alreadyThere = (() => {
    const last = xyOf(lastState?.plan?.at(-1));
    return last && dist(last, goal) <= opts.toleranceM;
  })();
  if (alreadyThere) warn(`the plan already ended within ${opts.toleranceM} m of ${fmtXY(goal)} before the click: the re-plan check cannot tell old from new`);
  info(`clicking goal ${fmtXY(goal)} at client ${fmtXY(pt, 1)} px (goalsSent ${before})`);
  await page.mouse.click(pt.x, pt.y);
  const { s: s3 } = await waitState("click", `goalsSent to increase from ${before}`, (s) => (s.goalsSent ?? 0) > before, {
    describe: (s) => `goalsSent ${s?.goalsSent}, lastGoal ${JSON.stringify(s?.lastGoal)}`,
  });
  ok(`click sent a goal: goalsSent ${before} -> ${s3.goalsSent}, lastGoal ${JSON.stringify(s3.lastGoal)}`);
  {
    const lg = xyOf(s3.lastGoal);
    if (lg && Number.isFinite(lg.x) && Number.isFinite(lg.y) && dist(lg, goal) > 0.1) {
      warn(`lastGoal ${fmtXY(lg)} is ${dist(lg, goal).toFixed(3)} m from the clicked map point ${fmtXY(goal)}`);
    }
  }
  const { s: s4 } = await waitState(
    "replan",
    `window.alphanav.plan's last point within ${opts.toleranceM} m of the clicked goal ${fmtXY(goal)}`,
    (s) => {
      const last = xyOf(s.plan?.at?.(-1));
      return Array.isArray(s.plan) && s.plan.length >= 2 && last && dist(last, goal) <= opts.toleranceM;
    },
    { describe: (s) => `plan length ${s?.plan?.length}, last point ${JSON.stringify(s?.plan?.at?.(-1))}, goalsSent ${s?.goalsSent}, robot ${JSON.stringify(s?.robot)}` },
  );
  const last = xyOf(s4.plan.at(-1));
  ok(`re-planned: plan has ${s4.plan.length} points ending at ${fmtXY(last)} (${dist(last, goal).toFixed(3)} m from the goal)`);

  // The click drives the robot: it gets closer to the clicked goal by 0.2 m (or reaches it).
  {
    const d0 = dist(xyOf(s4.robot), goal);
    const { s: s5 } = await waitState(
      "drive",
      `the robot to close in on the clicked goal by 0.2 m (from ${d0.toFixed(3)} m)`,
      (s) => s.robot && (dist(xyOf(s.robot), goal) <= d0 - 0.2 || dist(xyOf(s.robot), goal) <= opts.toleranceM),
      { describe: (s) => `robot ${JSON.stringify(s?.robot)}, ${s?.robot ? dist(xyOf(s.robot), goal).toFixed(3) : "?"} m from the goal` },
    );
    ok(`the robot drives to the clicked goal: ${d0.toFixed(3)} m -> ${dist(xyOf(s5.robot), goal).toFixed(3)} m`);
  }

  const shot3 = await screenshot("live_view_3.png", region);
  // The robot may already be close to (or at) the clicked goal, so the plan can be short here.
  requireDrawn("screenshot 3", shot3, ["costmap", "robot"]);
  if (shot3.a.counts.goal < 10) warn(`live_view_3.png has only ${shot3.a.counts.goal} goal-cross #00a000 pixels`);
  fs.copyFileSync(shot3.file, path.join(opts.outDir, "live_view.png"));
  ok(`live_view_3.png taken (copied to ${path.join(opts.outDir, "live_view.png")})`);

  checkDecodeErrors(await readState());
  ok(`no decode errors; received ${JSON.stringify(lastState.received)}`);
  if (pageErrors.length) warn(`${pageErrors.length} uncaught exception(s) in the page (not failing): ${pageErrors.slice(0, 3).join(" | ")}`);
}

let exitCode = 0;
let browser = null;
const watchdog = setTimeout(() => {
  process.stderr.write(`FAIL: watchdog: page_check did not finish within ${opts.timeoutS * 10} s\n`);
  process.exit(1);
}, TIMEOUT_MS * 10);
watchdog.unref();

try {
  fs.mkdirSync(opts.outDir, { recursive: true });
  for (const f of ["live_view_1.png", "live_view_2.png", "live_view_3.png", "live_view.png", "page_check_failure.png"]) {
    fs.rmSync(path.join(opts.outDir, f), { force: true }); // no stale screenshots from an earlier run
  }
  const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
  if (!fs.existsSync(executablePath)) throw new CheckFailure("launch", `no Chromium at ${executablePath} (apt-get install chromium, or set CHROMIUM)`);
  browser = await puppeteer.launch({
    executablePath,
    headless: true,
    protocolTimeout: Math.max(60000, TIMEOUT_MS),
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--no-first-run",
      "--disable-dev-shm-usage",
      "--proxy-server=direct://",
      "--proxy-bypass-list=*",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--disable-quic",
    ],
  });
  info(`launched ${await browser.version()} from ${executablePath}`);
  await main(browser);
  process.stdout.write(`PASS: page_check (${elapsed().trim()} s, screenshots in ${opts.outDir})\n`);
} catch (err) {
  exitCode = 1;
  const step = err instanceof CheckFailure ? err.step : "internal";
  const msg = err instanceof CheckFailure ? err.message : err?.stack ?? String(err);
  process.stderr.write(`FAIL: ${step}: ${msg}\n`);
  if (page) {
    try {
      await readState();
    } catch {
      /* keep the previous snapshot */
    }
    process.stderr.write(`window.alphanav (functions omitted):\n${dumpState(lastState)}\n`);
    try {
      const file = path.join(opts.outDir, "page_check_failure.png");
      await page.screenshot({ path: file, type: "png" });
      process.stderr.write(`failure screenshot: ${file}\n`);
    } catch (e) {
      process.stderr.write(`(could not save a failure screenshot: ${e.message})\n`);
    }
  }
  if (pageErrors.length) process.stderr.write(`uncaught page exceptions:\n  ${pageErrors.slice(-5).join("\n  ")}\n`);
  const errs = consoleLines.filter((l) => l.startsWith("error") || l.startsWith("warn"));
  if (errs.length) process.stderr.write(`page console errors/warnings (last ${Math.min(20, errs.length)}):\n  ${errs.slice(-20).join("\n  ")}\n`);
} finally {
  if (browser) {
    try {
      await browser.close();
    } catch (e) {
      process.stderr.write(`(browser.close failed: ${e.message})\n`);
      try {
        browser.process()?.kill("SIGKILL");
      } catch {
        /* ignore */
      }
    }
  }
}
process.exit(exitCode);
