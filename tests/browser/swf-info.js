// Reads what a SWF file exports for attachMovie (ExportAssets tags), so a test
// that needs IkProbe to attach segments can say why it can't instead of failing
// on a missing library symbol.
import fs from "node:fs";
import path from "node:path";
import zlib from "node:zlib";

export const SWF_DIR = path.resolve(process.env.SWF_DIR || "swf");

export function swfPath(name) {
  return path.join(SWF_DIR, `${name}.swf`);
}

function uncompressed(file) {
  const data = fs.readFileSync(file);
  const signature = data.subarray(0, 3).toString("latin1");
  if (signature === "FWS") return data;
  if (signature === "CWS") return Buffer.concat([data.subarray(0, 8), zlib.inflateSync(data.subarray(8))]);
  throw new Error(`${file}: not an uncompressed or zlib SWF (starts with ${JSON.stringify(signature)})`);
}

function* tags(data) {
  const rectBits = data[8] >> 3;
  let at = 8 + Math.ceil((5 + 4 * rectBits) / 8) + 4;
  while (at + 2 <= data.length) {
    const header = data.readUInt16LE(at);
    at += 2;
    let length = header & 0x3f;
    if (length === 0x3f) {
      length = data.readUInt32LE(at);
      at += 4;
    }
    const code = header >> 6;
    yield { code, body: data.subarray(at, at + length) };
    at += length;
    if (code === 0) return;
  }
}

const EXPORT_ASSETS = 56;

export function exportedNames(file) {
  const names = [];
  for (const { code, body } of tags(uncompressed(file))) {
    if (code !== EXPORT_ASSETS) continue;
    let at = 2;
    for (let i = 0; i < body.readUInt16LE(0); i++) {
      const end = body.indexOf(0, at + 2);
      names.push(body.subarray(at + 2, end).toString("utf8"));
      at = end + 1;
    }
  }
  return names;
}
