import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { InputError } from '../../src/cli/InputError.js';
import { chunkCount, chunkOfFrames, type FrameSpecOptions, outputPath, parseFrameSpec } from '../../src/cli/frameSpec.js';
import { MAX_FRAME } from '../../src/core/limits.js';

/** The frames from `start` to `end` (both included) by `step`, which has the direction's sign. */
const range = (start: number, end: number, step = start <= end ? 1 : -1): number[] =>
  Array.from({ length: Math.floor((end - start) / step) + 1 }, (_, i) => start + i * step);

/** The frames of `spec` as a list, to compare with lists. */
const frameList = (spec: string, options?: FrameSpecOptions): number[] => Array.from(parseFrameSpec(spec, options));

/** The message of what `run` throws, which must be an InputError. */
function inputError(run: () => unknown): string {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(InputError);
    return (error as InputError).message;
  }
  throw new Error('nothing was thrown');
}

/** The frames of `spec`, or none where it names none (which parseFrameSpec refuses). */
function framesOrNone(spec: string): number[] {
  try {
    return frameList(spec);
  } catch (error) {
    if (error instanceof InputError && error.message.endsWith('it names no frames')) return [];
    throw error;
  }
}

/**
 * Specs and the frames fileseq's FrameSet gives for them (fileseq 3.2, Python, run on each: the specs of its test tables
 * FRAME_SET_SHOULD_SUCCEED, LO_RANGES and testWhitespaceHandling, and a few more), in its order.
 */
const FILESEQ_FRAMES: [spec: string, frames: number[]][] = [
  // Single frames; "-0" is frame 0 and zeros in front count for nothing.
  ['0', [0]],
  ['-0', [0]],
  ['1', [1]],
  ['-1', [-1]],
  ['007', [7]],
  // Lists keep their order; a frame listed again keeps its first place; empty parts are skipped.
  ['1,1,1', [1]],
  ['-1,1,-1,1', [-1, 1]],
  ['1,3,17', [1, 3, 17]],
  ['17,-3,1', [17, -3, 1]],
  ['1,', [1]],
  [',1', [1]],
  ['1,,,,,,2,,,,,3,,,', [1, 2, 3]],
  ['1,4,9-12', [1, 4, 9, 10, 11, 12]],
  ['1-10,5-15', range(1, 15)],
  ['1-5,5-1', [1, 2, 3, 4, 5]],
  ['1-10x3,1-10', [1, 4, 7, 10, 2, 3, 5, 6, 8, 9]],
  // Ranges include both ends and run down when the end comes first, across 0 too.
  ['1-20', range(1, 20)],
  ['1-100', range(1, 100)],
  ['-1-20', range(-1, 20)],
  ['-1--20', range(-1, -20)],
  ['1--20', range(1, -20)],
  ['20-1', range(20, 1)],
  ['10-1', [10, 9, 8, 7, 6, 5, 4, 3, 2, 1]],
  ['-20-1', range(-20, 1)],
  ['-20--1', range(-20, -1)],
  ['20--1', range(20, -1)],
  ['-10--1', range(-10, -1)],
  ['-5-5', [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5]],
  // x: every STEP-th frame from the start towards the end, which it reaches only when the step lands on it.
  ['1-20x5', [1, 6, 11, 16]],
  ['1-100x5', range(1, 96, 5)],
  ['-1--20x5', [-1, -6, -11, -16]],
  ['20-1x5', [20, 15, 10, 5]],
  ['20--1x5', [20, 15, 10, 5, 0]],
  ['10-1x2', [10, 8, 6, 4, 2]],
  ['1-10x99999999999', [1]],
  // A negative step is allowed where the range descends (or is one frame), and means the same as its magnitude.
  ['20-1x-1', range(20, 1)],
  ['10-1x-2', [10, 8, 6, 4, 2]],
  ['5-5x-1', [5]],
  // y: the frames of the range that x with the same step leaves out.
  ['1-10y3', [2, 3, 5, 6, 8, 9]],
  ['1-20y5', [2, 3, 4, 5, 7, 8, 9, 10, 12, 13, 14, 15, 17, 18, 19, 20]],
  ['-1--20y5', [-2, -3, -4, -5, -7, -8, -9, -10, -12, -13, -14, -15, -17, -18, -19, -20]],
  ['20-1y5', [19, 18, 17, 16, 14, 13, 12, 11, 9, 8, 7, 6, 4, 3, 2, 1]],
  ['10-1y3', [9, 8, 6, 5, 3, 2]],
  // ':' staggers: x STEP, then the new frames of x STEP-1, ... down to x1, so every frame comes once.
  ['1-10:3', [1, 4, 7, 10, 3, 5, 9, 2, 6, 8]],
  ['1-10:3,20', [1, 4, 7, 10, 3, 5, 9, 2, 6, 8, 20]],
  ['10-1:3', [10, 7, 4, 1, 8, 6, 2, 9, 5, 3]],
  ['1-20:5', [1, 6, 11, 16, 5, 9, 13, 17, 4, 7, 10, 19, 3, 15, 2, 8, 12, 14, 18, 20]],
  ['-1--20:5', [-1, -6, -11, -16, -5, -9, -13, -17, -4, -7, -10, -19, -3, -15, -2, -8, -12, -14, -18, -20]],
  ['1-10:9', [1, 10, 9, 8, 7, 6, 5, 4, 3, 2]],
  // A stagger beyond the range's length adds only the start again: fileseq gives what 1-10:9 gives (slowly).
  ['1-10:99999999999', [1, 10, 9, 8, 7, 6, 5, 4, 3, 2]],
  // Whitespace is dropped wherever it is, even between digits.
  ['1, 2, 3', [1, 2, 3]],
  ['1 - 10 x 2', [1, 3, 5, 7, 9]],
  ['1-10 y 2', [2, 4, 6, 8, 10]],
  ['1-6 : 3', [1, 4, 3, 5, 2, 6]],
  [' -10 - -5 ', [-10, -9, -8, -7, -6, -5]],
  [' \t1\n,\r2 , 3\t ', [1, 2, 3]],
  ['1 0', [10]],
];

