import type { Keyframe } from '../../core/Keyframe.js';
import { CYCLE_MODES, type Cycles, EASINGS, EXTRAPOLATIONS, HANDLE_TYPES, INTERPOLATIONS, type Interpolation, isEased } from '../../core/types.js';
import type { GraphSession } from '../../editor/GraphSession.js';
import { NumberField } from './NumberField.js';
import { Refusal } from './Refusal.js';

const HANDLE_LABELS = { FREE: 'Free', ALIGNED: 'Aligned', VECTOR: 'Vector', AUTO: 'Auto', AUTO_CLAMPED: 'Auto clamped' } as const;
const INTERPOLATION_LABELS: Record<Interpolation, string> = Object.fromEntries(
  INTERPOLATIONS.map((i) => [i, i[0] + i.slice(1).toLowerCase()]),
) as Record<Interpolation, string>;
const EASING_LABELS = { AUTO: 'Automatic', EASE_IN: 'Ease in', EASE_OUT: 'Ease out', EASE_IN_OUT: 'Ease in and out' } as const;
const CYCLE_LABELS = { NONE: 'None', REPEAT: 'Repeat', REPEAT_OFFSET: 'Repeat with offset', MIRROR: 'Mirror' } as const;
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
  const cycles = curves.map((c) => c.object.channels[c.channel]!.cycles);
  const eased = keys.some((k) => isEased(k.interpolation));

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
          {eased && (
            <>
              <Choice
                label="Easing"
                options={EASINGS}
                labels={EASING_LABELS}
                value={common(keys, (k) => k.easing)}
                onChange={(easing) => graph.setEasing({ easing })}
              />
              {keys.some((k) => k.interpolation === 'BACK') && number('Back', (k) => k.back, (back) => graph.setEasing({ back }))}
              {keys.some((k) => k.interpolation === 'ELASTIC') && (
                <>
                  {number('Amplitude', (k) => k.amplitude, (amplitude) => graph.setEasing({ amplitude }))}
                  {number('Period', (k) => k.period, (period) => graph.setEasing({ period }))}
                </>
              )}
            </>
          )}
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
      {curves.length > 0 &&
        cycles.some((c) => c !== null) &&
        (['before', 'after'] as const).map((side) => {
          const count = side === 'before' ? 'beforeCount' : 'afterCount';
          return (
            <div key={side}>
              <Choice
                label={`Cycles ${side}`}
                options={CYCLE_MODES}
                labels={CYCLE_LABELS}
                value={common(cycles, (c) => c?.[side] ?? 'NONE')}
                onChange={(mode) => graph.setCycleFields({ [side]: mode })}
              />
              <CycleCount label={`Count ${side}`} cycles={cycles} read={(c) => c[count]} commit={(n) => graph.setCycleFields({ [count]: n })} />
            </div>
          );
        })}
      <Refusal notices={graph.session.notices} />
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

/** A cycle count of the curves (0: without end); mixed when the curves differ. */
function CycleCount(props: {
  label: string;
  cycles: readonly (Cycles | null)[];
  read: (cycles: Cycles) => number;
  commit: (count: number) => void;
}) {
  const counts = props.cycles.map((c) => (c ? props.read(c) : 0));
  const shared = common(counts, (n) => n);
  return (
    <label className="key-field">
      <span>{props.label}</span>
      <NumberField label={`Cycles ${props.label.toLowerCase()}`} value={shared ?? counts[0]!} mixed={shared === null} step={1} onCommit={props.commit} />
    </label>
  );
}
