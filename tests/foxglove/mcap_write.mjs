// A bag written by an implementation we did not write: @mcap/core's
// McapWriter (zstd chunks from @foxglove/wasm-zstd), messages encoded by
// @foxglove/rosmsg2-serialization from the standard ROS 2 .msg definitions
// written out here — 16-bit depth frames (PNG, read with pngjs) as
// sensor_msgs/Image, their sensor_msgs/CameraInfo, and /tf with the robot
// standing at POSE — in rosbag2's ros2 profile, for alphanav play.
//   node mcap_write.mjs OUT.mcap --frames DIR --k fx,fy,cx,cy [--scale S] [--pose x,y,yaw]
//                       [--rate HZ] [--seconds S] [--foreign]
// --foreign adds /foreign, of a type no IDL of ours has (foo_msgs/msg/Bar), and
// /untyped, a channel without a schema (the player must skip it, saying so).
import fs from "node:fs";
import path from "node:path";
import { McapWriter } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import zstd from "@foxglove/wasm-zstd";
import pngjs from "pngjs";

const args = process.argv.slice(2);
const out = args[0];
const opt = (n, d) => (args.indexOf(n) >= 0 ? args[args.indexOf(n) + 1] : d);
const nums = (s) => s.split(",").map(Number);
const framesDir = opt("--frames");
const [fx, fy, cx, cy] = nums(opt("--k", "382.6,382.6,319.0,246.3"));
const scale = Number(opt("--scale", "0.001"));  // [m] per raw unit of the PNGs
const [px, py, pyaw] = nums(opt("--pose", "0,0,0"));
const rate = Number(opt("--rate", "2"));
const seconds = Number(opt("--seconds", "10"));
const foreign = args.includes("--foreign");
if (!out || !framesDir) {
  console.error("usage: node mcap_write.mjs OUT.mcap --frames DIR --k fx,fy,cx,cy [--scale S] [--pose x,y,yaw]");
  process.exit(2);
}

const SEP = "=".repeat(80);
const HEADER = `${SEP}\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n${SEP}\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec`;
const SCHEMAS = {
  "sensor_msgs/msg/Image":
    `std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data\n${HEADER}`,
  "sensor_msgs/msg/CameraInfo":
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\nfloat64[9] r\n" +
    "float64[12] p\nuint32 binning_x\nuint32 binning_y\nsensor_msgs/RegionOfInterest roi\n" +
    `${HEADER}\n${SEP}\nMSG: sensor_msgs/RegionOfInterest\nuint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify`,
  "tf2_msgs/msg/TFMessage":
    `geometry_msgs/TransformStamped[] transforms\n${SEP}\nMSG: geometry_msgs/TransformStamped\nstd_msgs/Header header\n` +
    `string child_frame_id\ngeometry_msgs/Transform transform\n${HEADER}\n${SEP}\nMSG: geometry_msgs/Transform\n` +
    `geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n${SEP}\nMSG: geometry_msgs/Vector3\n` +
    `float64 x\nfloat64 y\nfloat64 z\n${SEP}\nMSG: geometry_msgs/Quaternion\nfloat64 x\nfloat64 y\nfloat64 z\nfloat64 w`,
};
// rosbag2's offered_qos_profiles: reliable, volatile (what realsense-ros and tf offer under rmw defaults).
const QOS =
  "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 2147483647\n    nsec: 4294967295\n" +
  "  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n  liveliness: 1\n  liveliness_lease_duration:\n" +
  "    sec: 2147483647\n    nsec: 4294967295\n  avoid_ros_namespace_conventions: false";

const frames = fs
  .readdirSync(framesDir)
  .filter((f) => f.endsWith(".png"))
  .sort()
  .map((f) => {
    const png = pngjs.PNG.sync.read(fs.readFileSync(path.join(framesDir, f)), { skipRescale: true });
    if (png.depth !== 16) throw new Error(`${f}: not a 16-bit PNG`);
    const mm = new Uint16Array(png.width * png.height);  // 16UC1 in mm, as realsense-ros publishes depth
    for (let i = 0; i < mm.length; ++i) mm[i] = Math.min(65535, Math.round(png.data[4 * i] * scale * 1000));
    return { name: f, width: png.width, height: png.height, bytes: new Uint8Array(mm.buffer) };
  });
