import { framePatternName } from '../core/framePattern.js';
import { MAX_FRAME } from '../core/limits.js';
import { InputError } from './InputError.js';

/**
 * The frames of `--frames`, in every command, written as render-farm queues write them and read as fileseq's FrameSet
 * reads them (OpenCue writes the same forms, but staggers otherwise and refuses `10-1x2`). Parts separated by
 * commas, each a frame `5`, a range `1-100` (descending when the end comes first: `10-1`), or a range with a step:
 * `1-100x5` every fifth frame from the start, `1-100y5` the frames that `x5` leaves out, `1-100:5` staggered (`x5`,
 * then the new frames of `x4`, `x3`, `x2` and `x1`). Frames may be negative (`-10--1`); a step is counted from the
 * start towards the end, so it may be negative only in a descending range (`10-1x-2`). A frame listed again keeps
 * its first place. Whitespace anywhere is dropped, and so are empty parts (`1,,2`).
 *
 * Where a command takes them (eval), frames and steps may have decimals, fileseq's subframes: `0.5`, `1.5-4`
 * (1.5, 2.5, 3.5), `1-2x0.25` (1, 1.25, 1.5, 1.75, 2). As in fileseq, each frame is the start plus a whole number of
 * steps in exact decimal arithmetic, so `0-1x0.1` gives the numbers 0.1, 0.2, 0.3 as typed, never a sum's rounding
 * error such as 0.30000000000000004; and `y` and `:` take whole steps only (fileseq cannot fill or stagger by
 * subframes).
 *
 * Where the command differs from fileseq: a spec without frames is refused (fileseq gives the empty set; a command
 * on no frames is a mistake), so are fractions where a command takes whole frames (a render draws whole frames;
 * gofileseq refuses them too) and '#' or '@' (fileseq drops them, as padding marks of a file pattern), and every
 * frame lies within Blender's ±MAX_FRAME with at most MAX_DECIMALS decimals. Whole frames make a list of at most
 * 2 × MAX_FRAME + 1 = 2,097,149 frames (17 MB of numbers), the whole range once; frames with decimals could make
 * far more, so the command bounds them (maxFrames). Both are counted from the spec before a frame is made:
 * `1-999999999` and `0-10x0.0000001` are refused at once.
 */

/** The option every command reads a frame spec from, named in its messages. */
const OPTION = '--frames';

/** The most frames the parts of a spec may go through, repeats included: the whole range sixteen times over. */
const MAX_COUNTED = 16 * (2 * MAX_FRAME + 1);

/** Blender's whole frames, each once: the most a spec of whole frames can name. */
const WHOLE_FRAMES = 2 * MAX_FRAME + 1;

/**
 * The most decimals of a frame or step. A double tells apart frames 1e-9 apart across Blender's range (its spacing
 * at 1e6 is 1.2e-10), and a frame times 10^9 is still an exact integer, in which the frames are counted and made.
 */
const MAX_DECIMALS = 9;

/** A number as fileseq writes one: digits, with decimals after a point. */
const NUMBER = String.raw`-?\d+(?:\.\d+)?`;

/** One part: the start, then the end, the step's kind and the step, as far as they are given. */
const PART = new RegExp(`^(${NUMBER})(?:-(${NUMBER})(?:([xy:])(${NUMBER}))?)?$`);

/** A range written START:END or START:END:STEP. */
const COLONS = new RegExp(`^(${NUMBER}):(${NUMBER})(?::(${NUMBER}))?$`);

export interface FrameSpecOptions {
  /** Whether frames and steps may have decimals (fileseq's subframes); by default they are whole numbers. */
  readonly fractions?: boolean;
  /** Where fractions are refused, why: said with the refusal ("a render draws whole frames"). */
  readonly wholeFramesBecause?: string;
  /**
   * The most frames the spec may name (default: Blender's whole frames, each once). Frames with decimals are counted
   * with their repeats, before any is made.
   */
  readonly maxFrames?: number;
}

