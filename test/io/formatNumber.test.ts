import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatNumber } from '../../src/io/formatNumber.js';

describe('formatNumber', () => {
  it('writes what String() writes, for any double', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        if (Object.is(x, -0)) return;
        expect(formatNumber(x)).toBe(String(x));
      }),
      { numRuns: 100_000 },
    );
  });

  it('writes what String() writes for values with up to four decimals, the fast path and its edges', () => {
    fc.assert(
      fc.property(fc.integer({ min: -1e9, max: 1e9 }), fc.constantFrom(1, 10, 100, 1000, 10000), (m, scale) => {
        const x = m / scale;
        if (Object.is(x, -0)) return;
        expect(formatNumber(x)).toBe(String(x));
      }),
      { numRuns: 100_000 },
    );
    for (const x of [0.001, -0.001, 0.01, 0.1, 0.5, 1.5, 999999999999.999, 1e12 - 0.001, 0.0015, 1e21, 1e-7, 123.4]) {
      expect(formatNumber(x)).toBe(String(x));
    }
  });

  it('keeps the sign of -0, so the number reads back exactly', () => {
    expect(formatNumber(-0)).toBe('-0');
    expect(Object.is(Number(formatNumber(-0)), -0)).toBe(true);
  });
});
