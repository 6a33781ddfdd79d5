import { SceneFileError } from './SceneFileError.js';

/**
 * The bytes of a scene file as text: the encoding found as XML 1.0 says (a byte order mark, or else the XML
 * declaration, or else UTF-8), then decoded in pieces, so that no string of the whole file is needed. Bytes that are
 * not valid in that encoding are refused with their line, never replaced; an encoding this program does not decode
 * is refused by its name.
 */

/** The encodings read, by what they are called: the names XML files declare (IANA's, any case) and their aliases. */
const ENCODING_NAMES: Record<string, Encoding> = {
  'utf-8': 'UTF-8',
  utf8: 'UTF-8',
  'utf-16': 'UTF-16',
  'utf-16le': 'UTF-16',
  'utf-16be': 'UTF-16',
  'iso-8859-1': 'ISO-8859-1',
  iso_8859_1: 'ISO-8859-1',
  'iso_8859-1': 'ISO-8859-1',
  latin1: 'ISO-8859-1',
  l1: 'ISO-8859-1',
  'us-ascii': 'US-ASCII',
  ascii: 'US-ASCII',
};

type Encoding = 'UTF-8' | 'UTF-16' | 'ISO-8859-1' | 'US-ASCII';

/** How the bytes are decoded: UTF-16 in one of its byte orders, and where the text starts (after a byte order mark). */
interface Decoding {
  readonly encoding: 'UTF-8' | 'UTF-16LE' | 'UTF-16BE' | 'ISO-8859-1' | 'US-ASCII';
  readonly start: number;
}

/** Bytes decoded at a time. */
const PIECE_BYTES = 1 << 20;

/**
 * Decodes `bytes` piece by piece, handing each piece of text to `take` with the count of bytes decoded so far.
 * Throws SceneFileError for an encoding it does not read or a byte that its encoding does not allow.
 */
export function decodeScene(bytes: Uint8Array, take: (text: string, bytesDone: number) => void): void {
  const decoding = findEncoding(bytes);
  const { encoding, start } = decoding;
  // Fatal: invalid bytes throw rather than turning into U+FFFD, which convert would then write back as if meant.
  // The BOM is skipped here, so a second one is text, as XML says.
  const unicode = encoding === 'UTF-8' || encoding === 'UTF-16LE' || encoding === 'UTF-16BE';
  const decoder = unicode ? new TextDecoder(encoding, { fatal: true, ignoreBOM: true }) : null;
  const decode = (at: number, end: number): string => {
    if (decoder === null) {
      if (encoding === 'US-ASCII') {
        const invalid = bytes.subarray(at, end).findIndex((b) => b >= 0x80);
        if (invalid >= 0) throw invalidByte(bytes, decoding, at + invalid, `byte 0x${bytes[at + invalid]!.toString(16).toUpperCase()} is not ASCII`);
      }
      return latin1(bytes, at, end);
    }
    try {
      // An empty piece at the end flushes what the decoder holds of a character begun before.
      return at < end ? decoder.decode(bytes.subarray(at, end), { stream: true }) : decoder.decode();
    } catch {
      // The decoder says only that something was wrong; find what and where, from the start (a character may begin
      // in an earlier piece).
      const [offset, what] = encoding === 'UTF-8' ? invalidUtf8(bytes, start) : invalidUtf16(bytes, start, encoding === 'UTF-16LE');
      throw invalidByte(bytes, decoding, offset, what);
    }
  };
  for (let at = start; at < bytes.length; at += PIECE_BYTES) {
    const end = Math.min(at + PIECE_BYTES, bytes.length);
    take(decode(at, end), end);
  }
  if (decoder !== null) take(decode(bytes.length, bytes.length), bytes.length);
}

/** The encoding of the bytes, from a byte order mark, the pattern of "<?", or the XML declaration. */
function findEncoding(bytes: Uint8Array): Decoding {
  const [b0, b1, b2] = [bytes[0], bytes[1], bytes[2]];
  let decoding: Decoding;
  if (b0 === 0xef && b1 === 0xbb && b2 === 0xbf) decoding = { encoding: 'UTF-8', start: 3 };
  else if (b0 === 0xff && b1 === 0xfe) decoding = { encoding: 'UTF-16LE', start: 2 };
  else if (b0 === 0xfe && b1 === 0xff) decoding = { encoding: 'UTF-16BE', start: 2 };
  else if (b0 === 0x3c && b1 === 0x00 && b2 === 0x3f) decoding = { encoding: 'UTF-16LE', start: 0 };
  else if (b0 === 0x00 && b1 === 0x3c && bytes[3] === 0x3f) decoding = { encoding: 'UTF-16BE', start: 0 };
  else decoding = { encoding: 'UTF-8', start: 0 };
  const declared = declaredEncoding(bytes, decoding);
  if (declared === null) return decoding;
  const encoding = ENCODING_NAMES[declared.toLowerCase()];
  if (encoding === undefined) {
    throw new SceneFileError(`the file is in the encoding "${declared}", which this program does not read: it reads UTF-8, UTF-16 and ISO-8859-1`, 1, 0, null);
  }
  const found = decoding.encoding.startsWith('UTF-16') ? 'UTF-16' : decoding.start > 0 ? 'UTF-8' : null;
  if (found === null) {
    if (encoding === 'UTF-16') throw new SceneFileError(`the file declares encoding="${declared}" but is not in UTF-16`, 1, 0, null);
    return { encoding, start: 0 };
  }
  if (encoding !== found) throw new SceneFileError(`the file is in ${found} (its first bytes say so) but declares encoding="${declared}"`, 1, 0, null);
  return decoding;
}

