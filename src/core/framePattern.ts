/**
 * A frame's file name from a name pattern, the same for the editor's Export frames and the command line, so that a
 * pattern names the same files wherever it is used.
 *
 * The frame number goes where the pattern's first run of '#' is, padded with zeros to one digit per '#', the sign in
 * front of the digits (Blender's `%.*d`: frame -12 in "####" is "-0012"). Without a '#', the first printf `%d` or
 * `%0Nd` takes it as C's printf writes it: N is the whole width, the sign included (frame -12 in "%04d" is "-012").
 * Either way different frames get different names: the digits are those of the frame's magnitude, never cut to the
 * width, and a negative frame alone has the sign.
 */

const HASH_RUN = /#+/;
/** printf's decimal conversion with zero padding; the width has at most two digits, so a pattern cannot ask for a huge name. */
const PRINTF = /%(?:0(\d{1,2}))?d/;

/** The file name of `frame` (a whole number) after `pattern`, or null when the pattern has no place for the number. */
export function framePatternName(pattern: string, frame: number): string | null {
  if (!Number.isSafeInteger(frame)) throw new RangeError(`frame ${frame} is not a whole number`);
  const sign = frame < 0 ? '-' : '';
  const digits = String(Math.abs(frame));
  const hashes = HASH_RUN.exec(pattern);
  if (hashes) return replaceMatch(pattern, hashes, sign + digits.padStart(hashes[0].length, '0'));
  const printf = PRINTF.exec(pattern);
  if (printf) return replaceMatch(pattern, printf, sign + digits.padStart(Number(printf[1] ?? 0) - sign.length, '0'));
  return null;
}

function replaceMatch(text: string, match: RegExpExecArray, replacement: string): string {
  return text.slice(0, match.index) + replacement + text.slice(match.index + match[0].length);
}