/**
 * One part, its numbers as integers of `unit` (10 to the power of its decimals), in which its frames are exact:
 * frame i of a range is `(start + direction · i · step) / unit`, the double nearest the decimal frame.
 */
interface Part {
  readonly quoted: string;
  readonly start: number;
  /** The distance from the start to the end; the frames run `direction` (1 or -1) from the start. */
  readonly span: number;
  readonly direction: 1 | -1;
  readonly kind: 'x' | 'y' | ':';
  /** Positive; at most a unit beyond the span (a longer step gives the start alone, as this one does). */
  readonly step: number;
  readonly unit: number;
}

/**
 * The frames of `spec` in order, each once, as doubles side by side: a list eval holds millions of, which the
 * garbage collector need not go through. Throws an InputError naming the option, the spec and the part it cannot
 * read, or the bound it passes.
 */
export function parseFrameSpec(spec: string, options: FrameSpecOptions = {}): Float64Array {
  const refuse = (why: string): never => {
    throw new InputError(`${OPTION} ${JSON.stringify(spec)}: ${why}`);
  };
  // A part written again names no new frame: it is read once.
  const texts = new Set(spec.replace(/\s+/g, '').split(',').filter((text) => text !== ''));
  const parts = [...texts].map((text) => readPart(text, options, refuse));
  if (parts.length === 0) refuse('it names no frames');
  const fractional = parts.some((part) => part.unit > 1);
  const maxFrames = options.maxFrames ?? WHOLE_FRAMES;
  // Whole frames are told apart in a table as they are made, so their repeats are bounded only so that a short spec
  // cannot take minutes; frames with decimals are kept with their repeats until they are told apart, so their
  // repeats are bounded as the list they make.
  const limit = fractional ? Math.min(maxFrames, MAX_COUNTED) : MAX_COUNTED;
  let counted = 0;
  for (const part of parts) {
    const count = framesOfPart(part, limit - counted);
    if (count > limit) {
      // A stagger is counted only as far as the bound: it goes through more.
      refuse(part.kind === ':' ? `${part.quoted} goes through more than ${limit} frames, repeats included` : `${part.quoted} names ${count} frames, ${limit} at most`);
    }
    counted += count;
    if (counted > limit) refuse(`its parts go through more than ${limit} frames, repeats included: name each frame fewer times`);
  }
  const frames = fractional ? fractionalFrames(parts, counted) : wholeFrames(parts, counted);
  if (frames.length === 0) refuse('it names no frames');
  if (frames.length > maxFrames) refuse(`it names ${frames.length} frames, more than ${maxFrames}`);
  return frames;
}

