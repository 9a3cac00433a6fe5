// Bad clients against a running foxglove_server (tests/foxglove/run_bad_clients.sh):
// not-WebSocket bytes, handshakes without our subprotocol, garbage frames,
// unknown ops, subscriptions to channels that do not exist, 50 connect /
// disconnect cycles, and a client that stops reading while subscribed to the
// depth image. Through all of it a healthy client keeps receiving /tf, the
// server's memory stays bounded, and a fresh client is served at the end.
//
//   node bad_clients.mjs ws://127.0.0.1:PORT/ --pid PID [--timeout-s 120]
import net from "node:net";
import fs from "node:fs";
import http from "node:http";
import WebSocket from "ws";

const args = process.argv.slice(2);
const url = args[0];
const opt = (name, dflt) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : dflt;
};
const pid = Number(opt("--pid", "0"));
const timeoutS = Number(opt("--timeout-s", "120"));
const { hostname, port } = new URL(url);
const deadline = Date.now() + timeoutS * 1000;

function fail(why) {
  console.error(`FAIL: ${why}`);
  process.exit(1);
}
function ok(what) {
  console.log(`ok: ${what}`);
}
function rssMb() {
  const s = fs.readFileSync(`/proc/${pid}/status`, "utf8");
  return Number(/VmRSS:\s+(\d+)/.exec(s)[1]) / 1024;
}
function alive() {
  try {
    process.kill(pid, 0);
    return true;
  } catch {
    return false;
  }
}
async function until(what, cond, seconds) {
  const end = Math.min(deadline, Date.now() + seconds * 1000);
  while (!cond()) {
    if (Date.now() > end) fail(`timed out waiting for ${what}`);
    if (!alive()) fail(`the server process died while waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 50));
  }
}

// A minimal client of our own making: advertise → channels by topic, status lines, message counts.
function client(protocols = ["foxglove.websocket.v1"]) {
  const ws = new WebSocket(url, protocols);
  ws.binaryType = "nodebuffer";
  const c = { ws, open: false, closed: false, info: null, channels: new Map(), statuses: [], parameterReplies: [], counts: new Map(), subs: new Map() };
  ws.on("open", () => (c.open = true));
  ws.on("close", () => (c.closed = true));
  ws.on("error", () => {});
  ws.on("message", (data, isBinary) => {
    if (!isBinary) {
      const m = JSON.parse(data.toString());
      if (m.op === "serverInfo") c.info = m;
      if (m.op === "advertise") for (const ch of m.channels) c.channels.set(ch.topic, ch);
      if (m.op === "status") c.statuses.push(m);
      if (m.op === "parameterValues") c.parameterReplies.push(m);
      return;
    }
    if (data[0] === 1) {
      const topic = c.subs.get(data.readUInt32LE(1));
      c.counts.set(topic, (c.counts.get(topic) ?? 0) + 1);
    }
  });
  c.subscribe = (topic, id) => {
    c.subs.set(id, topic);
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id, channelId: c.channels.get(topic).id }] }));
  };
  c.count = (topic) => c.counts.get(topic) ?? 0;
  return c;
}

async function rawTcp(bytes) {
  await new Promise((resolve) => {
    const s = net.connect(Number(port), hostname, () => {
      s.write(bytes);
      setTimeout(() => s.destroy(), 200);
    });
    s.on("error", () => {});
    s.on("close", resolve);
  });
}

function httpGet(path) {
  return new Promise((resolve, reject) => {
    http
      .get({ host: hostname, port, path }, (res) => {
        let body = "";
        res.on("data", (d) => (body += d));
        res.on("end", () => resolve({ status: res.statusCode, body, type: res.headers["content-type"] }));
      })
      .on("error", reject);
  });
}

const rss0 = rssMb();
console.log(`server RSS at start: ${rss0.toFixed(1)} MB`);

// The healthy client: /tf throughout.
const healthy = client();
await until("serverInfo for the healthy client", () => healthy.info, 30);
await until("/tf advertised", () => healthy.channels.has("/tf"), 30);
healthy.subscribe("/tf", 1);
await until("/tf messages", () => healthy.count("/tf") > 0, 30);
ok("a healthy client receives /tf");

// 1. Not WebSocket at all, and HTTP.
await rawTcp(Buffer.from([0xff, 0x00, 0x13, 0x37, 0x0d, 0x0a, 0x0d, 0x0a]));
await rawTcp("GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n\r\n");  // no key
await rawTcp("GARBAGE\r\n\r\n" + "x".repeat(100000));
const page = await httpGet("/");
if (page.status !== 200 || !/text\/html/.test(page.type) || !page.body.includes("<canvas")) fail(`GET / gave ${page.status} ${page.type}`);
const missing = await httpGet("/no/such/file");
if (missing.status !== 404) fail(`GET /no/such/file gave ${missing.status}`);
ok("raw TCP garbage survived; GET / is the page, other paths 404");

// 2. Handshakes: no subprotocol, a foreign one → refused; each one of ours alone → accepted.
for (const protos of [[], ["mqtt"]]) {
  const c = client(protos);
  await until(`the refusal of subprotocols [${protos}]`, () => c.closed, 20);
  if (c.info) fail(`a client offering [${protos}] got serverInfo`);
}
for (const p of ["foxglove.sdk.v1", "foxglove.websocket.v1"]) {
  const c = client([p]);
  await until(`serverInfo over ${p}`, () => c.info, 20);
  if (c.ws.protocol !== p) fail(`offered ${p}, selected '${c.ws.protocol}'`);
  c.ws.close();
}
ok("handshakes without our subprotocol are refused; each of ours alone is accepted");

// 3. Garbage frames and wrong ops: each answered with a status, the connection kept.
const bad = client();
await until("serverInfo", () => bad.info && bad.channels.size > 0, 20);
const garbage = [
  "{{{",
  "[]",
  JSON.stringify({ op: "explode" }),
  JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 999999 }] }),
  JSON.stringify({ op: "subscribe", subscriptions: [{ id: "x", channelId: 1 }] }),
  JSON.stringify({ op: "unsubscribe", subscriptionIds: [424242] }),
  JSON.stringify({ op: "advertise", channels: [{ id: 1, topic: "/not_allowed", encoding: "cdr", schemaName: "std_msgs/msg/String" }] }),
  JSON.stringify({ op: "advertise", channels: [{ id: 2, topic: "/goal_pose", encoding: "json", schemaName: "geometry_msgs/msg/PoseStamped" }] }),
  // Node names that are no node: not a valid name, and one the graph does not have.
  JSON.stringify({ op: "getParameters", parameterNames: ["/{.x"], id: "bad1" }),
  JSON.stringify({ op: "getParameters", parameterNames: ["/no_such_node.x", "noslash"], id: "bad2" }),
  "\u0000".repeat(10),
];
for (const g of garbage) bad.ws.send(g);
bad.ws.send(Buffer.from([0x09, 1, 2, 3]));         // unknown binary opcode
bad.ws.send(Buffer.from([0x01, 1]));               // short client message data
bad.ws.send(Buffer.from([0x01, 7, 0, 0, 0, 1, 2])); // data on a channel never advertised
bad.ws.send(Buffer.from([0x02, 1, 0, 0, 0, 1, 0, 0, 0, 0xff, 0, 0, 0])); // encoding length past the end
const want = garbage.length + 4;  // one status for each (the getParameters: one each, beside their reply)
await until(`${want} status replies`, () => bad.statuses.length >= want, 20);
if (bad.closed) fail("the server closed a client for sending garbage");
await until("the replies to getParameters of nodes that are none", () => ["bad1", "bad2"].every((id) => bad.parameterReplies.some((p) => p.id === id)), 20);
for (const r of bad.parameterReplies) if (r.parameters.length) fail(`getParameters ${r.id} of no node gave values: ${JSON.stringify(r)}`);
bad.subscribe("/tf", 5);
await until("/tf on the client that sent garbage", () => bad.count("/tf") > 0, 20);
ok(`garbage and wrong ops: ${bad.statuses.length} status replies, e.g. "${bad.statuses[3].message}"; the connection still works`);
bad.ws.close();

// 4. 50 connect / disconnect cycles: clean closes, abrupt ones, some mid-subscription.
for (let i = 0; i < 50; ++i) {
  const c = client();
  if (i % 3 === 0) {
    await until(`cycle ${i} open`, () => c.open, 20);
    c.ws.terminate();  // no close handshake
    continue;
  }
  await until(`cycle ${i} serverInfo`, () => c.info && c.channels.has("/tf"), 20);
  if (i % 3 === 1) c.subscribe("/camera/camera/depth/image_rect_raw", 1);
  c.ws.close();
}
ok("50 connect/disconnect cycles");

// 5. A client that stops reading while the depth image (640×480×2 at the camera rate) streams to it.
const slow = client();
await until("the slow client's channels", () => slow.info && slow.channels.has("/camera/camera/depth/image_rect_raw"), 20);
slow.subscribe("/camera/camera/depth/image_rect_raw", 1);
slow.subscribe("/costmap", 2);
await until("a first image", () => slow.count("/camera/camera/depth/image_rect_raw") > 0, 30);
slow.ws._socket.pause();  // the kernel buffers fill, then the server's queue
const tfBefore = healthy.count("/tf");
const rssStuck = [];
const stuckUntil = Date.now() + 20000;
while (Date.now() < stuckUntil) {
  await new Promise((r) => setTimeout(r, 500));
  rssStuck.push(rssMb());
  if (!alive()) fail("the server died with a client that does not read");
}
const tfDuring = healthy.count("/tf") - tfBefore;
const peak = Math.max(...rssStuck);
console.log(`server RSS while the client did not read (20 s): ${rssStuck[0].toFixed(1)} → peak ${peak.toFixed(1)} MB; healthy /tf messages meanwhile: ${tfDuring}`);
if (tfDuring < 20) fail(`the healthy client got only ${tfDuring} /tf messages in 20 s while another did not read`);
// Bounded: the send_buffer_limit (10 MB) plus what is in flight, far below what 20 s of images would be (60 MB+).
if (peak - rss0 > 120) fail(`server RSS grew by ${(peak - rss0).toFixed(1)} MB with a client that does not read`);
slow.ws._socket.resume();
slow.ws.terminate();
ok("a client that does not read costs bounded memory and does not hold up the others");

// 6. Still serving: a fresh client gets serverInfo, channels and messages.
const fresh = client();
await until("a fresh client's /tf", () => fresh.channels.has("/tf"), 20);
fresh.subscribe("/tf", 1);
await until("a fresh client's /tf messages", () => fresh.count("/tf") > 0, 20);
fresh.ws.close();
healthy.ws.close();
console.log(`server RSS at the end: ${rssMb().toFixed(1)} MB`);
ok("the server still serves a fresh client");
process.exit(0);
