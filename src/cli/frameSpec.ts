import { framePatternName } from '../core/framePattern.js';
import { MAX_FRAME } from '../core/limits.js';
import { InputError } from './InputError.js';

/**
 * The frames of a render, written as render-farm queues write them and read as fileseq's FrameSet reads them
 * (OpenCue writes the same forms, but staggers otherwise and refuses `10-1x2`). Parts separated by commas, each a
 * frame `5`, a range `1-100` (descending when the end comes first: `10-1`), or a range with a step: `1-100x5` every
 * fifth frame from the start, `1-100y5` the frames that `x5` leaves out, `1-100:5` staggered (`x5`, then the new
 * frames of `x4`, `x3`, `x2` and `x1`). Frames may be negative (`-10--1`); a step is counted from the start towards
 * the end, so it may be negative only in a descending range (`10-1x-2`). A frame listed again keeps its first
 * place. Whitespace anywhere is dropped, and so are empty parts (`1,,2`).
 *
 * Where the command differs from fileseq: a spec without frames is refused (fileseq gives the empty set; a render
 * of nothing is a mistake), so are fractions (fileseq's subframes: a render draws whole frames, and gofileseq
 * refuses them too) and '#' or '@' (fileseq drops them, as padding marks of a file pattern), and every frame lies
 * within Blender's ±MAX_FRAME. So a list holds at most 2 × MAX_FRAME + 1 = 2,097,149 frames (17 MB of numbers), the
 * whole range once, and needs no bound of its own; `1-999999999` is refused before a frame is made.
 */

/** The most frames the parts of a spec may go through, repeats included: the whole range sixteen times over. */
const MAX_COUNTED = 16 * (2 * MAX_FRAME + 1);

/** One part: the start, then the end, the step's kind and the step, as far as they are given. */
const PART = /^(-?\d+)(?:-(-?\d+)(?:([xy:])(-?\d+))?)?$/;

/** The frames of `spec` in order, each once. Throws an InputError naming the spec and the part it cannot read. */
export function parseFrameSpec(spec: string): number[] {
  function refuse(why: string): never {
    throw new InputError(`frame spec ${JSON.stringify(spec)}: ${why}`);
  }
  const frames: number[] = [];
  const seen = new Uint8Array(2 * MAX_FRAME + 1);
  // A part written again names no new frame: it is read once. And the frames all parts go through, repeats
  // included, are bounded, so that a short spec cannot take minutes before anything starts.
  const parts = new Set<string>();
  let counted = 0;
  for (const part of spec.replace(/\s+/g, '').split(',')) {
    if (part === '' || parts.has(part)) continue;
    parts.add(part);
    const quoted = JSON.stringify(part);
    const match = PART.exec(part);
    if (!match) {
      if (/\d\.\d/.test(part)) refuse(`${quoted} has a fraction: frames and steps are whole numbers`);
      refuse(`${quoted} is not a frame (5), a range (1-10) or a range with a step (1-10x2, 1-10y2, 1-10:2)`);
    }
    const [, startText = '', endText = startText, kind, stepText = '1'] = match;
    for (const text of [startText, endText]) {
      if (Math.abs(Number(text)) > MAX_FRAME) refuse(`frame ${text} in ${quoted} lies beyond Blender's frame range ±${MAX_FRAME}`);
    }
    // Adding 0 turns "-0" into frame 0.
    const start = Number(startText) + 0;
    const end = Number(endText) + 0;
    const step = Number(stepText);
    if (step === 0) refuse(`${quoted}: the step may not be 0`);
    if (step < 0 && end > start) refuse(`${quoted}: a negative step needs a descending range (10-1x-2)`);
    for (const frame of partFrames(start, end, kind, Math.abs(step))) {
      if (++counted > MAX_COUNTED) refuse(`its parts go through more than ${MAX_COUNTED} frames, repeats included: name each frame fewer times`);
      if (seen[frame + MAX_FRAME]) continue;
      seen[frame + MAX_FRAME] = 1;
      frames.push(frame);
    }
  }
  if (frames.length === 0) refuse('it names no frames');
  return frames;
}

/** The frames of one part in fileseq's order, repeats included; `step` is positive. */
function* partFrames(start: number, end: number, kind: string | undefined, step: number): Generator<number> {
  if (kind === 'y') {
    for (const frame of steppedFrames(start, end, 1)) if (Math.abs(frame - start) % step !== 0) yield frame;
  } else if (kind === ':') {
    // A stagger longer than the range adds only the start, which the first one has: starting at the range's
    // length gives the same frames, and `1-10:99999999999` does not count down from there.
    for (let stagger = Math.min(step, Math.max(1, Math.abs(end - start))); stagger >= 1; stagger--) yield* steppedFrames(start, end, stagger);
  } else {
    yield* steppedFrames(start, end, step);
  }
}

/** From `start` towards `end`, both included when the step reaches it; `step` is positive. */
function* steppedFrames(start: number, end: number, step: number): Generator<number> {
  const direction = end >= start ? 1 : -1;
  for (let frame = start; direction * (end - frame) >= 0; frame += direction * step) yield frame;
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
