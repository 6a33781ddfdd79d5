/**
 * Mutations of scene files for fuzzing: what broken disks, bad tools and hostile senders produce. Deterministic for
 * a given random source, so a failing case can be reproduced from its seed.
 */
export type Random = () => number;

export function mulberry32(seed: number): Random {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const pick = <T>(r: Random, list: readonly T[]): T => list[Math.floor(r() * list.length)]!;
const NUMBER = /"(-?\d[\d.eE+-]*)"/g;
const ATTRIBUTE = / [A-Za-z]+="[^"]*"/g;
const STRANGE_NUMBERS = [
  '1e308', '-1e308', '1e-320', '1e400', '-1e999', 'NaN', 'Infinity', '-0', '0x1F', '1_0', '', ' 1', '9007199254740993', '.5', '5.', '+3',
  // At and just beyond the model's bounds: values of 1e15, frames of 1,048,574, cycles and periods of 2.1e-9.
  '1e15', '-1.0000000000000002e15', '1e16', '1048574', '1048575', '-1048575.5', '2.097148e-9', '2e-9', '5e-324',
];
const STRANGE_TEXT = [
  '&', '<', '&lol;', '&#0;', '&#x110000;', ']]>', '\u0000', '\uFFFE', '<!DOCTYPE x>', '<?pi?>', '<!-- -->', '<![CDATA[x]]>',
  '&#1;', '&#xD800;', '&#xFFFE;', '\uD800', '\uDC00', '\u0085', '😀',
];

/** Attributes whose values are names the format knows: version 4 and later's among them. */
const NAMED = / (RotationMode|Easing|Interpolation|Before|After|Handle|Type|Extrapolation|Channel)="[^"]*"/g;
const NAMES = [
  'XYZ', 'ZYX', 'QUATERNION', 'quaternion', 'EASE_IN', 'EASE_IN_OUT', 'AUTO', 'BOUNCE', 'ELASTIC', 'BACK', 'CONSTANT', 'LINEAR', 'BEZIER',
  'REPEAT', 'REPEAT_OFFSET', 'MIRROR', 'NONE', 'ALIGNED', 'VECTOR', 'AUTO_CLAMPED', 'Cube', 'Camera', 'SpotLight', 'Locator', 'LENS',
  'QUATERNION_W', 'COLOR_R', 'INTENSITY', 'SPOT_SIZE', 'TRANSLATE_X', '', 'Nothing',
];

export const MUTATIONS: Record<string, (text: string, r: Random) => string> = {
  flipBytes(text, r) {
    const chars = text.split('');
    const count = 1 + Math.floor(r() * 4);
    for (let i = 0; i < count; i++) chars[Math.floor(r() * chars.length)] = String.fromCharCode(Math.floor(r() * 128));
    return chars.join('');
  },
  truncate(text, r) {
    return text.slice(0, Math.floor(r() * text.length));
  },
  duplicateLine(text, r) {
    const lines = text.split('\n');
    const i = Math.floor(r() * lines.length);
    lines.splice(i, 0, lines[i]!);
    return lines.join('\n');
  },
  removeLine(text, r) {
    const lines = text.split('\n');
    lines.splice(Math.floor(r() * lines.length), 1);
    return lines.join('\n');
  },
  removeAttribute(text, r) {
    const matches = [...text.matchAll(ATTRIBUTE)];
    if (matches.length === 0) return text;
    const m = pick(r, matches);
    return text.slice(0, m.index) + text.slice(m.index! + m[0].length);
  },
  duplicateAttribute(text, r) {
    const matches = [...text.matchAll(ATTRIBUTE)];
    if (matches.length === 0) return text;
    const m = pick(r, matches);
    return text.slice(0, m.index! + m[0].length) + m[0] + text.slice(m.index! + m[0].length);
  },
  swapNumbers(text, r) {
    const matches = [...text.matchAll(NUMBER)];
    if (matches.length < 2) return text;
    const [a, b] = [pick(r, matches), pick(r, matches)].sort((x, y) => x.index! - y.index!);
    if (a!.index === b!.index) return text;
    return (
      text.slice(0, a!.index) + b![0] + text.slice(a!.index! + a![0].length, b!.index) + a![0] + text.slice(b!.index! + b![0].length)
    );
  },
  strangeNumber(text, r) {
    const matches = [...text.matchAll(NUMBER)];
    if (matches.length === 0) return text;
    const m = pick(r, matches);
    return `${text.slice(0, m.index)}"${pick(r, STRANGE_NUMBERS)}"${text.slice(m.index! + m[0].length)}`;
  },
  strangeText(text, r) {
    const at = Math.floor(r() * text.length);
    return text.slice(0, at) + pick(r, STRANGE_TEXT) + text.slice(at);
  },
  deepNesting(text, r) {
    const depth = 1000 + Math.floor(r() * 20000);
    const tag = pick(r, ['Object', 'KeyframeIndex', 'a', 'Channel']);
    const at = text.indexOf('<ObjectIndex>');
    const inner = `<${tag}>`.repeat(depth) + `</${tag}>`.repeat(r() < 0.5 ? depth : Math.floor(depth / 2));
    return at < 0 ? inner + text : text.slice(0, at + 13) + inner + text.slice(at + 13);
  },
  /** A value of the names the format knows (rotation modes, easings, cycles, handles, kinds) swapped for another, or for none. */
  swapName(text, r) {
    const matches = [...text.matchAll(NAMED)];
    if (matches.length === 0) return text;
    const m = pick(r, matches);
    return `${text.slice(0, m.index)} ${m[1]}="${pick(r, NAMES)}"${text.slice(m.index! + m[0].length)}`;
  },
  /** An object given a parent: another object, itself, one that is not there, or one that closes a loop. */
  addParent(text, r) {
    const objects = [...text.matchAll(/<Object ([^>]*?)Id="(\d+)"/g)];
    if (objects.length === 0) return text;
    const m = pick(r, objects);
    const parent = r() < 0.8 ? pick(r, objects)[2] : pick(r, ['0', '999999', '9007199254740991', 'x']);
    const at = m.index! + m[0].length;
    return `${text.slice(0, at)} Parent="${parent}"${text.slice(at)}`;
  },
  /** A parent inverse of strange numbers, or of too few or too many, after an object's pivot. */
  addParentInverse(text, r) {
    const pivots = [...text.matchAll(/<\/Pivot>/g)];
    if (pivots.length === 0) return text;
    const m = pick(r, pivots);
    const count = pick(r, [16, 16, 16, 15, 17, 0]);
    const numbers = Array.from({ length: count }, (_, i) => (r() < 0.2 ? pick(r, STRANGE_NUMBERS) : i % 5 === 0 ? '1' : i % 4 === 3 ? '0' : String(r() * 4 - 2)));
    const at = m.index! + m[0].length;
    return `${text.slice(0, at)}<ParentInverse m="${numbers.join(' ')}"/>${text.slice(at)}`;
  },
  manyObjects(text, r) {
    const match = /<Object [\s\S]*?<\/Object>\n/.exec(text);
    if (!match) return text;
    return text.replace(match[0], match[0].repeat(2 + Math.floor(r() * 50)));
  },
};

