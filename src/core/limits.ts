/**
 * The bounds of the model's numbers and names, stated once. The commands, createChannel, the Scene and the file
 * reader all refuse what lies beyond them, so that every scene the editor can hold evaluates to finite numbers at
 * every frame of Blender's range and writes a file that reads back to the same scene.
 */

/** Blender's frame range (MAXFRAME): keys, the scene's frame range and the current frame lie within ±MAX_FRAME. */
export const MAX_FRAME = 1_048_574;

/**
 * The largest magnitude of a value: a key's value, a tangent's offsets, an easing's Back, Amplitude and Period,
 * and an object's static translation, rotation, scale and pivot. Far beyond any animation (a billion metres is
 * 1e9), and small enough that the Bezier coefficients (sums of a few values, times 3) and the extrapolation over
 * Blender's frame range stay many orders of magnitude short of overflowing a double.
 */
export const MAX_VALUE = 1e15;

/**
 * The shortest time that may repeat: the span of a channel's keys when it has cycles, and an ELASTIC period other
 * than 0. Blender's frame range then holds at most MAX_VALUE repetitions, so that counting them (REPEAT_OFFSET adds
 * a rise per cycle) and ELASTIC's sine stay finite. Also the shortest handle (in time) that extrapolates a curve:
 * a shorter one counts as vertical, as Blender counts a handle of no length, since its slope could overflow.
 */
export const MIN_SPAN = (2 * MAX_FRAME) / MAX_VALUE;

/** The longest name of an object, in UTF-16 units (Blender's names hold 63 bytes). */
export const MAX_NAME_LENGTH = 256;


/** Why a frame cannot be a key's or the scene's, or null when it can. */
export function frameProblem(what: string, frame: number): string | null {
  if (!Number.isFinite(frame)) return `${what} ${frame} is not a finite number`;
  if (Math.abs(frame) > MAX_FRAME) return `${what} ${frame} lies beyond Blender's frame range ±${MAX_FRAME}`;
  return null;
}

/** Why a number cannot be a value (see MAX_VALUE), or null when it can. */
export function valueProblem(what: string, value: number): string | null {
  if (!Number.isFinite(value)) return `${what} ${value} is not a finite number`;
  if (Math.abs(value) > MAX_VALUE) return `${what} ${value} lies beyond ±${MAX_VALUE.toExponential()}, the largest value`;
  return null;
}

/**
 * Characters an XML 1.0 file cannot carry, even as a character reference: control characters other than tab, line
 * feed and carriage return, U+FFFE and U+FFFF, and halves of a surrogate pair without the other half.
 */
// eslint-disable-next-line no-control-regex
const UNWRITABLE = /[\u0000-\u0008\u000b\u000c\u000e-\u001f\ufffe\uffff]|\p{Cs}/u;

/** Why a text cannot be an object's name, or null when it can. */
export function nameProblem(name: string): string | null {
  if (name.length > MAX_NAME_LENGTH) return `a name may have at most ${MAX_NAME_LENGTH} characters, not ${name.length}`;
  const match = UNWRITABLE.exec(name);
  if (match !== null) {
    const code = match[0].charCodeAt(0).toString(16).toUpperCase().padStart(4, '0');
    return `a name may not contain the character U+${code} (a file cannot hold it)`;
  }
  return null;
}