/** Reads one part of a spec, refusing what it cannot read or what lies beyond the bounds. */
function readPart(text: string, options: FrameSpecOptions, refuse: (why: string) => never): Part {
  const quoted = JSON.stringify(text);
  const match = PART.exec(text);
  if (!match) {
    const forms = options.fractions
      ? 'a frame (5, 0.5), a range (1-10) or a range with a step (1-10x2, 1-2x0.25, 1-10y2, 1-10:2)'
      : 'a frame (5), a range (1-10) or a range with a step (1-10x2, 1-10y2, 1-10:2)';
    // START:END:STEP, as frame ranges are written elsewhere (Python's slices, ffmpeg), is said in this grammar.
    const colons = COLONS.exec(text);
    const written = colons ? `: ${colons[3] === undefined ? 'START:END' : 'START:END:STEP'} is written ${colons[1]}-${colons[2]}${colons[3] === undefined ? '' : `x${colons[3]}`}` : '';
    refuse(`${quoted} is not ${forms}${written}`);
  }
  const [, startText = '', endText = startText, kind = 'x', stepText = '1'] = match;
  const numbers = [startText, endText, stepText];
  // "1.50" has the decimals of "1.5", and "2.0" none: a frame is its value, as fileseq reads it.
  const decimals = Math.max(...numbers.map((n) => (/\.(\d*?)0*$/.exec(n)?.[1] ?? '').length));
  if (decimals > 0 && !options.fractions) refuse(`${quoted} has a fraction: ${options.wholeFramesBecause ?? 'frames and steps are whole numbers here'}`);
  if (decimals > MAX_DECIMALS) refuse(`${quoted} has more than ${MAX_DECIMALS} decimals, finer than frames are told apart`);
  for (const frame of [startText, endText]) {
    if (Math.abs(Number(frame)) > MAX_FRAME) refuse(`frame ${frame} in ${quoted} lies beyond Blender's frame range ±${MAX_FRAME}`);
  }
  const unit = 10 ** decimals;
  const start = scaled(startText, decimals);
  const end = scaled(endText, decimals);
  const given = Number(stepText);
  if (given === 0) refuse(`${quoted}: the step may not be 0`);
  if (given < 0 && end > start) refuse(`${quoted}: a negative step needs a descending range (10-1x-2)`);
  if (kind !== 'x' && !Number.isInteger(given)) refuse(`${quoted}: ${kind === 'y' ? 'a fill (y)' : 'a stagger (:)'} steps by whole frames`);
  const span = Math.abs(end - start);
  // A step beyond the range gives the start alone, as does one unit more than the range: so `1-10x99999999999` is
  // counted in safe integers. A stagger beyond the range adds only the start again after the first, so it starts
  // at the range's length: `1-10:99999999999` does not count down from there.
  const beyond = span + unit;
  let step = Math.abs(given) > 2 * MAX_FRAME ? beyond : Math.min(Math.abs(scaled(stepText, decimals)), beyond);
  if (kind === ':') step = unit * Math.min(step / unit, Math.max(1, Math.floor(span / unit)));
  return { quoted, start, span, direction: end >= start ? 1 : -1, kind: kind as Part['kind'], step, unit };
}

/** A number of at most `decimals` decimals times 10^decimals, exactly: the integer its digits make. */
function scaled(text: string, decimals: number): number {
  const [whole = '', fraction = ''] = text.split('.');
  // Adding 0 turns "-0" into 0.
  return Number(whole + fraction.padEnd(decimals, '0').slice(0, decimals)) + 0;
}

/** How many multiples of `step` from 0 reach `span` or less, 0 included: the frames of a range by that step. */
function stepsIn(span: number, step: number): number {
  return (span - (span % step)) / step + 1;
}

/** The frames a part goes through, repeats included; once past `cap` it stops counting and gives what it has. */
function framesOfPart(part: Part, cap: number): number {
  const { span, step, unit } = part;
  if (part.kind === 'x') return stepsIn(span, step);
  if (part.kind === 'y') return stepsIn(span, unit) - stepsIn(span, step);
  let count = 0;
  for (let stagger = step / unit; stagger >= 1 && count <= cap; stagger--) count += stepsIn(span, stagger * unit);
  return count;
}

/** Visits the frames of one part in fileseq's order, repeats included. */
function forEachFrame(part: Part, visit: (frame: number) => void): void {
  const { start, span, direction, step, unit } = part;
  const at = (offset: number) => (start + direction * offset) / unit;
  if (part.kind === 'x') {
    for (let offset = 0; offset <= span; offset += step) visit(at(offset));
  } else if (part.kind === 'y') {
    for (let offset = 0; offset <= span; offset += unit) if (offset % step !== 0) visit(at(offset));
  } else {
    for (let stagger = step; stagger >= unit; stagger -= unit) {
      for (let offset = 0; offset <= span; offset += stagger) visit(at(offset));
    }
  }
}

/** Whether the parts are one range by one step, whose frames all differ. */
function repeatsNone(parts: readonly Part[]): boolean {
  return parts.length === 1 && parts[0]!.kind !== ':';
}

/**
 * The whole frames of the parts, `count` of them with their repeats, each at its first place: told apart in a table
 * of the frames from the lowest to the highest, which holds at most Blender's range.
 */
