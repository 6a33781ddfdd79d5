import { useRef, useState } from 'react';
import { MAX_VALUE } from '../../core/limits.js';

interface Props {
  label: string;
  value: number;
  /** Shown as a mark and read by screen readers: 'static' | 'animated' | 'keyed' | 'changed'. */
  state?: string;
  step?: number;
  /** The largest magnitude the field takes (the model's largest value by default): steps and typed values stop there. */
  max?: number;
  disabled?: boolean;
  /** Several selected things with different values: the field shows none, and a typed value sets them all. */
  mixed?: boolean;
  /** A value while scrubbing; `final` is true when the drag ends. */
  onScrub?: (value: number, phase: 'start' | 'move' | 'end' | 'cancel') => void;
  onCommit: (value: number) => void;
}

const STATE_TEXT: Record<string, string> = {
  static: 'not animated',
  animated: 'animated',
  keyed: 'key on this frame',
  changed: 'changed, not keyed',
};

/**
 * A numeric field as in 3D tools: type a value and press Enter, drag the grip to scrub, arrow keys step
 * (Shift: ten steps). Escape restores the value.
 *
 * Rendered at every played frame by the fields that follow the frame: what it writes into the page (the text, the
 * value read out, the state) changes only when the text shown or the state does, and none of it while it is typed in.
 */
export function NumberField({ label, value, state = 'static', step = 0.1, max = MAX_VALUE, disabled, mixed = false, onScrub, onCommit }: Props) {
  const clamp = (x: number) => Math.max(-max, Math.min(max, x));
  const shown = mixed ? '' : fieldText(value);
  // What is typed, while the field has the focus; otherwise the field shows the value.
  const [text, setText] = useState(shown);
  const [editing, setEditing] = useState(false);
  const scrub = useRef<{ x: number; start: number; moved: boolean } | null>(null);

  const commitText = () => {
    setEditing(false);
    const parsed = clamp(Number(text.trim()));
    if (text.trim() !== '' && Number.isFinite(parsed) && (mixed || parsed !== value)) onCommit(parsed);
  };

  return (
    <span className={`number-field state-${state}`}>
      <span
        className="grip"
        aria-hidden="true"
        title="Drag to scrub"
        onPointerDown={(e) => {
          if (disabled) return;
          e.currentTarget.setPointerCapture(e.pointerId);
          scrub.current = { x: e.clientX, start: value, moved: false };
          onScrub?.(value, 'start');
        }}
        onPointerMove={(e) => {
          const s = scrub.current;
          if (!s) return;
          s.moved = true;
          const next = s.start + Math.round((e.clientX - s.x) / 2) * step * (e.shiftKey ? 10 : 1);
          onScrub?.(clamp(round(next)), 'move');
        }}
        onPointerUp={() => {
          if (!scrub.current) return;
          scrub.current = null;
          onScrub?.(value, 'end');
        }}
      />
      <input
        type="text"
        inputMode="decimal"
        role="spinbutton"
        aria-label={label}
        aria-valuenow={mixed ? undefined : Number(shown)}
        aria-description={mixed ? 'mixed values' : STATE_TEXT[state]}
        placeholder={mixed ? '—' : undefined}
        data-state={state}
        disabled={disabled}
        value={editing ? text : shown}
        onFocus={(e) => {
          setText(shown);
          setEditing(true);
          e.currentTarget.select();
        }}
        onChange={(e) => setText(e.target.value)}
        onBlur={commitText}
        onKeyDown={(e) => {
          if (e.key === 'Enter') e.currentTarget.blur();
          else if (e.key === 'Escape') {
            setText(shown);
            setEditing(false);
            e.currentTarget.blur();
          } else if (!mixed && (e.key === 'ArrowUp' || e.key === 'ArrowDown')) {
            e.preventDefault();
            // A step stops at the largest value the field takes, rather than stepping past it.
            const next = clamp(round(value + (e.key === 'ArrowUp' ? 1 : -1) * step * (e.shiftKey ? 10 : 1)));
            if (next !== value) onCommit(next);
            setText(fieldText(next));
          }
          e.stopPropagation();
        }}
      />
    </span>
  );
}

/** To a millionth, where a double has digits to spare for it (beyond a billion it has not, and x stays). */
function round(x: number): number {
  return Math.abs(x) < 1e9 ? Math.round(x * 1e6) / 1e6 : x;
}

/** The text a field shows for a value: to a thousandth. */
export function fieldText(x: number): string {
  return Math.abs(x) < 1e9 ? String(Math.round(x * 1000) / 1000) : String(x);
}
