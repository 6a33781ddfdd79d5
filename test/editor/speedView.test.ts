import { describe, expect, it } from 'vitest';
import { cubeGraph } from '../support/cubeGraph.js';
import type { GraphSession } from '../../src/editor/GraphSession.js';
import { type SpeedPiece, speedPieces, speedRange } from '../../src/editor/speedCurves.js';

const cubeOf = (graph: GraphSession) => graph.session.selectedObjects()[0]!;
const heightSpeeds = (graph: GraphSession, start: number, end: number, step = 0.5): SpeedPiece[] =>
  speedPieces(graph.session.evaluator, { object: cubeOf(graph), channel: 1 }, graph.session.scene.time.framesPerSecond, start, end, step, 10_000);
/** (frame, speed) pairs of a piece. */
const samples = (piece: SpeedPiece) => Array.from({ length: piece.points.length / 2 }, (_, i) => [piece.points[2 * i]!, piece.points[2 * i + 1]!] as const);
/** The value's central difference at a frame, per second. */
const difference = (graph: GraphSession, frame: number, h = 1e-4) => {
  const value = (f: number) => graph.session.evaluator.evaluateChannel(cubeOf(graph).id, 'TRANSLATE_Y', f);
  return ((value(frame + h) - value(frame - h)) / (2 * h)) * graph.session.scene.time.framesPerSecond;
};

/** The highest central difference over [from, to], sampled every hundredth of a frame. */
const peakSpeed = (graph: GraphSession, from: number, to: number) =>
  Math.max(...Array.from({ length: Math.round((to - from) * 100) - 1 }, (_, i) => difference(graph, from + (i + 1) / 100)));

describe('the speed view', () => {
  it('a linear rise of 10 over 24 frames is 10 per second at 24 fps, 12.5 at 30, and 0 where the constant ends hold', () => {
    for (const [fps, speed] of [
      [24, 10],
      [30, 12.5],
    ] as const) {
      const graph = cubeGraph([[101, 0, 0, { interpolation: 'LINEAR' }], [102, 24, 10]], fps);
      const pieces = heightSpeeds(graph, -10, 34);
      // Cut at the keys: held before, rising between, held after.
      expect(pieces.map((p) => [p.points[0], p.points[p.points.length - 2]])).toEqual([
        [-10, 0],
        [0, 24],
        [24, 34],
      ]);
      for (const [i, expected] of [0, speed, 0].entries()) {
        for (const [, s] of samples(pieces[i]!)) expect(s).toBeCloseTo(expected, 9);
      }
    }
  });

  it('an eased Bezier’s speed is the central difference of its values, with its peak halfway between flat keys', () => {
    // Auto-clamped keys: flat at 0 and 10 (an extreme), an eased segment after.
    const graph = cubeGraph([[101, 0, 0], [102, 48, 10], [103, 72, 4, { interpolation: 'QUAD', easing: 'EASE_IN_OUT' }], [104, 96, 6]]);
    const pieces = heightSpeeds(graph, 0, 96, 0.37);
    let checked = 0;
    for (const piece of pieces) {
      for (const [frame, s] of samples(piece)) {
        // The ends of a piece are its own side's slope, at a key: a central difference straddles the key.
        if (frame === piece.points[0] || frame === piece.points[piece.points.length - 2]) continue;
        expect(Math.abs(s - difference(graph, frame))).toBeLessThan(1e-5);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(200);
    // Between the flat keys, symmetric: fastest at frame 24, faster than the mean of 10 per 2 s.
    const [, peak] = speedRange(pieces.slice(0, 1));
    expect(peak).toBeCloseTo(peakSpeed(graph, 0, 48), 3);
    expect(heightSpeeds(graph, 23, 25, 1)[0]!.points[3]).toBeCloseTo(peak, 3);
    expect(peak).toBeGreaterThan(1.4 * (10 / 2));
  });

  it('breaks where broken tangents make the slope jump: two pieces, each with its own side’s speed at the key', () => {
    const graph = cubeGraph([
      [101, 0, 0, { handle: 'FREE', outTangent: { x: 4, y: 4 } }],
      [102, 12, 6, { handle: 'FREE', inTangent: { x: -4, y: -1 }, outTangent: { x: 4, y: 8 } }],
      [103, 24, 12, { handle: 'FREE', inTangent: { x: -4, y: 0 } }],
    ]);
    const pieces = heightSpeeds(graph, 0, 24);
    expect(pieces).toHaveLength(2);
    const before = pieces[0]!.points.at(-1)!;
    const after = pieces[1]!.points[1]!;
    // The handles' slopes, per second: 1/4 per frame coming in, 2 going out.
    expect(before).toBeCloseTo((1 / 4) * 24, 3);
    expect(after).toBeCloseTo(2 * 24, 3);
  });

  it('a cyclic curve’s speed repeats beyond its keys', () => {
    const graph = cubeGraph([[101, 0, 0], [102, 10, 5], [103, 20, 0]], 24, true);
    const pieces = heightSpeeds(graph, -20, 40, 0.25);
    const at = (frame: number) => pieces.flatMap(samples).find(([f]) => Math.abs(f - frame) < 1e-9)![1];
    for (const frame of [3, 7.5, 14]) {
      expect(at(frame - 20)).toBeCloseTo(at(frame), 9);
      expect(at(frame + 20)).toBeCloseTo(at(frame), 9);
    }
  });

  it('Frame All fits the speeds from standing still to the peak; turning it on and off is no undo step and leaves normalised off', () => {
    const graph = cubeGraph([[101, 0, 0], [102, 48, 10]]);
    graph.set('normalised', true);
    graph.set('speed', true);
    expect(graph.normalised).toBe(false);
    expect(graph.session.history.canUndo).toBe(false);
    const v = graph.view;
    // The keys' frames, and speeds from 0 to the peak, with GraphView.fit's margins: 15 % each side.
    const peak = peakSpeed(graph, 0, 48);
    expect(v.frameStart).toBeLessThan(0);
    expect(v.frameEnd).toBeGreaterThan(48);
    expect(v.valueMin).toBeCloseTo(-0.15 * peak, 3);
    expect(v.valueMax).toBeCloseTo(1.15 * peak, 3);
    // Read-only: no key is hit where the value curve's key would be, and no key is inserted.
    const key = cubeOf(graph).channel('TRANSLATE_Y').keys[0]!;
    expect(graph.hitTest(v.x(key.frame), v.y(0))).toBeNull();
    graph.insertAt(v.x(24), v.y(peak));
    expect(cubeOf(graph).channel('TRANSLATE_Y').keyCount).toBe(2);
    graph.selectAll();
    expect(graph.beginTransform('move', { x: 100, y: 100 })).toBeNull();
    // Back to the values: framed on them again.
    graph.set('speed', false);
    expect(v.valueMax).toBeGreaterThan(10);
    expect(graph.session.history.canUndo).toBe(false);
  });
});
