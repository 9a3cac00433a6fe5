// An .mcap file opened for @mcap/core's indexed reader (with @mcap/support's
// zstd and lz4): what the bag checks share.
//   const { reader, close } = await openMcap(file);
import fs from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";

let handlers;
export async function openMcap(file) {
  handlers ??= await loadDecompressHandlers();
  const handle = await fs.open(file, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buf = new Uint8Array(Number(length));
      await handle.read(buf, 0, Number(length), Number(offset));
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers: handlers });
  return { reader, close: () => handle.close() };
}