/** Specs fileseq refuses (its FRAME_SET_SHOULD_FAIL table and more), with the part the message must name. */
const FILESEQ_REFUSES: [spec: string, part: string][] = [
  // A step needs a range.
  ['1x5', '1x5'],
  ['-1x5', '-1x5'],
  ['1y5', '1y5'],
  ['1:5', '1:5'],
  ['x5', 'x5'],
  // Half a range, letters, a step kind twice or in capitals, a sign where none belongs.
  ['1-', '1-'],
  ['-1-', '-1-'],
  ['1--', '1--'],
  ['--1', '--1'],
  ['1-2-3', '1-2-3'],
  ['+5', '+5'],
  ['bilbo', 'bilbo'],
  ['a', 'a'],
  ['a-b', 'a-b'],
  ['a-z', 'a-z'],
  ['1-20x:y5', '1-20x:y5'],
  ['1-20X5', '1-20X5'],
  ['1-20Y5', '1-20Y5'],
  ['1-10,a-b,20', 'a-b'],
  // A step of 0, and a negative step in an ascending range.
  ['1-20x0', '1-20x0'],
  ['1-10x0', '1-10x0'],
  ['1-20y0', '1-20y0'],
  ['1-20:0', '1-20:0'],
  ['1-20x-5', '1-20x-5'],
  ['1-10x-1', '1-10x-1'],
  ['1-20y-5', '1-20y-5'],
  ['1-20:-5', '1-20:-5'],
  ['1,5,1-20x-5,7', '1-20x-5'],
];

/**
 * Specs the command refuses where fileseq takes them: it reads fractions as subframes (which only some commands
 * take, not by default), drops the padding marks '#' and '@', and bounds only a list's length (10 million frames:
 * 1-999999999 it refuses for that); a render takes whole frames within Blender's range.
 */
const COMMAND_REFUSES: [spec: string, part: string][] = [
  ['1.5', '1.5'],
  ['1-10x2.5', '1-10x2.5'],
  ['1-10#', '1-10#'],
  ['1-10@', '1-10@'],
  ['1-999999999', '999999999'],
  [`${MAX_FRAME + 1}`, `${MAX_FRAME + 1}`],
  [`-${MAX_FRAME + 1}-0`, `-${MAX_FRAME + 1}`],
  ['1,99999999999999999999999', '99999999999999999999999'],
];

