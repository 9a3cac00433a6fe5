#!/usr/bin/env node
// Independent Foxglove WebSocket protocol client check for alphanav's foxglove_server.
//
// Talks to a running simulated robot using implementations we did not write:
// @foxglove/ws-protocol (FoxgloveClient), @foxglove/rosmsg (ros2msg schema parser),
// @foxglove/rosmsg2-serialization (CDR reader/writer) and ws (WebSocket).
//
// usage: node client_check.mjs ws://127.0.0.1:PORT/ [--timeout-s 120] [--goal X,Y]
//        [--plan-start X,Y] [--plan-goal X,Y] [--tolerance-m 0.25] [--allow-trailing-bytes] [--expect-time]
//
// Every wait has a deadline of --timeout-s seconds (per check, measured from the start of
// that check). Exit 0 when every check passed; otherwise a "FAIL: <check>: <reason>" on
// stderr and exit 1.

import WebSocket from "ws";
import foxgloveWsProtocol from "@foxglove/ws-protocol";
import { parse as parseMsgDef } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

const { FoxgloveClient } = foxgloveWsProtocol;

const USAGE =
  "usage: node client_check.mjs ws://127.0.0.1:PORT/ [--timeout-s 120] [--goal X,Y] " +
  "[--plan-start X,Y] [--plan-goal X,Y] [--tolerance-m 0.25] [--allow-trailing-bytes] [--expect-time]";

// ---------------------------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------------------------

function parseXY(text, flag) {
  const parts = String(text).split(",").map((s) => Number(s.trim()));
  if (parts.length !== 2 || !parts.every(Number.isFinite)) {
    usageError(`${flag} expects X,Y (two numbers), got '${text}'`);
  }
  return { x: parts[0], y: parts[1] };
}

function usageError(msg) {
  process.stderr.write(`client_check: ${msg}\n${USAGE}\n`);
  process.exit(2);
}

function parseArgs(argv) {
  const opts = {
    url: undefined,
    timeoutS: 120,
    goal: { x: -1.2, y: 0.6 },
    planStart: { x: -1.5, y: 0.0 },
    planGoal: { x: 1.2, y: -0.6 },
    toleranceM: 0.25,
    allowTrailingBytes: false,
    expectTime: false,
  };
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
    } else if (a === "--plan-start") {
      opts.planStart = parseXY(value(), a);
    } else if (a === "--plan-goal") {
      opts.planGoal = parseXY(value(), a);
    } else if (a === "--tolerance-m") {
      opts.toleranceM = Number(value());
      if (!(opts.toleranceM > 0)) usageError("--tolerance-m must be a positive number");
    } else if (a === "--allow-trailing-bytes") {
      opts.allowTrailingBytes = true;
    } else if (a === "--expect-time") {
      opts.expectTime = true;
    } else if (a.startsWith("--")) {
      usageError(`unknown option ${a}`);
    } else if (opts.url === undefined) {
      opts.url = a;
    } else {
      usageError(`unexpected argument ${a}`);
    }
  }
  if (opts.url === undefined) usageError("missing server URL");
  if (!/^wss?:\/\//.test(opts.url)) usageError(`URL must start with ws:// (got ${opts.url})`);
  return opts;
}

const opts = parseArgs(process.argv.slice(2));
const TIMEOUT_MS = opts.timeoutS * 1000;

// ---------------------------------------------------------------------------------------------
// Reporting helpers
// ---------------------------------------------------------------------------------------------

class CheckFailure extends Error {
  constructor(check, message) {
    super(message);
    this.check = check;
  }
}

const t0 = Date.now();
const elapsed = () => ((Date.now() - t0) / 1000).toFixed(1).padStart(6);

function ok(msg) {
  process.stdout.write(`[${elapsed()}s] ok: ${msg}\n`);
}
function info(msg) {
  process.stdout.write(`[${elapsed()}s] .. ${msg}\n`);
}
function warn(msg) {
  process.stdout.write(`[${elapsed()}s] WARNING: ${msg}\n`);
}

/** JSON-ish short rendering: BigInt as number text, typed/long arrays abbreviated. */
function brief(value, maxLen = 600) {
  const text = JSON.stringify(value, (_k, v) => {
    if (typeof v === "bigint") return v.toString();
    if (ArrayBuffer.isView(v)) return `<${v.constructor.name} length ${v.length ?? v.byteLength}>`;
    if (Array.isArray(v) && v.length > 8) {
      return [...v.slice(0, 3), `... ${v.length - 6} more ...`, ...v.slice(-3)];
    }
    return v;
  });
  if (text === undefined) return String(value);
  return text.length > maxLen ? `${text.slice(0, maxLen)}...` : text;
}

const num = (v) => (typeof v === "bigint" ? Number(v) : v);
const dist = (a, b) => Math.hypot(num(a.x) - num(b.x), num(a.y) - num(b.y));
const fmtXY = (p) => `(${num(p.x).toFixed(3)}, ${num(p.y).toFixed(3)})`;

// The first fatal problem seen by an event handler. Every wait rejects as soon as it is set.
let fatal = null;
function setFatal(check, message) {
  if (!fatal) fatal = new CheckFailure(check, message);
}

/**
 * Poll `pred` (every 50 ms) until it returns a truthy value, a fatal problem was recorded, or
 * the deadline passes. `describe` renders what was seen, for the timeout message.
 */
