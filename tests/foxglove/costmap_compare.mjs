// The last /costmap of two bags, compared cell by cell: the lethal cells
// (100) of A (the reference) and of B must agree (Jaccard index ≥ --min,
// default 0.9), and A must have some. Reads with @mcap/core and decodes
// with @foxglove/rosmsg2-serialization from each bag's schema.
//   node costmap_compare.mjs A.mcap B.mcap [--min 0.9]
import { openMcap } from "./mcap_file.mjs";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

const [a, b] = process.argv.slice(2);
const min = Number(process.argv.includes("--min") ? process.argv[process.argv.indexOf("--min") + 1] : 0.9);

async function lastCostmap(file) {
  const { reader, close } = await openMcap(file);
  let last = null, count = 0;
  for await (const m of reader.readMessages({ topics: ["/costmap"] })) {
    const ch = reader.channelsById.get(m.channelId);
    const schema = reader.schemasById.get(ch.schemaId);
    last = new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })).readMessage(m.data);
    ++count;
  }
  await close();
  if (!last) throw new Error(`${file}: no /costmap message`);
  const lethal = new Set();
  last.data.forEach((v, i) => v === 100 && lethal.add(i));
  return { grid: last, lethal, count };
}

const A = await lastCostmap(a), B = await lastCostmap(b);
const gi = (g) => `${g.info.width}x${g.info.height} @ ${g.info.resolution.toFixed(3)} m, origin (${g.info.origin.position.x}, ${g.info.origin.position.y})`;
if (gi(A.grid) !== gi(B.grid)) {
  console.error(`FAIL: the grids differ: ${gi(A.grid)} vs ${gi(B.grid)}`);
  process.exit(1);
}
const both = [...A.lethal].filter((i) => B.lethal.has(i)).length;
const union = new Set([...A.lethal, ...B.lethal]).size;
const jaccard = union ? both / union : 1;
console.log(`costmaps ${gi(A.grid)}: reference ${A.lethal.size} lethal cells (${A.count} costmaps), replay ${B.lethal.size} (${B.count}); shared ${both}, Jaccard ${jaccard.toFixed(3)}`);
if (A.lethal.size < 20) {
  console.error(`FAIL: the reference has only ${A.lethal.size} lethal cells: nothing to compare`);
  process.exit(1);
}
if (jaccard < min) {
  console.error(`FAIL: the replay's lethal cells differ from the reference's (Jaccard ${jaccard.toFixed(3)} < ${min})`);
  process.exit(1);
}
console.log("PASS: costmap_compare: the replayed bag gives the reference's lethal cells");