function wholeFrames(parts: readonly Part[], count: number): Float64Array {
  const frames = new Float64Array(Math.min(count, WHOLE_FRAMES));
  let length = 0;
  if (repeatsNone(parts)) {
    forEachFrame(parts[0]!, (frame) => (frames[length++] = frame));
    return frames;
  }
  let lowest = Infinity;
  let highest = -Infinity;
  for (const { start, direction, span } of parts) {
    lowest = Math.min(lowest, start, start + direction * span);
    highest = Math.max(highest, start, start + direction * span);
  }
  const seen = new Uint8Array(highest - lowest + 1);
  for (const part of parts) {
    forEachFrame(part, (frame) => {
      if (seen[frame - lowest]) return;
      seen[frame - lowest] = 1;
      frames[length++] = frame;
    });
  }
  return frames.slice(0, length);
}

/**
 * The frames of the parts, `count` of them with their repeats, each at its first place. Frames with decimals are too
 * many kinds for a table, so they are told apart in a sorted copy: a frame's first place is the first time its place
 * in the copy is reached.
 */
function fractionalFrames(parts: readonly Part[], count: number): Float64Array {
  const frames = new Float64Array(count);
  let made = 0;
  for (const part of parts) forEachFrame(part, (frame) => (frames[made++] = frame));
  if (repeatsNone(parts)) return frames;
  const sorted = frames.slice().sort();
  if (sorted.every((frame, i) => i === 0 || frame !== sorted[i - 1])) return frames;
  const taken = new Uint8Array(count);
  const kept = new Float64Array(count);
  let length = 0;
  for (const frame of frames) {
    let low = 0;
    let high = count;
    while (low < high) {
      const middle = (low + high) >>> 1;
      if (sorted[middle]! < frame) low = middle + 1;
      else high = middle;
    }
    if (taken[low]) continue;
    taken[low] = 1;
    kept[length++] = frame;
  }
  return kept.slice(0, length);
}

/** How many tasks render `frames` when each takes `chunkSize` consecutive entries of the list (the last one fewer). */
export function chunkCount(frames: readonly number[], chunkSize: number): number {
  if (!Number.isSafeInteger(chunkSize) || chunkSize < 1) throw new InputError(`a chunk holds a whole number of frames, at least 1, not ${chunkSize}`);
  return Math.ceil(frames.length / chunkSize);
}

/** The frames task `taskIndex` (from 0) renders when `frames` is split into chunks of `chunkSize` consecutive entries. */
export function chunkOfFrames(frames: readonly number[], chunkSize: number, taskIndex: number): number[] {
  const count = chunkCount(frames, chunkSize);
  if (!Number.isSafeInteger(taskIndex) || taskIndex < 0 || taskIndex >= count) {
    const tasks = count === 0 ? 'no tasks' : count === 1 ? 'task 0 only' : `tasks 0 to ${count - 1}`;
    throw new InputError(
      `there is no task ${taskIndex}: ${counted(frames.length, 'frame')} in chunks of ${chunkSize} make ${counted(count, 'chunk')}, ${tasks}`,
    );
  }
  return frames.slice(taskIndex * chunkSize, (taskIndex + 1) * chunkSize);
}

/**
 * The file `frame` is written to: the pattern's run of '#' (`out/ball_####.png` → `out/ball_0012.png`) or its printf
 * `%04d` / `%d` becomes the frame number, as in the editor's Export frames (framePatternName). A pattern with neither
 * is refused rather than completed as the editor completes its name field, which names PNG files and so adds the
 * number and ".png": here a path ends in its own extension, and the number has no right place after it (`ball.png12`).
 */
export function outputPath(pattern: string, frame: number): string {
  const path = framePatternName(pattern, frame);
  if (path === null) {
    throw new InputError(`output pattern ${JSON.stringify(pattern)} has no place for the frame number: write a run of # (ball_####.png) or %04d`);
  }
  return path;
}

function counted(count: number, noun: string): string {
  return `${count} ${noun}${count === 1 ? '' : 's'}`;
}