describe('parseFrameSpec', () => {
  it.each(FILESEQ_FRAMES)('%j gives the frames fileseq gives', (spec, frames) => {
    expect(frameList(spec)).toStrictEqual(frames);
  });

  it.each([...FILESEQ_REFUSES, ...COMMAND_REFUSES])('refuses %j, naming it and the part %j on one line', (spec, part) => {
    const message = inputError(() => frameList(spec));
    expect(message.startsWith(`--frames ${JSON.stringify(spec)}: `)).toBe(true);
    expect(message).toContain(part);
    expect(message).not.toContain('\n');
  });

  it('says why: a step of 0, a negative step, a fraction, a frame beyond the range', () => {
    expect(inputError(() => frameList('1-10x0'))).toBe('--frames "1-10x0": "1-10x0": the step may not be 0');
    expect(inputError(() => frameList('1-10x-1'))).toBe('--frames "1-10x-1": "1-10x-1": a negative step needs a descending range (10-1x-2)');
    expect(inputError(() => frameList('1.5'))).toBe('--frames "1.5": "1.5" has a fraction: frames and steps are whole numbers here');
    expect(inputError(() => frameList('1-999999999'))).toBe(
      `--frames "1-999999999": frame 999999999 in "1-999999999" lies beyond Blender's frame range ±${MAX_FRAME}`,
    );
    expect(inputError(() => frameList('1-'))).toBe(
      '--frames "1-": "1-" is not a frame (5), a range (1-10) or a range with a step (1-10x2, 1-10y2, 1-10:2)',
    );
  });

  // fileseq gives the empty set for these (y1 leaves out every frame); a render of no frames is a mistake.
  it.each(['', '   ', ',', ',,,', ' , ', '1-10y1', '5-5y2'])('refuses %j, which names no frames', (spec) => {
    expect(inputError(() => frameList(spec))).toBe(`--frames ${JSON.stringify(spec)}: it names no frames`);
  });

  it('keeps a message on one line when the spec has a line break', () => {
    expect(inputError(() => frameList('1,\nx'))).toBe('--frames "1,\\nx": "x" is not a frame (5), a range (1-10) or a range with a step (1-10x2, 1-10y2, 1-10:2)');
  });

  it("takes the whole of Blender's range, the longest list there is: 2 × MAX_FRAME + 1 frames", () => {
    const frames = frameList(`-${MAX_FRAME}-${MAX_FRAME},0,${MAX_FRAME}-${-MAX_FRAME}`);
    expect(frames.length).toBe(2 * MAX_FRAME + 1);
    expect([frames[0], frames[MAX_FRAME], frames.at(-1)]).toStrictEqual([-MAX_FRAME, 0, MAX_FRAME]);
  });

  it('x gives the arithmetic sequence from the start; y the rest of the range; ":" all of it, x first', () => {
    fc.assert(
      fc.property(fc.integer({ min: -60, max: 60 }), fc.integer({ min: -60, max: 60 }), fc.integer({ min: 1, max: 30 }), (start, end, step) => {
        const all = range(start, end);
        const stepped = all.filter((frame) => Math.abs(frame - start) % step === 0);
        expect(frameList(`${start}-${end}x${step}`)).toStrictEqual(stepped);
        expect(framesOrNone(`${start}-${end}y${step}`)).toStrictEqual(all.filter((frame) => !stepped.includes(frame)));
        const staggered = frameList(`${start}-${end}:${step}`);
        expect(staggered.slice(0, stepped.length)).toStrictEqual(stepped);
        expect([...staggered].sort((a, b) => a - b)).toStrictEqual([...all].sort((a, b) => a - b));
      }),
    );
  });

  it('a list is its parts one after the other, each frame at its first place', () => {
    const part = fc.oneof(
      fc.integer({ min: -40, max: 40 }).map(String),
      fc.tuple(fc.integer({ min: -40, max: 40 }), fc.integer({ min: -40, max: 40 })).map(([a, b]) => `${a}-${b}`),
      fc
        .tuple(fc.integer({ min: -40, max: 40 }), fc.integer({ min: -40, max: 40 }), fc.constantFrom('x', 'y', ':'), fc.integer({ min: 1, max: 9 }))
        .map(([a, b, kind, step]) => `${a}-${b}${kind}${step}`),
    );
    fc.assert(
      fc.property(fc.array(part, { minLength: 1, maxLength: 6 }), (parts) => {
        const expected = [...new Set(parts.flatMap(framesOrNone))];
        expect(framesOrNone(parts.join(','))).toStrictEqual(expected);
      }),
    );
  });
});

