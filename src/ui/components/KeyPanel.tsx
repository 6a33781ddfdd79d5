import type { Keyframe } from '../../core/Keyframe.js';
import { EXTRAPOLATIONS, HANDLE_TYPES, INTERPOLATIONS } from '../../core/types.js';
import type { GraphSession } from '../../editor/GraphSession.js';
import { NumberField } from './NumberField.js';

const HANDLE_LABELS = { FREE: 'Free', ALIGNED: 'Aligned', VECTOR: 'Vector', AUTO: 'Auto', AUTO_CLAMPED: 'Auto clamped' } as const;
const INTERPOLATION_LABELS = { BEZIER: 'Bezier', LINEAR: 'Linear', CONSTANT: 'Constant' } as const;
const EXTRAPOLATION_LABELS = { CONSTANT: 'Constant', LINEAR: 'Linear' } as const;

/** The one value all items have, or null when they differ (the field then shows a mixed state). */
function common<T, V>(items: readonly T[], read: (item: T) => V): V | null {
  if (items.length === 0) return null;
  const first = read(items[0]!);
  for (let i = 1; i < items.length; i++) if (read(items[i]!) !== first) return null;
  return first;
}

/**
 * The value panel: frame, value, handle type, interpolation and tangents of the selected keys, and the extrapolation
 * of their curves. A field whose keys differ shows a mixed state; what is entered applies to every selected key.
 */
export function KeyPanel({ graph }: { graph: GraphSession }) {
  const selected = graph.selectedKeys();
  const keys: Keyframe[] = selected.flatMap((s) => s.keys);
  const curves = selected.length > 0 ? selected.map((s) => s.curve) : graph.curves();
  const extrapolation = common(curves, (c) => c.object.channels[c.channel]!.extrapolation);

  const number = (label: string, read: (k: Keyframe) => number, commit: (value: number) => void, step = 0.1) => {
    const shared = common(keys, read);
    return (
      <label className="key-field">
        <span>{label}</span>
        <NumberField label={`Key ${label.toLowerCase()}`} value={shared ?? read(keys[0]!)} mixed={shared === null} step={step} onCommit={commit} />
      </label>
    );
  };

  return (
    <aside className="key-panel" aria-label="Selected keys">
      {keys.length === 0 ? (
        <p className="muted">No key selected</p>
      ) : (
        <>
          <p className="muted">
            {keys.length} key{keys.length === 1 ? '' : 's'} selected
          </p>
          {number('Frame', (k) => k.frame, (frame) => graph.setFields({ frame }), 1)}
          {number('Value', (k) => k.value, (value) => graph.setFields({ value }))}
          <Choice
            label="Handle"
            options={HANDLE_TYPES}
            labels={HANDLE_LABELS}
            value={common(keys, (k) => k.handle)}
            onChange={(handle) => graph.setHandleType(handle)}
          />
          <Choice
            label="Interpolation"
            options={INTERPOLATIONS}
            labels={INTERPOLATION_LABELS}
            value={common(keys, (k) => k.interpolation)}
            onChange={(interpolation) => graph.setInterpolation(interpolation)}
          />
          {number('In x', (k) => k.inTangent.x, (x) => graph.setTangentField('in', 'x', x))}
          {number('In y', (k) => k.inTangent.y, (y) => graph.setTangentField('in', 'y', y))}
          {number('Out x', (k) => k.outTangent.x, (x) => graph.setTangentField('out', 'x', x))}
          {number('Out y', (k) => k.outTangent.y, (y) => graph.setTangentField('out', 'y', y))}
        </>
      )}
      {curves.length > 0 && (
        <Choice
          label="Extrapolation"
          options={EXTRAPOLATIONS}
          labels={EXTRAPOLATION_LABELS}
          value={extrapolation}
          onChange={(e) => graph.setExtrapolation(e)}
        />
      )}
      {graph.message && (
        <p role="alert" className="error-message">
          {graph.message}
        </p>
      )}
    </aside>
  );
}

function Choice<T extends string>(props: {
  label: string;
  options: readonly T[];
  labels: Record<T, string>;
  value: T | null;
  onChange: (value: T) => void;
}) {
  return (
    <label className="key-field">
      <span>{props.label}</span>
      <select aria-label={`Key ${props.label.toLowerCase()}`} value={props.value ?? ''} onChange={(e) => e.target.value && props.onChange(e.target.value as T)}>
        {props.value === null && <option value="">— mixed —</option>}
        {props.options.map((o) => (
          <option key={o} value={o}>
            {props.labels[o]}
          </option>
        ))}
      </select>
    </label>
  );
}