function waitFor(check, what, pred, { timeoutMs = TIMEOUT_MS, describe } = {}) {
  const deadline = Date.now() + timeoutMs;
  return new Promise((resolve, reject) => {
    const tick = () => {
      if (fatal) return reject(fatal);
      let v;
      try {
        v = pred();
      } catch (err) {
        return reject(err instanceof CheckFailure ? err : new CheckFailure(check, err.stack ?? String(err)));
      }
      if (v) return resolve(v);
      if (fatal) return reject(fatal);
      if (Date.now() >= deadline) {
        let seen = "";
        if (describe) {
          try {
            seen = `\n  seen: ${describe()}`;
          } catch (err) {
            seen = `\n  (describe failed: ${err})`;
          }
        }
        return reject(new CheckFailure(check, `timed out after ${(timeoutMs / 1000).toFixed(0)} s waiting for ${what}${seen}`));
      }
      setTimeout(tick, 50);
    };
    tick();
  });
}

// ---------------------------------------------------------------------------------------------
// Schemas we write ourselves (client side)
// ---------------------------------------------------------------------------------------------

const SEP = "=".repeat(80);

// geometry_msgs/msg/PoseStamped in ros2msg form: the .msg text, then for each dependency a line
// of 80 '=' and "MSG: pkg/Name" (spelt as the fields name it, which is what @foxglove/rosmsg
// matches) followed by its text.
const POSE_STAMPED_SCHEMA = [
  "std_msgs/Header header",
  "geometry_msgs/Pose pose",
  SEP,
  "MSG: std_msgs/Header",
  "builtin_interfaces/Time stamp",
  "string frame_id",
  SEP,
  "MSG: builtin_interfaces/Time",
  "int32 sec",
  "uint32 nanosec",
  SEP,
  "MSG: geometry_msgs/Pose",
  "Point position",
  "Quaternion orientation",
  SEP,
  "MSG: geometry_msgs/Point",
  "float64 x",
  "float64 y",
  "float64 z",
  SEP,
  "MSG: geometry_msgs/Quaternion",
  "float64 x 0",
  "float64 y 0",
  "float64 z 0",
  "float64 w 1",
  "",
].join("\n");

const STRING_SCHEMA = "string data\n";

function parseOwnSchema(text) {
  return parseMsgDef(text, { ros2: true });
}