/** Where a command takes fractions: eval's reading. */
const FRACTIONS = { fractions: true, maxFrames: 10_000_000 } as const;

/**
 * Specs with decimals and the frames fileseq's FrameSet gives for them (fileseq 3.2, Python, run on each: its
 * testSubFrames table and a few more), in its order, its decimals read as numbers.
 */
const FILESEQ_SUBFRAMES: [spec: string, frames: number[]][] = [
  ['1-2x0.25', [1, 1.25, 1.5, 1.75, 2]],
  ['1,1.5', [1, 1.5]],
  ['1.5,1', [1.5, 1]],
  ['1-2,3-4x0.5', [1, 2, 3, 3.5, 4]],
  ['1-2x0.3', [1, 1.3, 1.6, 1.9]],
  ['4-3x0.5,2-1', [4, 3.5, 3, 2, 1]],
  ['2-1x0.3', [2, 1.7, 1.4, 1.1]],
  ['0.5', [0.5]],
  ['-0.5', [-0.5]],
  // A range with decimals steps by whole frames from its start, and stops short of an end the steps miss.
  ['1.5-4', [1.5, 2.5, 3.5]],
  ['1-2.5', [1, 2]],
  ['-1.5--0.5x0.25', [-1.5, -1.25, -1, -0.75, -0.5]],
  ['-0.25-0.25x0.125', [-0.25, -0.125, 0, 0.125, 0.25]],
  // Each frame is the start plus a whole number of steps, exactly: the numbers as typed, not a sum's rounding error.
  ['0-1x0.1', [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1]],
  ['1-2x0.333333', [1, 1.333333, 1.666666, 1.999999]],
  ['0-1x0.1,0.35,0.3', [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 0.35]],
  ['0-2x0.5,1-3x0.5', [0, 0.5, 1, 1.5, 2, 2.5, 3]],
  // y and ':' with whole steps from a start with decimals.
  ['1.5-10y3', [2.5, 3.5, 5.5, 6.5, 8.5, 9.5]],
  ['1.5-10:3', [1.5, 4.5, 7.5, 3.5, 5.5, 9.5, 2.5, 6.5, 8.5]],
  // Zeros after the point count for nothing: "2.0" is frame 2, a whole number.
  ['1.50', [1.5]],
  ['2.0', [2]],
  ['1-10x2.0', [1, 3, 5, 7, 9]],
  ['1.5-10x99999999999.5', [1.5]],
];

/** The decimal `units / 10^decimals` as digits, which Number reads to the double nearest it. */
function decimal(units: bigint, decimals: number): string {
  const digits = (units < 0n ? -units : units).toString().padStart(decimals + 1, '0');
  const point = digits.length - decimals;
  return `${units < 0n ? '-' : ''}${digits.slice(0, point)}${decimals > 0 ? `.${digits.slice(point)}` : ''}`;
}

