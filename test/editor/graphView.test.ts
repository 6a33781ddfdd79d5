import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { GraphView, tickStep } from '../../src/editor/GraphView.js';

function view(): GraphView {
  const v = new GraphView();
  v.width = 800;
  v.height = 400;
  return v;
}

describe('GraphView', () => {
  it('maps frames and values to pixels and back', () => {
    fc.assert(
      fc.property(fc.double({ min: -1000, max: 1000, noNaN: true }), fc.double({ min: -1000, max: 1000, noNaN: true }), (f, v) => {
        const g = view();
        expect(g.frameAt(g.x(f))).toBeCloseTo(f, 6);
        expect(g.valueAt(g.y(v))).toBeCloseTo(v, 6);
      }),
    );
  });

  it('zooming keeps the point under the pointer in place, on one axis or both', () => {
    const g = view();
    const [f, v] = [g.frameAt(300), g.valueAt(120)];
    g.zoom(0.5, 300, 120);
    expect(g.x(f)).toBeCloseTo(300, 9);
    expect(g.y(v)).toBeCloseTo(120, 9);
    const span = g.valueMax - g.valueMin;
    g.zoom(2, 300, 120, 'frames');
    expect(g.valueMax - g.valueMin).toBe(span);
    expect(g.x(f)).toBeCloseTo(300, 9);
  });

  it('panning moves the content with the pointer', () => {
    const g = view();
    const f = g.frameAt(100);
    g.pan(50, 0);
    expect(g.x(f)).toBeCloseTo(150, 9);
  });

  it('ticks are 1, 2 or 5 × 10^k and at least the asked spacing apart', () => {
    for (const upp of [0.001, 0.037, 0.5, 3, 77]) {
      const step = tickStep(upp, 60);
      expect(step / upp).toBeGreaterThanOrEqual(60);
      expect([1, 2, 5]).toContain(Math.round(step / 10 ** Math.floor(Math.log10(step))));
    }
  });
});