function poseStamped(x, y) {
  return {
    header: { stamp: { sec: 0, nanosec: 0 }, frame_id: "map" },
    pose: { position: { x, y, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
  };
}

function checkCdrHeader(bytes, what) {
  // CDR encapsulation header: 0x00 0x01 (CDR little endian) + 2 option bytes.
  if (bytes.length < 4 || bytes[0] !== 0x00 || bytes[1] !== 0x01) {
    throw new CheckFailure(what, `MessageWriter output does not start with a CDR_LE encapsulation header: ${Array.from(bytes.slice(0, 4))}`);
  }
}

// ---------------------------------------------------------------------------------------------
// b. Raw subprotocol probes
// ---------------------------------------------------------------------------------------------

function rawProbe(url, subprotocol, timeoutMs) {
  const check = `subprotocol ${subprotocol}`;
  return new Promise((resolve, reject) => {
    let done = false;
    const ws = new WebSocket(url, [subprotocol], { handshakeTimeout: timeoutMs });
    const finish = (err, value) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      try {
        ws.terminate();
      } catch {
        /* ignore */
      }
      if (err) reject(new CheckFailure(check, err));
      else resolve(value);
    };
    const timer = setTimeout(
      () => finish(`no serverInfo within ${(timeoutMs / 1000).toFixed(0)} s (readyState ${ws.readyState}, protocol '${ws.protocol}')`),
      timeoutMs,
    );
    ws.on("unexpected-response", (_req, res) => finish(`HTTP upgrade refused: ${res.statusCode} ${res.statusMessage}`));
    ws.on("error", (err) => finish(`WebSocket error: ${err.message}`));
    ws.on("close", (code, reason) => finish(`connection closed before serverInfo (code ${code}, reason '${reason}')`));
    ws.on("open", () => {
      if (ws.protocol !== subprotocol) {
        finish(`server selected subprotocol '${ws.protocol}', expected '${subprotocol}'`);
      }
    });
    ws.on("message", (data, isBinary) => {
      if (isBinary) {
        finish(`first message was binary (${data.length} bytes, opcode ${data[0]}), expected serverInfo JSON text`);
        return;
      }
      let msg;
      try {
        msg = JSON.parse(data.toString("utf8"));
      } catch (err) {
        finish(`first text message is not JSON: ${err.message}: ${data.toString("utf8").slice(0, 200)}`);
        return;
      }
      if (msg.op !== "serverInfo") {
        finish(`first message op is '${msg.op}', expected 'serverInfo': ${brief(msg, 300)}`);
        return;
      }
      finish(null, { protocol: ws.protocol, serverInfo: msg });
    });
  });
}

// ---------------------------------------------------------------------------------------------
// Main client state
// ---------------------------------------------------------------------------------------------

/** channelId -> record */
const channels = new Map();
/** subscriptionId -> channel record */
const subscriptions = new Map();
/** all records ever advertised (for the summary), in advertise order */
const channelRecords = [];
/** topic -> array of handlers (msg, record, event) */
const topicHandlers = new Map();
const statuses = [];
const services = new Map();
const serviceResponses = new Map();
const serviceFailures = new Map();
const parameterReplies = [];
let serverInfo = null;
let serverInfoCount = 0;
let timeEvents = 0;
let lastTimeEvent = null;
let lastClockNs = null;  // the simulator's /clock, to compare the server's Time messages with
let totalDecoded = 0;
let connectionClosed = null;
const tfEdges = new Set();
const tfStaticEdges = new Set();

function onTopic(topic, handler) {
  if (!topicHandlers.has(topic)) topicHandlers.set(topic, []);
  topicHandlers.get(topic).push(handler);
}

const ROS_MSG_NAME = /^[A-Za-z][A-Za-z0-9_]*\/msg\/[A-Za-z][A-Za-z0-9_]*$/;

// d. Required topics and their per-message checks (return null when the message is good, else
// a description of what is wrong with it).
const REQUIRED = [
  {
    topic: "/costmap",
    schemaName: "nav_msgs/msg/OccupancyGrid",
    check(m) {
      const w = num(m.info?.width);
      const h = num(m.info?.height);
      if (m.header?.frame_id !== "map") return `header.frame_id '${m.header?.frame_id}' != 'map'`;
      if (!(num(m.info?.resolution) > 0)) return `info.resolution ${m.info?.resolution} not > 0`;
      if (!(m.data?.length > 0)) return `data.length ${m.data?.length} not > 0`;
      if (w * h !== m.data.length) return `info.width*info.height = ${w}*${h} = ${w * h} != data.length ${m.data.length}`;
      return null;
    },
    describe: (m) => `${m.info.width}x${m.info.height} @ ${Number(num(m.info.resolution).toPrecision(6))} m, origin ${fmtXY(m.info.origin.position)}, frame '${m.header.frame_id}'`,
  },
  {
    topic: "/plan",
    schemaName: "nav_msgs/msg/Path",
    check(m) {
      if (m.header?.frame_id !== "map") return `header.frame_id '${m.header?.frame_id}' != 'map'`;
      if (!(m.poses?.length >= 2)) return `poses.length ${m.poses?.length} < 2`;
      return null;
    },
    describe: (m) => `${m.poses.length} poses from ${fmtXY(m.poses[0].pose.position)} to ${fmtXY(m.poses.at(-1).pose.position)}`,
  },
  {
    topic: "/tf",
    schemaName: "tf2_msgs/msg/TFMessage",
    check() {
      const children = new Set([...tfEdges].map((e) => e.split("->")[1]));
      const missing = ["base_link", "odom"].filter((f) => !children.has(f));
      if (missing.length) return `child_frame_id values seen so far {${[...children].join(", ")}} lack ${missing.join(", ")}`;
      return null;
    },
    describe: () => `frames ${[...tfEdges].sort().join(", ")}`,
  },
  {
    topic: "/camera/camera/depth/image_rect_raw",
    schemaName: "sensor_msgs/msg/Image",
    check(m) {
      if (m.encoding !== "16UC1") return `encoding '${m.encoding}' != '16UC1'`;
      if (num(m.width) !== 640 || num(m.height) !== 480) return `size ${m.width}x${m.height} != 640x480`;
      if (num(m.step) * num(m.height) !== m.data?.length) return `step*height = ${m.step}*${m.height} != data.length ${m.data?.length}`;
      return null;
    },
    describe: (m) => `${m.width}x${m.height} ${m.encoding} step ${m.step}, ${m.data.length} data bytes, frame '${m.header?.frame_id}'`,
  },
  {
    topic: "/odom",
    schemaName: "nav_msgs/msg/Odometry",
    check(m) {
      if (typeof m.child_frame_id !== "string" || m.child_frame_id.length === 0) return `child_frame_id '${m.child_frame_id}' is empty`;
      return null;
    },
    describe: (m) => `'${m.header?.frame_id}' -> '${m.child_frame_id}', position ${fmtXY(m.pose.pose.position)}`,
  },
  {
    topic: "/planner/stats",
    schemaName: "alphanav_msgs/msg/PlannerStats",
    check(m) {
      if (typeof m.reason !== "string") return `field 'reason' is ${typeof m.reason}, expected string (message ${brief(m, 200)})`;
      if (!("expanded" in m)) return `no field 'expanded' (message ${brief(m, 200)})`;
      return null;
    },
    describe: (m) => brief(m, 300),
  },
  {
    topic: "/clock",
    schemaName: "rosgraph_msgs/msg/Clock",
    check(m) {
      if (m.clock === undefined) return `no field 'clock' (message ${brief(m, 200)})`;
      return null;
    },
    describe: (m) => `clock ${brief(m.clock)}`,
  },
];
const required = new Map(REQUIRED.map((r) => [r.topic, { ...r, satisfied: false, count: 0, lastProblem: null, good: null }]));

for (const req of required.values()) {
  onTopic(req.topic, (m) => {
    req.count++;
    if (req.satisfied) return;
    const problem = req.check(m);
    if (problem === null) {
      req.satisfied = true;
      req.good = m;
    } else {
      req.lastProblem = problem;
    }
  });
}

onTopic("/tf", (m) => {
  for (const t of m.transforms ?? []) tfEdges.add(`${t.header?.frame_id}->${t.child_frame_id}`);
});
onTopic("/clock", (m) => {
  if (m.clock !== undefined) lastClockNs = BigInt(m.clock.sec) * 1000000000n + BigInt(m.clock.nanosec);
});
onTopic("/tf_static", (m) => {
  for (const t of m.transforms ?? []) tfStaticEdges.add(`${t.header?.frame_id}->${t.child_frame_id}`);
});

// Latest /plan messages with their arrival time, for the goal checks.
const planLog = [];
onTopic("/plan", (m) => {
  const last = m.poses?.at(-1)?.pose?.position;
  planLog.push({ at: Date.now(), n: m.poses?.length ?? 0, last, frame: m.header?.frame_id });
  if (planLog.length > 200) planLog.shift();
});

function validateChannel(ch) {
  const problems = [];
  if (typeof ch.topic !== "string" || !ch.topic.startsWith("/")) problems.push(`topic '${ch.topic}' is not an absolute ROS topic name`);
  if (ch.encoding !== "cdr") problems.push(`encoding '${ch.encoding}' != 'cdr'`);
  if (ch.schemaEncoding !== "ros2msg") problems.push(`schemaEncoding '${ch.schemaEncoding}' != 'ros2msg'`);
  if (!ROS_MSG_NAME.test(ch.schemaName ?? "")) problems.push(`schemaName '${ch.schemaName}' is not of the form pkg/msg/Type`);
  if (typeof ch.schema !== "string") problems.push(`schema is ${typeof ch.schema}, expected string`);
  return problems;
}

function schemaExcerpt(schema) {
  const lines = String(schema).split("\n");
  return lines.slice(0, 12).map((l) => `      | ${l}`).join("\n") + (lines.length > 12 ? `\n      | ... (${lines.length} lines)` : "");
}

function handleAdvertise(client, newChannels) {
  for (const ch of newChannels) {
    const existing = channels.get(ch.id);
    if (existing) {
      const same = existing.ch.topic === ch.topic && existing.ch.schemaName === ch.schemaName && existing.ch.schema === ch.schema && existing.ch.encoding === ch.encoding;
      if (!same) {
        setFatal("advertise", `channel id ${ch.id} re-advertised with different topic/schema while still advertised: was ${existing.ch.topic} (${existing.ch.schemaName}), now ${ch.topic} (${ch.schemaName})`);
        return;
      }
      continue; // duplicate advertisement of an identical channel: keep the subscription
    }
    const problems = validateChannel(ch);
    if (problems.length) {
      setFatal("advertise", `channel ${ch.id} topic ${ch.topic}: ${problems.join("; ")}`);
      return;
    }
    const req = required.get(ch.topic);
    if (req && ch.schemaName !== req.schemaName) {
      setFatal("advertise", `required topic ${ch.topic} advertised with schemaName '${ch.schemaName}', expected '${req.schemaName}'`);
      return;
    }
    let reader;
    let defs;
    try {
      defs = parseMsgDef(ch.schema, { ros2: true });
      reader = new MessageReader(defs);
    } catch (err) {
      setFatal(
        "advertise",
        `channel ${ch.id} topic ${ch.topic} (${ch.schemaName}): @foxglove/rosmsg parse(schema, {ros2: true}) / MessageReader rejected the schema: ${err.message}\n    schema:\n${schemaExcerpt(ch.schema)}`,
      );
      return;
    }
    const rec = {
      ch,
      reader,
      defs,
      subId: undefined,
      count: 0,
      bytes: 0,
      trailing: 0,
      lastTs: null,
      advertised: true,
    };
    channels.set(ch.id, rec);
    channelRecords.push(rec);
    rec.subId = client.subscribe(ch.id);
    subscriptions.set(rec.subId, rec);
    info(`advertised #${ch.id} ${ch.topic} [${ch.schemaName}] -> subscribed (sub ${rec.subId}, ${defs.length} definitions)`);
  }
}

function handleUnadvertise(ids) {
  for (const id of ids) {
    const rec = channels.get(id);
    if (!rec) {
      warn(`server unadvertised unknown channel id ${id}`);
      continue;
    }
    rec.advertised = false;
    channels.delete(id);
    info(`unadvertised #${id} ${rec.ch.topic}`);
  }
}

function handleMessage(ev) {
  const rec = subscriptions.get(ev.subscriptionId);
  if (!rec) {
    setFatal("message", `Message Data for unknown subscription id ${ev.subscriptionId} (${ev.data.byteLength} bytes)`);
    return;
  }
  const topic = rec.ch.topic;
  // e. receive timestamps: non-zero, non-decreasing per subscription.
  const ts = ev.timestamp;
  if (typeof ts !== "bigint" || ts === 0n) {
    setFatal("timestamps", `${topic}: Message Data receive timestamp is ${ts} (must be non-zero uint64 ns)`);
    return;
  }
  if (rec.lastTs !== null && ts < rec.lastTs) {
    setFatal("timestamps", `${topic}: receive timestamp went backwards: ${rec.lastTs} -> ${ts} ns (subscription ${ev.subscriptionId})`);
    return;
  }
  rec.lastTs = ts;
  rec.firstTs ??= ts;

  let msg;
  try {
    msg = rec.reader.readMessage(ev.data);
  } catch (err) {
    setFatal("decode", `${topic} [${rec.ch.schemaName}]: MessageReader failed on a ${ev.data.byteLength}-byte payload: ${err.message}`);
    return;
  }
  const trailing = ev.data.byteLength - rec.reader.lastReadByteLength();
  if (trailing > 3) {
    // CDR may pad the end to 4-byte alignment; more than that means payload and schema disagree.
    rec.trailing++;
    if (!opts.allowTrailingBytes) {
      setFatal(
        "decode",
        `${topic} [${rec.ch.schemaName}]: decoding consumed ${rec.reader.lastReadByteLength()} of ${ev.data.byteLength} payload bytes ` +
          `(${trailing} trailing): the payload does not match the advertised schema (use --allow-trailing-bytes to only warn)`,
      );
      return;
    }
  }
  rec.count++;
  rec.bytes += ev.data.byteLength;
  totalDecoded++;
  for (const h of topicHandlers.get(topic) ?? []) {
    try {
      h(msg, rec, ev);
    } catch (err) {
      setFatal("decode", `${topic} [${rec.ch.schemaName}]: decoded message has unexpected shape: ${err.message} (message ${brief(msg, 300)})`);
      return;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Summary
// ---------------------------------------------------------------------------------------------

function summaryText() {
  const rows = channelRecords.map((r) => [
    r.ch.topic,
    r.ch.schemaName,
    r.count > 0 ? String(r.count) : "no message in window",
    String(r.bytes),
    (r.advertised ? "" : "unadvertised ") + (r.trailing ? `${r.trailing} with trailing bytes` : ""),
  ]);
  const header = ["topic", "schemaName", "count", "bytes", "notes"];
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (cols) => cols.map((c, i) => c.padEnd(widths[i])).join("  ").trimEnd();
  const out = [`summary: ${channelRecords.length} advertised channels, ${totalDecoded} messages decoded`];
  out.push(`  ${line(header)}`);
  out.push(`  ${widths.map((w) => "-".repeat(w)).join("  ")}`);
  for (const r of rows) out.push(`  ${line(r)}`);
  const silent = channelRecords.filter((r) => r.count === 0).map((r) => r.ch.topic);
  if (silent.length) out.push(`  no message in window (not a failure): ${silent.join(", ")}`);
  if (tfEdges.size) out.push(`  /tf frames (parent->child): ${[...tfEdges].sort().join(", ")}`);
  if (tfStaticEdges.size) out.push(`  /tf_static frames (parent->child): ${[...tfStaticEdges].sort().join(", ")}`);
  if (timeEvents) out.push(`  server Time messages: ${timeEvents} (last ${lastTimeEvent} ns)`);
  if (statuses.length) {
    out.push(`  status messages from the server (${statuses.length}):`);
    for (const s of statuses.slice(-15)) out.push(`    level ${s.level}: ${s.message}`);
  }
  return out.join("\n");
}

function requiredStateText() {
  return [...required.values()]
    .map((r) => {
      const recs = channelRecords.filter((c) => c.ch.topic === r.topic);
      const adv = recs.length ? `advertised as ${recs.map((c) => c.ch.schemaName).join("/")}` : "NOT advertised";
      const state = r.satisfied ? "ok" : r.count ? `last problem: ${r.lastProblem}` : "no message";
      return `\n    ${r.topic} (${r.schemaName}): ${adv}, ${r.count} messages, ${state}`;
    })
    .join("");
}

// ---------------------------------------------------------------------------------------------
// Main
// ---------------------------------------------------------------------------------------------

let client = null;
let socket = null;

async function main() {
  info(`client_check against ${opts.url} (timeout ${opts.timeoutS} s per check)`);

  // b. Raw subprotocol negotiation, one connection per subprotocol.
  for (const proto of ["foxglove.sdk.v1", "foxglove.websocket.v1"]) {
    const res = await rawProbe(opts.url, proto, Math.min(TIMEOUT_MS, 30000));
    ok(`subprotocol: offering only '${proto}' -> selected '${res.protocol}', first message serverInfo (name '${res.serverInfo.name}')`);
  }

  // a. FoxgloveClient connection.
  socket = new WebSocket(opts.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  client = new FoxgloveClient({ ws: socket });
  let opened = false;
  client.on("open", () => {
    opened = true;
  });
  client.on("error", (err) => {
    setFatal("connection", `FoxgloveClient error: ${err?.message ?? err}`);
  });
  client.on("close", (ev) => {
    connectionClosed = { code: ev?.code, reason: String(ev?.reason ?? "") };
    setFatal("connection", `server closed the connection (code ${ev?.code}, reason '${ev?.reason ?? ""}')`);
  });
  client.on("serverInfo", (si) => {
    serverInfo = si;
    serverInfoCount++;
  });
  client.on("status", (s) => {
    statuses.push({ ...s, at: Date.now() });
    info(`status from server: level ${s.level}: ${s.message}`);
  });
  client.on("advertise", (chs) => handleAdvertise(client, chs));
  client.on("unadvertise", (ids) => handleUnadvertise(ids));
  client.on("message", (ev) => handleMessage(ev));
  client.on("time", (ev) => {
    timeEvents++;
    lastTimeEvent = ev.timestamp;
  });
  client.on("advertiseServices", (svcs) => {
    for (const s of svcs) {
      services.set(s.id, s);
      info(`service #${s.id} ${s.name} [${s.type}]`);
    }
  });
  client.on("unadvertiseServices", (ids) => {
    for (const id of ids) services.delete(id);
  });
  client.on("serviceCallResponse", (ev) => serviceResponses.set(ev.callId, ev));
  client.on("serviceCallFailure", (ev) => serviceFailures.set(ev.callId, ev));
  client.on("parameterValues", (ev) => parameterReplies.push(ev));

  await waitFor("serverInfo", "the FoxgloveClient connection to open and serverInfo to arrive", () => opened && serverInfo, {
    describe: () => `open=${opened}, readyState=${socket.readyState}`,
  });
  {
    const si = serverInfo;
    const problems = [];
    if (socket.protocol !== FoxgloveClient.SUPPORTED_SUBPROTOCOL) problems.push(`selected subprotocol '${socket.protocol}'`);
    if (typeof si.name !== "string" || si.name.length === 0) problems.push(`name '${si.name}' empty`);
    const caps = Array.isArray(si.capabilities) ? si.capabilities : [];
    for (const c of ["clientPublish", "services", "parameters"]) if (!caps.includes(c)) problems.push(`capabilities lack '${c}'`);
    if (!Array.isArray(si.supportedEncodings) || !si.supportedEncodings.includes("cdr")) problems.push(`supportedEncodings ${brief(si.supportedEncodings)} lack 'cdr'`);
    if (typeof si.sessionId !== "string" || si.sessionId.length === 0) problems.push(`sessionId ${brief(si.sessionId)} missing/empty`);
    if (problems.length) throw new CheckFailure("serverInfo", `${problems.join("; ")} (serverInfo ${brief(si)})`);
    ok(
      `serverInfo name '${si.name}', capabilities [${caps.join(", ")}], supportedEncodings [${si.supportedEncodings.join(", ")}], sessionId '${si.sessionId}'` +
        (si.metadata ? `, metadata ${brief(si.metadata, 200)}` : ""),
    );
  }

  // c. advertise (handled by handleAdvertise): wait for the first channels.
  await waitFor("advertise", "at least one advertised channel", () => channelRecords.length > 0);
  ok(`advertise: ${channelRecords.length} channels so far, all cdr/ros2msg with schemas accepted by @foxglove/rosmsg; subscribed to all`);

  // d. required topics.
  await waitFor("topics", "a valid message on every required topic", () => [...required.values()].every((r) => r.satisfied), {
    describe: requiredStateText,
  });
  for (const r of required.values()) ok(`${r.topic} [${r.schemaName}]: ${r.describe(r.good)}`);
  ok(`/tf frames (parent->child) seen: ${[...tfEdges].sort().join(", ")}`);

  // e. timestamps (checked on every message as it arrives).
  {
    const recs = channelRecords.filter((r) => r.count > 0);
    ok(`timestamps: ${totalDecoded} Message Data receive timestamps non-zero and non-decreasing on ${recs.length} subscriptions` +
      (recs.length ? ` (e.g. ${recs[0].ch.topic}: ${recs[0].firstTs} .. ${recs[0].lastTs} ns)` : ""));
  }

  // f. clientPublish /goal_pose -> /plan ends at the goal.
  {
    const writer = new MessageWriter(parseOwnSchema(POSE_STAMPED_SCHEMA));
    const bytes = writer.writeMessage(poseStamped(opts.goal.x, opts.goal.y));
    checkCdrHeader(bytes, "clientPublish");
    const goalChannel = client.advertise({
      topic: "/goal_pose",
      encoding: "cdr",
      schemaName: "geometry_msgs/msg/PoseStamped",
      schema: POSE_STAMPED_SCHEMA,
      schemaEncoding: "ros2msg",
    });
    const firstSend = Date.now();
    const statusIndex = statuses.length;
    let lastSend = 0;
    let sends = 0;
    info(`clientPublish: advertised client channel ${goalChannel} /goal_pose, sending goal ${fmtXY(opts.goal)} (${bytes.length} CDR bytes) every ~3 s`);
    const hit = await waitFor(
      "clientPublish",
      `a /plan whose last pose is within ${opts.toleranceM} m of the published goal ${fmtXY(opts.goal)}`,
      () => {
        if (Date.now() - lastSend >= 3000) {
          client.sendMessage(goalChannel, bytes);
          lastSend = Date.now();
          sends++;
        }
        return planLog.find((p) => p.at >= firstSend && p.n >= 2 && p.last && dist(p.last, opts.goal) <= opts.toleranceM);
      },
      {
        describe: () => {
          const recent = planLog.filter((p) => p.at >= firstSend).slice(-5);
          const st = statuses.slice(statusIndex).map((s) => `level ${s.level}: ${s.message}`);
          return `${sends} goal messages sent; ${planLog.filter((p) => p.at >= firstSend).length} /plan messages since the first send` +
            (recent.length ? `, latest ends at ${recent.map((p) => (p.last ? `${fmtXY(p.last)} (${p.n} poses)` : `(${p.n} poses)`)).join(", ")}` : "") +
            (st.length ? `; status messages: ${st.join(" | ")}` : "; no status messages");
        },
      },
    );
    ok(`clientPublish: /goal_pose accepted, /plan now ends at ${fmtXY(hit.last)} (${dist(hit.last, opts.goal).toFixed(3)} m from the goal, ${hit.n} poses, after ${sends} sends, ${((hit.at - firstSend) / 1000).toFixed(1)} s)`);
  }

  // g. a client channel outside the whitelist is refused with a status; the connection survives.
  {
    const statusIndex = statuses.length;
    const badChannel = client.advertise({
      topic: "/not_allowed",
      encoding: "cdr",
      schemaName: "std_msgs/msg/String",
      schema: STRING_SCHEMA,
      schemaEncoding: "ros2msg",
    });
    const refusal = await waitFor(
      "clientPublish whitelist",
      "a status message (level 1 or 2) mentioning /not_allowed after advertising it",
      () => statuses.slice(statusIndex).find((s) => (s.level === 1 || s.level === 2) && String(s.message).includes("/not_allowed")),
      { describe: () => `statuses since the advertise: ${brief(statuses.slice(statusIndex).map((s) => ({ level: s.level, message: s.message })))}` },
    );
    ok(`clientPublish whitelist: /not_allowed refused with status level ${refusal.level}: '${refusal.message}'`);
    // Publishing on the refused channel must not break the connection either.
    const strBytes = new MessageWriter(parseMsgDef(STRING_SCHEMA, { ros2: true })).writeMessage({ data: "client_check: must be dropped" });
    client.sendMessage(badChannel, strBytes);
    const before = totalDecoded;
    await waitFor("clientPublish whitelist", "messages to keep flowing after the refused channel", () => totalDecoded > before + 2, {
      describe: () => `${totalDecoded - before} messages since, connection ${connectionClosed ? `closed ${brief(connectionClosed)}` : "open"}`,
    });
    ok("clientPublish whitelist: connection still usable after the refusal (messages keep arriving)");
  }

  // h. services: /plan nav_msgs/srv/GetPlan.
  {
    const svc = await waitFor("services", "an advertised service named /plan", () => [...services.values()].find((s) => s.name === "/plan"), {
      describe: () => `services: ${[...services.values()].map((s) => `${s.name} [${s.type}]`).join(", ") || "none"}`,
    });
    if (svc.type !== "nav_msgs/srv/GetPlan") throw new CheckFailure("services", `/plan service type is '${svc.type}', expected 'nav_msgs/srv/GetPlan'`);
    const form = svc.request ? "request/response objects" : "requestSchema/responseSchema strings";
    const reqSchema = svc.request?.schema ?? svc.requestSchema;
    const resSchema = svc.response?.schema ?? svc.responseSchema;
    if (typeof reqSchema !== "string" || typeof resSchema !== "string") {
      throw new CheckFailure("services", `/plan advertises no request/response schema: ${brief(svc, 400)}`);
    }
    for (const [which, def] of [["request", svc.request], ["response", svc.response]]) {
      if (def && def.encoding !== undefined && def.encoding !== "cdr") throw new CheckFailure("services", `/plan ${which}.encoding '${def.encoding}' != 'cdr'`);
      if (def && def.schemaEncoding !== undefined && def.schemaEncoding !== "ros2msg") throw new CheckFailure("services", `/plan ${which}.schemaEncoding '${def.schemaEncoding}' != 'ros2msg'`);
    }
    let reqWriter;
    let resReader;
    try {
      reqWriter = new MessageWriter(parseMsgDef(reqSchema, { ros2: true }));
    } catch (err) {
      throw new CheckFailure("services", `/plan request schema rejected by @foxglove/rosmsg: ${err.message}\n    schema:\n${schemaExcerpt(reqSchema)}`);
    }
    try {
      resReader = new MessageReader(parseMsgDef(resSchema, { ros2: true }));
    } catch (err) {
      throw new CheckFailure("services", `/plan response schema rejected by @foxglove/rosmsg: ${err.message}\n    schema:\n${schemaExcerpt(resSchema)}`);
    }
    const data = reqWriter.writeMessage({
      start: poseStamped(opts.planStart.x, opts.planStart.y),
      goal: poseStamped(opts.planGoal.x, opts.planGoal.y),
      tolerance: 0.0,
    });
    checkCdrHeader(data, "services");
    const callId = 4200 + Math.floor(Math.random() * 1000);
    info(`services: /plan #${svc.id} (${form}${svc.request?.schemaName ? `, ${svc.request.schemaName}` : ""}), calling ${fmtXY(opts.planStart)} -> ${fmtXY(opts.planGoal)} with callId ${callId}`);
    client.sendServiceCallRequest({ serviceId: svc.id, callId, encoding: "cdr", data });
    const reply = await waitFor("services", `serviceCallResponse for callId ${callId}`, () => serviceResponses.get(callId) ?? serviceFailures.get(callId), {
      describe: () => `responses for callIds [${[...serviceResponses.keys()]}], failures [${[...serviceFailures.keys()]}]`,
    });
    if (reply.op === "serviceCallFailure") throw new CheckFailure("services", `/plan call ${callId} failed: serviceCallFailure message '${reply.message}'`);
    if (reply.serviceId !== svc.id) throw new CheckFailure("services", `response serviceId ${reply.serviceId} != ${svc.id}`);
    if (reply.encoding !== "cdr") throw new CheckFailure("services", `response encoding '${reply.encoding}' != 'cdr'`);
    let res;
    try {
      res = resReader.readMessage(reply.data);
    } catch (err) {
      throw new CheckFailure("services", `decoding the ${reply.data.byteLength}-byte /plan response failed: ${err.message}`);
    }
    const poses = res.plan?.poses ?? [];
    if (poses.length < 2) throw new CheckFailure("services", `GetPlan response has ${poses.length} poses (< 2): ${brief(res, 400)}`);
    const last = poses.at(-1).pose.position;
    const d = dist(last, opts.planGoal);
    if (d > opts.toleranceM) throw new CheckFailure("services", `GetPlan last pose ${fmtXY(last)} is ${d.toFixed(3)} m from the goal ${fmtXY(opts.planGoal)} (> ${opts.toleranceM} m)`);
    ok(`services: /plan GetPlan -> ${poses.length} poses in '${res.plan.header?.frame_id}', ${fmtXY(poses[0].pose.position)} .. ${fmtXY(last)} (${d.toFixed(3)} m from goal)`);
  }

  // i. parameters.
  {
    const name = "/planner_server.algorithm";
    client.getParameters([name], "q1");
    const r1 = await waitFor("parameters", `parameterValues with id 'q1' for ${name}`, () => parameterReplies.find((p) => p.id === "q1"), {
      describe: () => `parameterValues replies: ${brief(parameterReplies.map((p) => ({ id: p.id, n: p.parameters?.length })))}`,
    });
    const p = (r1.parameters ?? []).find((x) => x.name === name);
    if (!p) throw new CheckFailure("parameters", `reply q1 does not contain ${name}: ${brief(r1, 400)}`);
    if (typeof p.value !== "string") throw new CheckFailure("parameters", `${name} value is ${typeof p.value} (${brief(p.value)}), expected a string`);
    ok(`parameters: ${name} = '${p.value}'`);

    client.getParameters([], "q_all");
    const r2 = await waitFor("parameters", "parameterValues with id 'q_all' for getParameters([])", () => parameterReplies.find((x) => x.id === "q_all"), {
      describe: () => `parameterValues replies: ${brief(parameterReplies.map((x) => ({ id: x.id, n: x.parameters?.length })))}`,
    });
    const all = r2.parameters ?? [];
    if (all.length === 0) throw new CheckFailure("parameters", "getParameters([]) returned an empty list");
    const badNames = all.map((x) => x.name).filter((n) => typeof n !== "string" || !/^\/[^\s.]+\.\S+$/.test(n));
    if (badNames.length) throw new CheckFailure("parameters", `names not of the form /node.param: ${brief(badNames)}`);
    const nodes = [...new Set(all.map((x) => x.name.slice(0, x.name.indexOf("."))))];
    ok(`parameters: getParameters([]) -> ${all.length} parameters on ${nodes.length} nodes (${nodes.join(", ")}), e.g. ${all.slice(0, 4).map((x) => `${x.name}=${brief(x.value, 40)}`).join(", ")}`);
  }

  // j. Every channel of the demo decoded: the two that only speak on an event get one.
  //    /parameter_events: a set_parameters call through the services capability (the
  //    navigator's max_linear, set to what it is); /navigator/result: the goal of (f) reached.
  {
    const svc = await waitFor("every channel", "an advertised service /navigator/set_parameters", () =>
      [...services.values()].find((s) => s.name === "/navigator/set_parameters"),
    );
    const writer = new MessageWriter(parseMsgDef(svc.request?.schema ?? svc.requestSchema, { ros2: true }));
    const reader = new MessageReader(parseMsgDef(svc.response?.schema ?? svc.responseSchema, { ros2: true }));
    const value = {
      type: 3, bool_value: false, integer_value: 0n, double_value: 0.25, string_value: "", byte_array_value: new Uint8Array(),
      bool_array_value: [], integer_array_value: [], double_array_value: [], string_array_value: [],
    };
    const callId = 5200 + Math.floor(Math.random() * 1000);
    client.sendServiceCallRequest({ serviceId: svc.id, callId, encoding: "cdr", data: writer.writeMessage({ parameters: [{ name: "max_linear", value }] }) });
    const reply = await waitFor("every channel", `the set_parameters reply ${callId}`, () => serviceResponses.get(callId) ?? serviceFailures.get(callId));
    if (reply.op === "serviceCallFailure") throw new CheckFailure("every channel", `/navigator/set_parameters failed: '${reply.message}'`);
    const result = reader.readMessage(reply.data).results?.[0];
    if (!result?.successful) throw new CheckFailure("every channel", `/navigator/set_parameters max_linear 0.25 refused: ${brief(result)}`);
    ok("services: /navigator/set_parameters max_linear = 0.25 taken (a /parameter_events message to come)");
    const silent = () => [...channels.values()].filter((r) => r.count === 0).map((r) => r.ch.topic);
    await waitFor("every channel", "a decoded message on every advertised channel", () => silent().length === 0, {
      describe: () => `still silent: ${silent().join(", ")}`,
    });
    ok(`every channel: all ${channels.size} advertised channels decoded from their schemas`);
  }

  // k. time: with node time apart from wall time (--expect-time: the demo runs scaled), the
  //    server says so and its Time messages follow the simulator's /clock.
  if (opts.expectTime && !serverInfo.capabilities.includes("time")) {
    throw new CheckFailure("time", `node time is scaled, yet capabilities are [${serverInfo.capabilities}] without 'time'`);
  }
  if (serverInfo.capabilities.includes("time")) {
    const start = timeEvents;
    await waitFor("time", "3 Time messages", () => timeEvents >= start + 3 && lastClockNs !== null, {
      describe: () => `${timeEvents - start} Time messages, /clock ${lastClockNs}`,
    });
    const offsetS = Number(BigInt(lastTimeEvent) - lastClockNs) / 1e9;
    if (Math.abs(offsetS) > 2) throw new CheckFailure("time", `Time ${lastTimeEvent} ns is ${offsetS.toFixed(3)} s from /clock ${lastClockNs} ns`);
    ok(`time: ${timeEvents} Time messages, the last ${offsetS.toFixed(3)} s from the simulator's /clock`);
  }

  if (fatal) throw fatal;
  if (serverInfoCount !== 1) warn(`received ${serverInfoCount} serverInfo messages on one connection`);
  process.stdout.write(`${summaryText()}\n`);
  process.stdout.write(`PASS: client_check (${elapsed().trim()} s)\n`);
}

// Hard stop, in case something waits outside waitFor.
const watchdog = setTimeout(() => {
  process.stderr.write(`FAIL: watchdog: client_check did not finish within ${(opts.timeoutS * 10).toFixed(0)} s\n`);
  process.exit(1);
}, TIMEOUT_MS * 10);
watchdog.unref();

let exitCode = 0;
try {
  await main();
} catch (err) {
  exitCode = 1;
  const check = err instanceof CheckFailure ? err.check : "internal";
  const msg = err instanceof CheckFailure ? err.message : err?.stack ?? String(err);
  process.stderr.write(`FAIL: ${check}: ${msg}\n`);
  process.stderr.write(`${summaryText()}\n`);
} finally {
  try {
    client?.close();
  } catch {
    /* ignore */
  }
}
process.exit(exitCode);
