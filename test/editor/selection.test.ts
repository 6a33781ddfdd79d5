import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Selection } from '../../src/editor/Selection.js';
import '../support/fastCheckSetup.js';

/** The rules of selection said plainly, as a list: what Selection must do, however it stores it. */
function modelApply(list: number[], ids: readonly number[], mode: 'replace' | 'toggle'): number[] {
  if (mode === 'replace') return [...new Set(ids)];
  let out = list;
  for (const id of ids) out = out.includes(id) ? out.filter((i) => i !== id) : [...out, id];
  return out;
}

describe('Selection', () => {
  it('keeps pick order, the last active, through any replaces, toggles and removals', () => {
    const id = fc.integer({ min: 1, max: 12 });
    const step = fc.oneof(
      fc.record({ kind: fc.constantFrom('replace', 'toggle' as const), ids: fc.array(id, { maxLength: 6 }) }),
      fc.record({ kind: fc.constant('retain' as const), gone: fc.array(id, { maxLength: 3 }) }),
    );
    fc.assert(
      fc.property(fc.array(step, { maxLength: 30 }), (steps) => {
        const selection = new Selection();
        let model: number[] = [];
        for (const s of steps) {
          const before = selection.all;
          if (s.kind === 'retain') {
            const kept = model.filter((i) => !s.gone.includes(i));
            expect(selection.retain((i) => !s.gone.includes(i))).toBe(kept.length !== model.length);
            // Nothing gone, nothing changed: the same array, which views compare to see a change.
            if (kept.length === model.length) expect(selection.all).toBe(before);
            model = kept;
          } else {
            selection.apply(s.ids, s.kind);
            model = modelApply(model, s.ids, s.kind);
          }
          expect(selection.all).toEqual(model);
          expect(selection.active).toBe(model.at(-1) ?? null);
          for (let i = 1; i <= 12; i++) expect(selection.has(i)).toBe(model.includes(i));
        }
      }),
    );
  });
});
