// The live view's CPU budget (scripts/bench-live-view.sh): the server
// process' CPU with no client subscribed, then with one subscribed to the
// costmap, the plan, /tf, /odom and the depth image, then idle again; the
// extra is the subscribed phase against the mean of the idle ones (same run:
// this machine's speed moves between runs). Prints JSON.
//   node bench_cpu.mjs ws://127.0.0.1:PORT/ --pid PID [--seconds 30]
import fs from "node:fs";
import WebSocket from "ws";

const args = process.argv.slice(2);
const opt = (n, d) => (args.indexOf(n) >= 0 ? args[args.indexOf(n) + 1] : d);
const url = args[0];
const pid = Number(opt("--pid", "0"));
const seconds = Number(opt("--seconds", "30"));
const topics = ["/costmap", "/plan", "/tf", "/odom", "/camera/camera/depth/image_rect_raw"];
const ticksPerSecond = 100;  // USER_HZ on Linux

function cpuTicks() {
  const f = fs.readFileSync(`/proc/${pid}/stat`, "utf8");
  const rest = f.slice(f.lastIndexOf(")") + 2).split(" ");
  return Number(rest[11]) + Number(rest[12]);  // utime + stime (fields 14, 15)
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const ws = new WebSocket(url, ["foxglove.websocket.v1"]);
ws.binaryType = "nodebuffer";
const channels = new Map();
const stats = new Map(topics.map((t) => [t, { messages: 0, bytes: 0 }]));
const subTopic = new Map();
let counting = false;
ws.on("message", (d, binary) => {
  if (!binary) {
    const m = JSON.parse(d.toString());
    if (m.op === "advertise") for (const c of m.channels) channels.set(c.topic, c);
    return;
  }
  if (d[0] !== 1 || !counting) return;
  const s = stats.get(subTopic.get(d.readUInt32LE(1)));
  if (s) {
    s.messages += 1;
    s.bytes += d.length;
  }
});
const deadline = Date.now() + 60000;
while (!topics.every((t) => channels.has(t))) {
  if (Date.now() > deadline) {
    console.error(`FAIL: not advertised within 60 s: ${topics.filter((t) => !channels.has(t)).join(", ")}`);
    process.exit(1);
  }
  await sleep(100);
}

async function phase() {
  const t0 = Date.now(), c0 = cpuTicks();
  await sleep(seconds * 1000);
  return (100 * (cpuTicks() - c0)) / ticksPerSecond / ((Date.now() - t0) / 1000);  // % of one core
}

const idleBefore = await phase();
let id = 1;
for (const t of topics) {
  subTopic.set(id, t);
  ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: id++, channelId: channels.get(t).id }] }));
}
await sleep(2000);  // the readers match, latched samples arrive: not counted
counting = true;
const subscribed = await phase();
counting = false;
ws.send(JSON.stringify({ op: "unsubscribe", subscriptionIds: [...subTopic.keys()] }));
await sleep(2000);
const idleAfter = await phase();
const idle = (idleBefore + idleAfter) / 2;
const out = {
  bench: "live_view_cpu",
  seconds_per_phase: seconds,
  cpu_percent_of_one_core: {
    idle_before: +idleBefore.toFixed(2),
    subscribed: +subscribed.toFixed(2),
    idle_after: +idleAfter.toFixed(2),
    extra: +(subscribed - idle).toFixed(2),
  },
  budget_percent: 10,
  within_budget: subscribed - idle <= 10,
  topics: Object.fromEntries(
    [...stats].map(([t, s]) => [t, { messages: s.messages, hz: +(s.messages / seconds).toFixed(2), mbytes_per_s: +(s.bytes / seconds / 1e6).toFixed(3) }]),
  ),
};
console.log(JSON.stringify(out, null, 2));
ws.close();
process.exit(0);
