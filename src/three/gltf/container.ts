/** The two ways a glTF document is stored: binary (.glb) and JSON with the buffer inside as a data URI (.gltf). */

const GLB_MAGIC = 0x46546c67; // "glTF"
const JSON_CHUNK = 0x4e4f534a; // "JSON"
const BIN_CHUNK = 0x004e4942; // "BIN\0"

/** A .glb: a 12-byte header, the JSON chunk padded with spaces, the binary chunk padded with zeros. */
export function encodeGlb(json: object, buffer: Uint8Array): Uint8Array {
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = align4(text.length);
  const binLength = align4(buffer.length);
  const total = 12 + 8 + jsonLength + (buffer.length > 0 ? 8 + binLength : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, JSON_CHUNK, true);
  out.set(text, 20);
  out.fill(0x20, 20 + text.length, 20 + jsonLength);
  if (buffer.length > 0) {
    const at = 20 + jsonLength;
    view.setUint32(at, binLength, true);
    view.setUint32(at + 4, BIN_CHUNK, true);
    out.set(buffer, at + 8);
  }
  return out;
}

/** A .gltf: the document as JSON, its one buffer embedded as a base64 data URI. */
export function encodeGltfJson(json: { buffers?: { byteLength: number; uri?: string }[] }, buffer: Uint8Array): Uint8Array {
  if (json.buffers?.[0]) json.buffers[0].uri = `data:application/octet-stream;base64,${base64(buffer)}`;
  return new TextEncoder().encode(JSON.stringify(json));
}

function base64(bytes: Uint8Array): string {
  // btoa takes a binary string; build it in slices so no argument list grows past what an engine allows.
  const parts: string[] = [];
  for (let i = 0; i < bytes.length; i += 0x8000) parts.push(String.fromCharCode(...bytes.subarray(i, i + 0x8000)));
  return btoa(parts.join(''));
}

function align4(n: number): number {
  return (n + 3) & ~3;
}
