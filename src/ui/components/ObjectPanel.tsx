import { useRef, useState } from 'react';
import { SetObjectPropertiesCommand } from '../../core/commands/ObjectCommands.js';
import type { ObjectProperties, SceneObject } from '../../core/SceneObject.js';
import { ROTATION_ORDERS, type RotationOrder, type Vec3 } from '../../core/types.js';
import { type AppContext, CONTEXT_MENUS } from '../../editor/actions.js';
import type { EditDrag } from '../../editor/EditDrag.js';
import type { EditorSession } from '../../editor/EditorSession.js';
import { NumberField, fieldText } from './NumberField.js';
import { useFrameShown, useSession } from './useSession.js';
import { fromHex, toHex } from '../hexColor.js';

const VECTORS = [
  { name: 'Translate', first: 0, step: 0.1 },
  { name: 'Rotate', first: 3, step: 1 },
  { name: 'Scale', first: 6, step: 0.05 },
] as const;
const AXES = ['X', 'Y', 'Z'] as const;

/**
 * The outliner and the properties of the active object, with a key button per channel and per vector. `renaming` is
 * the object whose name is typed in its row (F2 or a double-click); `onRename` starts that, or ends it with null.
 */
export function ObjectPanel({ app, renaming, onRename }: { app: AppContext; renaming: number | null; onRename: (id: number | null) => void }) {
  const { session } = app;
  useSession(session);
  const active = session.selection.active === null ? undefined : session.scene.object(session.selection.active);
  return (
    <aside className="panel" aria-label="Object panel">
      <Outliner app={app} renaming={renaming} onRename={onRename} />
      {active ? <Properties session={session} object={active} /> : <p className="hint">Select an object to edit it.</p>}
    </aside>
  );
}

function Outliner({ app, renaming, onRename }: { app: AppContext; renaming: number | null; onRename: (id: number | null) => void }) {
  const { session } = app;
  return (
    <section>
      <h2>Objects</h2>
      <ul className="outliner" role="listbox" aria-label="Objects" aria-multiselectable="true">
        {session.scene.objects.map((o) => (
          <li
            key={o.id}
            role="option"
            aria-selected={session.selection.has(o.id)}
            className={`${session.selection.has(o.id) ? 'selected' : ''} ${o.visible ? '' : 'hidden-object'}`}
            onClick={(e) => session.select([o.id], e.shiftKey ? 'toggle' : 'replace')}
            onDoubleClick={() => onRename(o.id)}
            onContextMenu={(e) => {
              e.preventDefault();
              if (!session.selection.has(o.id)) session.select([o.id]);
              app.showPopup(o.name, CONTEXT_MENUS.object, { x: e.clientX, y: e.clientY });
            }}
          >
            <span className="type">{o.type}</span>{' '}
            {renaming === o.id ? <RenameField session={session} object={o} onDone={() => onRename(null)} /> : o.name}
          </li>
        ))}
      </ul>
    </section>
  );
}

/**
 * The name of an object being typed, in its row of the outliner: Enter renames it (one undo step), Escape leaves it; a
 * name that cannot be (empty, too long) is refused with the reason, and the field stays for another try.
 */
function RenameField({ session, object, onDone }: { session: EditorSession; object: SceneObject; onDone: () => void }) {
  const [problem, setProblem] = useState<string | null>(null);
  return (
    <span className="rename">
      <input
        aria-label={`Rename ${object.name}`}
        defaultValue={object.name}
        autoFocus
        onFocus={(e) => e.currentTarget.select()}
        onBlur={onDone}
        onKeyDown={(e) => {
          e.stopPropagation();
          if (e.key === 'Escape') onDone();
          if (e.key !== 'Enter') return;
          const refused = session.rename(object.id, e.currentTarget.value);
          if (refused === null) onDone();
          else setProblem(`Not renamed: ${refused}.`);
        }}
      />
      {problem && (
        <span role="alert" className="error-message">
          {problem}
        </span>
      )}
    </span>
  );
}