describe('parseFrameSpec with fractions, where a command takes them', () => {
  it.each(FILESEQ_SUBFRAMES)('%j gives the frames fileseq gives', (spec, frames) => {
    expect(frameList(spec, FRACTIONS)).toStrictEqual(frames);
  });

  it.each(FILESEQ_FRAMES)('%j, of whole frames, gives what it gives without them', (spec, frames) => {
    expect(frameList(spec, FRACTIONS)).toStrictEqual(frames);
  });

  // fileseq 3.2 tells frames of overlapping ranges apart by intervals of whole frames: it leaves out 3.2 here, which
  // -2.2-5 does not hold, and gives 4.2 to 0.2, which 7.12-0.16 does not hold. Each frame of the parts, once:
  it('keeps each frame of the parts where ranges with decimals overlap, at its first place', () => {
    expect(frameList('-2.2-5,-3.20,3.2', FRACTIONS)).toStrictEqual([-2.2, -1.2, -0.2, 0.8, 1.8, 2.8, 3.8, 4.8, -3.2, 3.2]);
    expect(frameList('5.20,7.12-0.16', FRACTIONS)).toStrictEqual([5.2, 7.12, 6.12, 5.12, 4.12, 3.12, 2.12, 1.12]);
    expect(frameList('0-1x0.25,0.5-2x0.5,1', FRACTIONS)).toStrictEqual([0, 0.25, 0.5, 0.75, 1, 1.5, 2]);
  });

  it('makes frame i of a range the decimal start + i × step, read as Number reads its digits', () => {
    const digits = fc.integer({ min: 0, max: 3 });
    fc.assert(
      fc.property(fc.integer({ min: -5000, max: 5000 }), fc.integer({ min: -5000, max: 5000 }), fc.integer({ min: 1, max: 700 }), digits, (a, b, s, d) => {
        const [start, end, step] = [decimal(BigInt(a), d), decimal(BigInt(b), d), decimal(BigInt(s), d)];
        const frames = frameList(`${start}-${end}x${b < a ? '-' : ''}${step}`, FRACTIONS);
        const direction = b < a ? -1n : 1n;
        const count = Math.floor(Math.abs(b - a) / s) + 1;
        expect(frames).toStrictEqual(Array.from({ length: count }, (_, i) => Number(decimal(BigInt(a) + direction * BigInt(i) * BigInt(s), d)) + 0));
      }),
    );
  });

  it('refuses what fileseq refuses: a fill or stagger by a fraction of a frame', () => {
    expect(inputError(() => frameList('1-10y0.5', FRACTIONS))).toBe('--frames "1-10y0.5": "1-10y0.5": a fill (y) steps by whole frames');
    expect(inputError(() => frameList('1-10:0.5', FRACTIONS))).toBe('--frames "1-10:0.5": "1-10:0.5": a stagger (:) steps by whole frames');
  });

  it('refuses frames beyond the range, decimals finer than a frame is told apart, and forms it does not read', () => {
    expect(inputError(() => frameList('0,1048574.5', FRACTIONS))).toBe(
      `--frames "0,1048574.5": frame 1048574.5 in "1048574.5" lies beyond Blender's frame range ±${MAX_FRAME}`,
    );
    expect(inputError(() => frameList('1.0000000001', FRACTIONS))).toBe('--frames "1.0000000001": "1.0000000001" has more than 9 decimals, finer than frames are told apart');
    expect(frameList('1.000000001', FRACTIONS)).toStrictEqual([1.000000001]);
    for (const spec of ['.5', '5.', '1e3', '1-2x.25', '1,2..3']) {
      expect(inputError(() => frameList(spec, FRACTIONS))).toMatch(/is not a frame \(5, 0\.5\), a range \(1-10\) or a range with a step \(1-10x2, 1-2x0\.25, 1-10y2, 1-10:2\)$/);
    }
  });

  it('says how START:END:STEP is written, for a range written with colons', () => {
    expect(inputError(() => frameList('-20:70:0.125', FRACTIONS))).toMatch(/^--frames "-20:70:0\.125": "-20:70:0\.125" is not a frame .*: START:END:STEP is written -20-70x0\.125$/);
    expect(inputError(() => frameList('0:48'))).toMatch(/^--frames "0:48": "0:48" is not a frame .*: START:END is written 0-48$/);
  });

  it('counts the frames before it makes one: a fine step over a long range is refused at once', () => {
    expect(inputError(() => frameList('0-10x0.0000001', FRACTIONS))).toBe('--frames "0-10x0.0000001": "0-10x0.0000001" names 100000001 frames, 10000000 at most');
    // 2 × 10^15 frames: made one by one, they would never end.
    expect(inputError(() => frameList(`-${MAX_FRAME}-${MAX_FRAME}x0.000000001`, FRACTIONS))).toContain('names 2097148000000001 frames, 10000000 at most');
    expect(frameList('0-9.9x0.1', { fractions: true, maxFrames: 100 })).toHaveLength(100);
    expect(inputError(() => frameList('0-10x0.1', { fractions: true, maxFrames: 100 }))).toBe('--frames "0-10x0.1": "0-10x0.1" names 101 frames, 100 at most');
    // Repeats are counted too, as the list they make before they are told apart is held.
    expect(inputError(() => frameList('0-1x0.02,0-1x0.03', { fractions: true, maxFrames: 60 }))).toBe(
      '--frames "0-1x0.02,0-1x0.03": its parts go through more than 60 frames, repeats included: name each frame fewer times',
    );
  });

  it('without them, refuses a fraction saying why, and reads 2.0 as the whole frame it is', () => {
    expect(inputError(() => frameList('1-2x0.25', { wholeFramesBecause: 'a render draws whole frames' }))).toBe(
      '--frames "1-2x0.25": "1-2x0.25" has a fraction: a render draws whole frames',
    );
    expect(inputError(() => frameList('0,0.5'))).toBe('--frames "0,0.5": "0.5" has a fraction: frames and steps are whole numbers here');
    expect(frameList('2.0-4.00x1.0')).toStrictEqual([2, 3, 4]);
  });
});