/** One to three mutations in a row. */
export function mutate(text: string, r: Random): { text: string; applied: string[] } {
  const names = Object.keys(MUTATIONS);
  const applied: string[] = [];
  const count = 1 + Math.floor(r() * 3);
  for (let i = 0; i < count; i++) {
    const name = pick(r, names);
    text = MUTATIONS[name]!(text, r);
    applied.push(name);
  }
  return { text, applied };
}

const utf8 = (text: string) => new TextEncoder().encode(text);

/** What becomes of a file's bytes on the way: other encodings, marks and declarations, bytes that are no text. */
export const BYTE_MUTATIONS: Record<string, (bytes: Uint8Array, r: Random) => Uint8Array> = {
  invalidByte(bytes, r) {
    const at = Math.floor(r() * bytes.length);
    const bad = pick(r, [[0xff], [0xc3, 0x28], [0xe2, 0x82], [0xed, 0xa0, 0x80], [0xc0, 0xaf], [0xf4, 0x90, 0x80, 0x80]]);
    return Uint8Array.from([...bytes.subarray(0, at), ...bad, ...bytes.subarray(at)]);
  },
  utf8Bom(bytes) {
    return Uint8Array.from([0xef, 0xbb, 0xbf, ...bytes]);
  },
  utf16(bytes, r) {
    // Mostly declared as what it is; now and then still declaring UTF-8.
    const decoded = new TextDecoder().decode(bytes);
    const text = r() < 0.8 ? decoded.replace('encoding="UTF-8"', 'encoding="UTF-16"') : decoded;
    const little = r() < 0.5;
    const out = new Uint8Array(2 + text.length * 2);
    const view = new DataView(out.buffer);
    view.setUint16(0, 0xfeff, little);
    for (let i = 0; i < text.length; i++) view.setUint16(2 + i * 2, text.charCodeAt(i), little);
    return r() < 0.2 ? out.subarray(0, out.length - 1) : out;
  },
  declareEncoding(bytes, r) {
    const text = new TextDecoder().decode(bytes);
    const encoding = pick(r, ['ISO-8859-1', 'latin1', 'US-ASCII', 'UTF-16', 'windows-1252', 'EBCDIC', 'utf8', '']);
    return utf8(text.replace(/encoding="[^"]*"/, `encoding="${encoding}"`));
  },
};

/** Mostly the bytes as they are; now and then one byte mutation. */
export function mutateBytes(bytes: Uint8Array, r: Random): { bytes: Uint8Array; applied: string[] } {
  if (r() < 0.7) return { bytes, applied: [] };
  const name = pick(r, Object.keys(BYTE_MUTATIONS));
  return { bytes: BYTE_MUTATIONS[name]!(bytes, r), applied: [name] };
}