function Properties({ session, object }: { session: EditorSession; object: SceneObject }) {
  const set = (properties: Partial<ObjectProperties>, label: string) => {
    try {
      session.execute(new SetObjectPropertiesCommand(object.id, properties, label));
    } catch (error) {
      window.alert(String((error as Error).message));
    }
  };
  const { r, g, b } = object.color;
  const locators = session.scene.objects.filter((o) => o.type === 'Locator');
  return (
    <section aria-label="Properties">
      <h2>
        {object.type} <span className="id">#{object.id}</span>
      </h2>
      <label className="row">
        <span>Name</span>
        <input
          aria-label="Name"
          key={`name-${object.id}-${object.name}`}
          defaultValue={object.name}
          onBlur={(e) => e.target.value !== object.name && set({ name: e.target.value }, 'Rename')}
          onKeyDown={(e) => {
            if (e.key === 'Enter') e.currentTarget.blur();
            e.stopPropagation();
          }}
        />
      </label>
      <label className="row">
        <span>Colour</span>
        <input
          type="color"
          aria-label="Colour"
          value={toHex({ r, g, b })}
          onChange={(e) => set({ color: fromHex(e.target.value) }, 'Set colour')}
        />
      </label>
      <label className="row">
        <span>Visible</span>
        <input type="checkbox" aria-label="Visible" checked={object.visible} onChange={(e) => set({ visible: e.target.checked }, 'Set visibility')} />
      </label>
      {object.type === 'Camera' && (
        <label className="row">
          <span>Target</span>
          <select
            aria-label="Target"
            value={object.target ?? ''}
            onChange={(e) => set({ target: e.target.value === '' ? null : Number(e.target.value) }, 'Set target')}
          >
            <option value="">none</option>
            {locators.map((l) => (
              <option key={l.id} value={l.id}>
                {l.name}
              </option>
            ))}
          </select>
        </label>
      )}
      {VECTORS.map((v) =>
        v.first === 0 || object.usesRotationAndScale ? <VectorRow key={v.name} session={session} object={object} {...v} /> : null,
      )}
      {object.usesRotationAndScale && (
        <>
          <label className="row">
            <span>Rotation order</span>
            <select
              aria-label="Rotation order"
              value={object.rotationOrder}
              onChange={(e) => set({ rotationOrder: e.target.value as RotationOrder }, 'Set rotation order')}
            >
              {ROTATION_ORDERS.map((o) => (
                <option key={o}>{o}</option>
              ))}
            </select>
          </label>
          <PivotRow object={object} set={(pivot) => set({ pivot }, 'Set pivot')} />
        </>
      )}
    </section>
  );
}

/** A vector's three channels, with a key button for all three. */
function VectorRow({ session, object, name, first, step }: { session: EditorSession; object: SceneObject; name: string; first: number; step: number }) {
  const channels = [first, first + 1, first + 2];
  // Follows playback: renders again when the frame has keys on all three channels or stops having them.
  const allKeyed = useFrameShown(session, () => channels.every((c) => session.channelState(object.id, c) === 'keyed'));
  return (
    <div className="vector" role="group" aria-label={name}>
      <div className="vector-head">
        <span>{name}</span>
        <button
          type="button"
          className={`key-button ${allKeyed ? 'on' : ''}`}
          aria-label={allKeyed ? `Remove ${name} keys` : `Key ${name}`}
          aria-pressed={allKeyed}
          title={allKeyed ? `Remove the ${name} keys at this frame` : `Key ${name} X, Y and Z at this frame`}
          onClick={() => (allKeyed ? session.unkeyChannels(object.id, channels) : session.keyChannels(object.id, channels))}
        >
          ◆
        </button>
      </div>
      {channels.map((c, i) => (
        <ChannelRow key={c} session={session} object={object} channel={c} axis={AXES[i]!} label={`${name} ${AXES[i]}`} step={step} />
      ))}
    </div>
  );
}

/**
 * One channel's field and key button. It follows playback, and renders again only in the frames where its text or
 * its state (animated, on a key, changed) changes: a field whose text stays writes nothing to the page.
 */
function ChannelRow(props: { session: EditorSession; object: SceneObject; channel: number; axis: string; label: string; step: number }) {
  const { session, object, channel: c, axis, label, step } = props;
  const drag = useRef<EditDrag | null>(null);
  useFrameShown(session, () => `${fieldText(session.channelValue(object.id, c))} ${session.channelState(object.id, c)}`);
  const state = session.channelState(object.id, c);
  const keyed = state === 'keyed';
  return (
    <div className={`channel axis-${axis.toLowerCase()}`}>
      <span className="axis">{axis}</span>
      <NumberField
        label={label}
        value={session.channelValue(object.id, c)}
        state={state}
        step={step}
        onCommit={(value) => session.edit([{ id: object.id, channel: c, value }], `Set ${label}`)}
        onScrub={(value, phase) => {
          if (phase === 'start') {
            const edit = session.beginEdit(`Set ${label}`);
            // An undo in the middle of the scrub cancels it: the rest of the scrub changes nothing.
            edit.onCancel(() => (drag.current = null));
            drag.current = edit;
          } else if (phase === 'move') drag.current?.update([{ id: object.id, channel: c, value }]);
          else {
            drag.current?.commit();
            drag.current = null;
          }
        }}
      />
      <button
        type="button"
        className={`key-button small ${keyed ? 'on' : ''}`}
        aria-label={keyed ? `Remove key ${label}` : `Key ${label}`}
        aria-pressed={keyed}
        onClick={() => (keyed ? session.unkeyChannels(object.id, [c]) : session.keyChannels(object.id, [c]))}
      >
        ◆
      </button>
    </div>
  );
}

function PivotRow({ object, set }: { object: SceneObject; set: (pivot: Vec3) => void }) {
  const axes = ['x', 'y', 'z'] as const;
  return (
    <div className="vector" role="group" aria-label="Pivot">
      <div className="vector-head">
        <span>Pivot</span>
      </div>
      {axes.map((a, i) => (
        <div className={`channel axis-${a}`} key={a}>
          <span className="axis">{AXES[i]}</span>
          <NumberField label={`Pivot ${AXES[i]}`} value={object.pivot[a]} step={0.1} onCommit={(v) => set({ ...object.pivot, [a]: v })} />
        </div>
      ))}
    </div>
  );
}