const DECLARATION = /^<\?xml\s[^>]*?\bencoding\s*=\s*(["'])([^"']*)\1/;

/** The encoding the XML declaration names, or null when there is none. */
function declaredEncoding(bytes: Uint8Array, { encoding, start }: Decoding): string | null {
  // The declaration is ASCII in every encoding read here; it comes first and is short.
  let head = '';
  if (encoding === 'UTF-16LE' || encoding === 'UTF-16BE') {
    const little = encoding === 'UTF-16LE';
    for (let at = start; at + 1 < bytes.length && head.length < 200; at += 2) {
      head += String.fromCharCode(little ? bytes[at]! | (bytes[at + 1]! << 8) : (bytes[at]! << 8) | bytes[at + 1]!);
    }
  } else {
    head = latin1(bytes, start, Math.min(bytes.length, start + 200));
  }
  return DECLARATION.exec(head)?.[2] ?? null;
}

/** Bytes as ISO-8859-1 text: each byte is the code point of its character (which TextDecoder's "latin1" is not). */
function latin1(bytes: Uint8Array, start: number, end: number): string {
  const parts: string[] = [];
  // In slices: fromCharCode takes its arguments on the stack.
  for (let at = start; at < end; at += 8192) parts.push(String.fromCharCode(...bytes.subarray(at, Math.min(at + 8192, end))));
  return parts.join('');
}

/** The first byte from `from` that is not valid UTF-8 (as the WHATWG decoder sees it), and what is wrong. */
function invalidUtf8(bytes: Uint8Array, from: number): [number, string] {
  const hex = (b: number) => `0x${b.toString(16).toUpperCase().padStart(2, '0')}`;
  for (let i = from; i < bytes.length; ) {
    const lead = bytes[i]!;
    if (lead < 0x80) {
      i++;
      continue;
    }
    let count: number;
    let low = 0x80;
    let high = 0xbf;
    if (lead >= 0xc2 && lead <= 0xdf) count = 1;
    else if (lead >= 0xe0 && lead <= 0xef) {
      count = 2;
      if (lead === 0xe0) low = 0xa0;
      if (lead === 0xed) high = 0x9f;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
      count = 3;
      if (lead === 0xf0) low = 0x90;
      if (lead === 0xf4) high = 0x8f;
    } else {
      return [i, `byte ${hex(lead)} cannot start a UTF-8 character`];
    }
    for (let k = 1; k <= count; k++) {
      const next = bytes[i + k];
      if (next === undefined) return [i, `the file ends inside the UTF-8 character that byte ${hex(lead)} starts`];
      if (next < (k === 1 ? low : 0x80) || next > (k === 1 ? high : 0xbf)) return [i + k, `byte ${hex(next)} cannot continue a UTF-8 character`];
    }
    i += count + 1;
  }
  return [bytes.length, 'the file ends inside a UTF-8 character'];
}

/** The first unit that is not valid UTF-16: half of a surrogate pair alone, or a last byte without its pair. */
function invalidUtf16(bytes: Uint8Array, from: number, littleEndian: boolean): [number, string] {
  const unit = (at: number) => (littleEndian ? bytes[at]! | (bytes[at + 1]! << 8) : (bytes[at]! << 8) | bytes[at + 1]!);
  let at = from;
  for (; at + 1 < bytes.length; at += 2) {
    const u = unit(at);
    if (u >= 0xdc00 && u <= 0xdfff) return [at, 'a UTF-16 low surrogate without its high one'];
    if (u >= 0xd800 && u <= 0xdbff) {
      const next = at + 3 < bytes.length ? unit(at + 2) : -1;
      if (next < 0xdc00 || next > 0xdfff) return [at, 'a UTF-16 high surrogate without its low one'];
      at += 2;
    }
  }
  return [at, 'the file ends in the middle of a UTF-16 unit'];
}

/** A SceneFileError at the line of byte `offset`, counting line ends as the parser does (LF, CRLF or CR). */
function invalidByte(bytes: Uint8Array, { encoding, start }: Decoding, offset: number, what: string): SceneFileError {
  const step = encoding === 'UTF-16LE' || encoding === 'UTF-16BE' ? 2 : 1;
  const unit = (at: number) =>
    step === 1 ? bytes[at] : encoding === 'UTF-16LE' ? bytes[at]! | (bytes[at + 1]! << 8) : (bytes[at]! << 8) | bytes[at + 1]!;
  let line = 1;
  let lineStart = start;
  for (let at = start; at < offset; at += step) {
    const code = unit(at);
    if (code === 0x0a || (code === 0x0d && unit(at + step) !== 0x0a)) {
      line++;
      lineStart = at + step;
    }
  }
  return new SceneFileError(`invalid ${step === 2 ? 'UTF-16' : encoding}: ${what}`, line, Math.floor((offset - lineStart) / step), null);
}