describe('chunkOfFrames and chunkCount', () => {
  const frames = frameList('1-10');

  it('splits the list into chunks of consecutive entries, the last one shorter', () => {
    expect(chunkCount(frames, 3)).toBe(4);
    expect([0, 1, 2, 3].map((task) => chunkOfFrames(frames, 3, task))).toStrictEqual([[1, 2, 3], [4, 5, 6], [7, 8, 9], [10]]);
    expect(chunkCount(frames, 10)).toBe(1);
    expect(chunkCount(frames, 50)).toBe(1);
    expect(chunkOfFrames(frames, 50, 0)).toStrictEqual(frames);
    expect(chunkCount(frames, 1)).toBe(10);
    expect(chunkOfFrames(frames, 1, 9)).toStrictEqual([10]);
  });

  it("follows the list's order, so a staggered range renders every third frame first", () => {
    expect(chunkOfFrames(frameList('1-10:3'), 4, 0)).toStrictEqual([1, 4, 7, 10]);
    expect(chunkOfFrames(frameList('10-1'), 4, 2)).toStrictEqual([2, 1]);
  });

  it('refuses a task beyond the last chunk, saying how many there are', () => {
    expect(inputError(() => chunkOfFrames(frames, 3, 4))).toBe('there is no task 4: 10 frames in chunks of 3 make 4 chunks, tasks 0 to 3');
    expect(inputError(() => chunkOfFrames(frames, 10, 1))).toBe('there is no task 1: 10 frames in chunks of 10 make 1 chunk, task 0 only');
    expect(inputError(() => chunkOfFrames([5], 2, 3))).toBe('there is no task 3: 1 frame in chunks of 2 make 1 chunk, task 0 only');
    expect(inputError(() => chunkOfFrames([], 2, 0))).toBe('there is no task 0: 0 frames in chunks of 2 make 0 chunks, no tasks');
    for (const task of [-1, 1.5, NaN]) expect(inputError(() => chunkOfFrames(frames, 3, task))).toContain(`there is no task ${task}:`);
  });

  it('refuses a chunk size that is not a whole number of frames, at least 1', () => {
    for (const size of [0, -3, 2.5, NaN, Infinity]) {
      expect(inputError(() => chunkCount(frames, size))).toBe(`a chunk holds a whole number of frames, at least 1, not ${size}`);
      expect(inputError(() => chunkOfFrames(frames, size, 0))).toContain('a chunk holds a whole number of frames');
    }
  });

  it('chunks partition the list: in order, without overlap, all of size chunkSize but the last', () => {
    fc.assert(
      fc.property(fc.uniqueArray(fc.integer({ min: -MAX_FRAME, max: MAX_FRAME }), { maxLength: 200 }), fc.integer({ min: 1, max: 60 }), (list, size) => {
        const count = chunkCount(list, size);
        expect(count).toBe(Math.ceil(list.length / size));
        const chunks = Array.from({ length: count }, (_, task) => chunkOfFrames(list, size, task));
        expect(chunks.flat()).toStrictEqual(list);
        chunks.forEach((chunk, task) => (task < count - 1 ? expect(chunk.length).toBe(size) : expect(chunk.length).toBeGreaterThan(0)));
        expect(() => chunkOfFrames(list, size, count)).toThrow(InputError);
      }),
    );
  });
});

