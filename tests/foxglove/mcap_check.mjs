// An independent reader of our bags: @mcap/core (with @mcap/support's zstd
// and lz4) reads the .mcap, checks rosbag2's ros2 profile, the schemas and
// channels, and decodes every message with @foxglove/rosmsg2-serialization
// from the bag's own schema texts.
//   node mcap_check.mjs FILE.mcap [--require-topics a,b] [--compression zstd|lz4|none]
import { openMcap } from "./mcap_file.mjs";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

const args = process.argv.slice(2);
const file = args[0];
const opt = (n) => (args.indexOf(n) >= 0 ? args[args.indexOf(n) + 1] : undefined);
const required = (opt("--require-topics") ?? "").split(",").filter(Boolean);
const compression = opt("--compression");
const fail = (why) => {
  console.error(`FAIL: ${why}`);
  process.exit(1);
};

const { reader, close } = await openMcap(file);
if (reader.header.profile !== "ros2") fail(`profile '${reader.header.profile}', not ros2`);
console.log(`ok: header profile ros2, library '${reader.header.library}'`);
const stats = reader.statistics;
if (!stats) fail("no Statistics record in the summary");
const used = new Set(reader.chunkIndexes.map((c) => c.compression || "none"));
if (compression && !(used.size === 1 && used.has(compression))) fail(`chunks compressed with [${[...used]}], expected ${compression}`);
console.log(`ok: ${reader.chunkIndexes.length} chunks (${[...used].join(", ")}), ${stats.messageCount} messages, ${reader.channelsById.size} channels, ${reader.schemasById.size} schemas`);

const readers = new Map();
for (const [id, ch] of reader.channelsById) {
  const schema = reader.schemasById.get(ch.schemaId);
  if (!schema) fail(`channel ${ch.topic}: no schema ${ch.schemaId}`);
  if (schema.encoding !== "ros2msg") fail(`schema ${schema.name}: encoding '${schema.encoding}'`);
  if (ch.messageEncoding !== "cdr") fail(`channel ${ch.topic}: message encoding '${ch.messageEncoding}'`);
  if (!ch.metadata.get("offered_qos_profiles")?.includes("reliability")) fail(`channel ${ch.topic}: no offered_qos_profiles`);
  try {
    readers.set(id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  } catch (e) {
    fail(`schema ${schema.name} of ${ch.topic}: ${e.message}`);
  }
}
const counts = new Map();
let last = 0n;
for await (const m of reader.readMessages()) {
  const ch = reader.channelsById.get(m.channelId);
  let decoded;
  try {
    decoded = readers.get(m.channelId).readMessage(m.data);
  } catch (e) {
    fail(`decoding a ${m.data.byteLength}-byte message on ${ch.topic}: ${e.message}`);
  }
  if (m.logTime < last) fail(`log times go back on ${ch.topic}`);
  last = m.logTime;
  if (ch.topic === "/costmap" && decoded.info.width * decoded.info.height !== decoded.data.length) fail("a /costmap's size");
  counts.set(ch.topic, (counts.get(ch.topic) ?? 0) + 1);
}
for (const [topic, n] of [...counts].sort()) console.log(`   ${topic}: ${n} decoded`);
const total = [...counts.values()].reduce((a, b) => a + b, 0);
if (BigInt(total) !== stats.messageCount) fail(`decoded ${total} messages, Statistics says ${stats.messageCount}`);
for (const t of required) if (!counts.get(t)) fail(`no message on ${t}`);
console.log(`PASS: mcap_check: every one of ${total} messages on ${counts.size} topics decoded from the bag's schemas`);
await close();