if (frames.length === 0) throw new Error(`no PNG frames in ${framesDir}`);

await zstd.isLoaded;
const fd = fs.openSync(out, "w");
let position = 0n;
const writable = {
  position: () => position,
  write: async (buf) => {
    fs.writeSync(fd, buf);
    position += BigInt(buf.byteLength);
  },
};
const writer = new McapWriter({
  writable,
  chunkSize: 1024 * 1024,
  compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }),
});
await writer.start({ profile: "ros2", library: "mcap_write.mjs (@mcap/core)" });
const channels = {};
const writers = {};
for (const [topic, type] of [
  ["/camera/camera/depth/image_rect_raw", "sensor_msgs/msg/Image"],
  ["/camera/camera/depth/camera_info", "sensor_msgs/msg/CameraInfo"],
  ["/tf", "tf2_msgs/msg/TFMessage"],
]) {
  const schemaId = await writer.registerSchema({ name: type, encoding: "ros2msg", data: new TextEncoder().encode(SCHEMAS[type]) });
  channels[topic] = await writer.registerChannel({ topic, messageEncoding: "cdr", schemaId, metadata: new Map([["offered_qos_profiles", QOS]]) });
  writers[topic] = new MessageWriter(parse(SCHEMAS[type], { ros2: true }));
}

if (foreign) {
  const bar = await writer.registerSchema({ name: "foo_msgs/msg/Bar", encoding: "ros2msg", data: new TextEncoder().encode("int32 x") });
  channels["/foreign"] = await writer.registerChannel({ topic: "/foreign", messageEncoding: "cdr", schemaId: bar, metadata: new Map([["offered_qos_profiles", QOS]]) });
  channels["/untyped"] = await writer.registerChannel({ topic: "/untyped", messageEncoding: "cdr", schemaId: 0, metadata: new Map() });
}

const t0 = BigInt(Date.now()) * 1000000n;
let sequence = 0;
const put = async (topic, t, msg) =>
  writer.addMessage({ channelId: channels[topic], sequence: ++sequence, logTime: t, publishTime: t, data: writers[topic].writeMessage(msg) });
const n = Math.max(1, Math.round(seconds * rate));
for (let i = 0; i < n; ++i) {
  const t = t0 + BigInt(Math.round((i * 1e9) / rate));
  const stamp = { sec: Number(t / 1000000000n), nanosec: Number(t % 1000000000n) };
  const f = frames[i % frames.length];
  const header = { stamp, frame_id: "camera_depth_optical_frame" };
  const q = { x: 0, y: 0, z: Math.sin(pyaw / 2), w: Math.cos(pyaw / 2) };
  await put("/tf", t, {
    transforms: [
      { header: { stamp, frame_id: "map" }, child_frame_id: "odom", transform: { translation: { x: 0, y: 0, z: 0 }, rotation: { x: 0, y: 0, z: 0, w: 1 } } },
      { header: { stamp, frame_id: "odom" }, child_frame_id: "base_link", transform: { translation: { x: px, y: py, z: 0 }, rotation: q } },
    ],
  });
  await put("/camera/camera/depth/camera_info", t, {
    header, height: f.height, width: f.width, distortion_model: "plumb_bob", d: [0, 0, 0, 0, 0],
    k: [fx, 0, cx, 0, fy, cy, 0, 0, 1], r: [1, 0, 0, 0, 1, 0, 0, 0, 1], p: [fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0],
    binning_x: 0, binning_y: 0, roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
  });
  if (foreign) {
    const bytes = new Uint8Array([0, 1, 0, 0, i & 0xff, 0, 0, 0]);  // CDR of int32 x = i
    for (const topic of ["/foreign", "/untyped"])
      await writer.addMessage({ channelId: channels[topic], sequence: ++sequence, logTime: t, publishTime: t, data: bytes });
  }
  await put("/camera/camera/depth/image_rect_raw", t, {
    header, height: f.height, width: f.width, encoding: "16UC1", is_bigendian: 0, step: f.width * 2, data: f.bytes,
  });
}
await writer.end();
fs.closeSync(fd);
console.log(`ok: wrote ${out}: ${n} depth frames (${frames.map((f) => f.name).join(", ")}) with camera_info and /tf over ${seconds} s`);