describe('outputPath', () => {
  it("puts the frame number into the run of '#', one digit per '#' at least, the sign in front", () => {
    expect(outputPath('out/ball_####.png', 12)).toBe('out/ball_0012.png');
    expect(outputPath('out/ball_####.png', 0)).toBe('out/ball_0000.png');
    expect(outputPath('out/ball_####.png', -12)).toBe('out/ball_-0012.png');
    expect(outputPath('out/ball_####.png', 123456)).toBe('out/ball_123456.png');
    expect(outputPath('out/ball_####.png', -MAX_FRAME)).toBe(`out/ball_-${MAX_FRAME}.png`);
    expect(outputPath('f#.exr', 7)).toBe('f7.exr');
    expect(outputPath('f#.exr', 70)).toBe('f70.exr');
  });

  it("or into printf's %0Nd (N the whole width, the sign included, as printf writes it) or %d", () => {
    expect(outputPath('out/ball_%04d.png', 12)).toBe('out/ball_0012.png');
    expect(outputPath('out/ball_%04d.png', -12)).toBe('out/ball_-012.png');
    expect(outputPath('out/ball_%04d.png', 123456)).toBe('out/ball_123456.png');
    expect(outputPath('out/ball_%d.png', 12)).toBe('out/ball_12.png');
    expect(outputPath('out/ball_%d.png', -12)).toBe('out/ball_-12.png');
  });

  it("takes the first run of '#', and printf's form only where there is no '#'", () => {
    expect(outputPath('a_##_b_###.png', 5)).toBe('a_05_b_###.png');
    expect(outputPath('a_%03d_###.png', 5)).toBe('a_%03d_005.png');
    expect(outputPath('a_%02d_%04d.png', 5)).toBe('a_05_%04d.png');
  });

  it('refuses a pattern without a place for the number, naming it', () => {
    for (const pattern of ['out/ball.png', '', 'out/ball_%4d.png', 'out/ball_%s.png']) {
      expect(inputError(() => outputPath(pattern, 1))).toBe(
        `output pattern ${JSON.stringify(pattern)} has no place for the frame number: write a run of # (ball_####.png) or %04d`,
      );
    }
  });

  it('never gives two frames the same name', () => {
    const frame = fc.integer({ min: -MAX_FRAME, max: MAX_FRAME });
    const pattern = fc.constantFrom('b_#.png', 'b_##.png', 'b_####.png', 'b_########.png', 'b_%d.png', 'b_%01d.png', 'b_%04d.png', 'b_%08d.png');
    fc.assert(
      fc.property(pattern, frame, frame, (p, a, b) => {
        fc.pre(a !== b);
        expect(outputPath(p, a)).not.toBe(outputPath(p, b));
      }),
    );
    for (const p of ['b_##.png', 'b_%02d.png']) {
      const names = frameList('-1000-1000').map((f) => outputPath(p, f));
      expect(new Set(names).size).toBe(names.length);
    }
  });
});

describe('a short spec does little work', () => {
  it('reads a part written again once: the whole range 250 times is the range', () => {
    const spec = Array.from({ length: 250 }, () => `-${MAX_FRAME}-${MAX_FRAME}`).join(',');
    expect(spec.length).toBeGreaterThan(3400);
    expect(frameList(spec)).toHaveLength(2 * MAX_FRAME + 1);
  });

  it('refuses parts that go through the range more than sixteen times, repeats included', () => {
    const spec = Array.from({ length: 20 }, (_, i) => `-${MAX_FRAME - i}-${MAX_FRAME}`).join(',');
    expect(() => frameList(spec)).toThrow(/its parts go through more than 33554384 frames, repeats included: name each frame fewer times/);
  });
});
