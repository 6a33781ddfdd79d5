import { Fragment, useRef, useState } from 'react';
import { SetObjectPropertiesCommand } from '../../core/commands/ObjectCommands.js';
import { SceneError } from '../../core/Scene.js';
import { sentence } from '../../editor/Notices.js';
import { childrenByParent, descendants } from '../../core/hierarchy.js';
import { kind } from '../../core/kinds.js';
import { DEFAULT_FOLLOW, FORWARD_AXES, type FollowPath, type ForwardAxis, UP_AXES, type UpAxis, sameAxis } from '../../core/path/FollowPath.js';
import { PathSpline } from '../../core/path/PathSpline.js';
import { type PropertyDefinition, clampToProperty } from '../../core/properties.js';
import type { ObjectProperties, SceneObject } from '../../core/SceneObject.js';
import { ROTATION_MODES, type RotationMode, type Vec3 } from '../../core/types.js';
import { type AppContext, CONTEXT_MENUS, tryEdit } from '../../editor/actions.js';
import type { EditDrag } from '../../editor/EditDrag.js';
import type { EditorSession } from '../../editor/EditorSession.js';
import { propertyChannels, shownProperties } from '../../editor/shownProperties.js';
import { NumberField, fieldText } from './NumberField.js';
import { Refusal } from './Refusal.js';
import { useFrameShown, useSession } from './useSession.js';
import { fromHex, toHex } from '../hexColor.js';

const AXES = ['X', 'Y', 'Z'] as const;

/**
 * The outliner and the properties of the active object, with a key button per channel and per property. `renaming` is
 * the object whose name is typed in its row (F2 or a double-click); `onRename` starts that, or ends it with null.
 */
export function ObjectPanel({ app, renaming, onRename }: { app: AppContext; renaming: number | null; onRename: (id: number | null) => void }) {
  const { session } = app;
  useSession(session);
  const active = session.selection.active === null ? undefined : session.scene.object(session.selection.active);
  return (
    <aside className="panel" aria-label="Object panel">
      <Outliner app={app} renaming={renaming} onRename={onRename} />
      {active ? <Properties app={app} object={active} /> : <p className="hint">Select an object to edit it.</p>}
    </aside>
  );
}

/**
 * The objects as a tree: each under its parent, indented, with a button to collapse or expand what is below it. A row
 * dragged onto another is parented to it keeping where it is (Ctrl+P → Keep Transform), with the other selected
 * rows when it is one of them; dropped onto the list's empty space, it leaves its parent keeping where it is.
 */
function Outliner({ app, renaming, onRename }: { app: AppContext; renaming: number | null; onRename: (id: number | null) => void }) {
  const { session } = app;
  const [collapsed, setCollapsed] = useState<ReadonlySet<number>>(new Set());
  const dragged = useRef<number[] | null>(null);
  const rows = treeRows(session.scene.objects, collapsed);
  const toggle = (id: number) => {
    const next = new Set(collapsed);
    if (!next.delete(id)) next.add(id);
    setCollapsed(next);
  };
  return (
    <section>
      <h2>Objects</h2>
      <ul
        className="outliner"
        role="tree"
        aria-label="Objects"
        aria-multiselectable="true"
        onDragOver={(e) => e.preventDefault()}
        onDrop={(e) => {
          // On the list, not on a row: to the top of the scene.
          e.preventDefault();
          const ids = dragged.current?.filter((id) => session.scene.object(id)?.parent != null) ?? [];
          dragged.current = null;
          if (ids.length > 0) tryEdit(app, 'Parent not cleared', () => session.clearParent(ids, 'keep-transform'));
        }}
      >
        {rows.map(({ object: o, depth, children }) => (
          <li
            key={o.id}
            role="treeitem"
            aria-level={depth + 1}
            aria-expanded={children > 0 ? !collapsed.has(o.id) : undefined}
            aria-selected={session.selection.has(o.id)}
            className={`${session.selection.has(o.id) ? 'selected' : ''} ${o.visible ? '' : 'hidden-object'}`}
            style={{ paddingLeft: `${6 + depth * 14}px` }}
            draggable={renaming !== o.id}
            onDragStart={(e) => {
              dragged.current = session.selection.has(o.id) ? [...session.selection.all] : [o.id];
              e.dataTransfer.effectAllowed = 'move';
              e.dataTransfer.setData('text/plain', o.name);
            }}
            onDragOver={(e) => e.preventDefault()}
            onDrop={(e) => {
              e.preventDefault();
              e.stopPropagation();
              const ids = dragged.current?.filter((id) => id !== o.id) ?? [];
              dragged.current = null;
              if (ids.length > 0) tryEdit(app, 'Not parented', () => session.parent(ids, o.id, 'keep-transform'));
            }}
            onClick={(e) => session.select([o.id], e.shiftKey ? 'toggle' : 'replace')}
            onDoubleClick={() => onRename(o.id)}
            onContextMenu={(e) => {
              e.preventDefault();
              if (!session.selection.has(o.id)) session.select([o.id]);
              app.showPopup(o.name, CONTEXT_MENUS.object, { x: e.clientX, y: e.clientY });
            }}
          >
            {children > 0 ? (
              <button
                type="button"
                className="disclosure"
                aria-label={`${collapsed.has(o.id) ? 'Expand' : 'Collapse'} ${o.name}`}
                onClick={(e) => {
                  e.stopPropagation();
                  toggle(o.id);
                }}
              >
                {collapsed.has(o.id) ? '▸' : '▾'}
              </button>
            ) : (
              <span className="disclosure" />
            )}
            <span className="type">{kind(o.type).label}</span>{' '}
            {renaming === o.id ? <RenameField session={session} object={o} onDone={() => onRename(null)} /> : o.name}
          </li>
        ))}
      </ul>
    </section>
  );
}

/** The rows of the tree, depth first, children in the scene's order; nothing below a collapsed row. */
function treeRows(objects: readonly SceneObject[], collapsed: ReadonlySet<number>): { object: SceneObject; depth: number; children: number }[] {
  const children = childrenByParent(objects);
  const rows: { object: SceneObject; depth: number; children: number }[] = [];
  const visit = (object: SceneObject, depth: number) => {
    const below = children.get(object.id) ?? [];
    rows.push({ object, depth, children: below.length });
    if (!collapsed.has(object.id)) for (const child of below) visit(child, depth + 1);
  };
  for (const object of objects) if (object.parent === null) visit(object, 0);
  return rows;
}

/**
 * The name of an object being typed, in its row of the outliner: Enter renames it (one undo step), Escape leaves it; a
 * name that cannot be (empty, too long) is refused with the reason, and the field stays for another try.
 */
function RenameField({ session, object, onDone }: { session: EditorSession; object: SceneObject; onDone: () => void }) {
  const done = () => {
    session.notices.clear('rename');
    onDone();
  };
  return (
    <span className="rename">
      <input
        aria-label={`Rename ${object.name}`}
        defaultValue={object.name}
        autoFocus
        onFocus={(e) => e.currentTarget.select()}
        onBlur={done}
        onKeyDown={(e) => {
          e.stopPropagation();
          if (e.key === 'Escape') done();
          if (e.key !== 'Enter') return;
          try {
            session.rename(object.id, e.currentTarget.value);
            done();
          } catch (error) {
            if (!(error instanceof SceneError)) throw error;
            session.notices.refuse('rename', `Not renamed: ${error.message}.`);
          }
        }}
      />
      <Refusal notices={session.notices} source="rename" inline />
    </span>
  );
}

/**
 * The active object's properties: its name, visibility and target, then a field per channel of each property its
 * kind has (kinds.ts), labelled, stepped and bounded as the registry says (properties.ts). Of the two rotation
 * properties the panel shows the one the rotation mode uses (and the other while it has keys).
 */
function Properties({ app, object }: { app: AppContext; object: SceneObject }) {
  const { session } = app;
  const set = (properties: Partial<ObjectProperties>, label: string) => {
    try {
      session.execute(new SetObjectPropertiesCommand(object.id, properties, label));
    } catch (error) {
      if (!(error instanceof SceneError)) throw error;
      session.notices.sayError('Not changed', sentence(error.message));
    }
  };
  const { label, aims } = kind(object.type);
  const targets = session.scene.objects.filter((o) => kind(o.type).canBeTarget);
  const properties = shownProperties(object);
  // The mode goes with the first rotation property shown, which it decides between.
  const firstRotation = properties.find((p) => p.name === 'rotation' || p.name === 'quaternion');
  return (
    <section aria-label="Properties">
      <h2>
        {label} <span className="id">#{object.id}</span>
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
        <span>Visible</span>
        <input type="checkbox" aria-label="Visible" checked={object.visible} onChange={(e) => set({ visible: e.target.checked }, 'Set visibility')} />
      </label>
      <ParentRow app={app} object={object} />
      {aims && (
        <label className="row">
          <span>Target</span>
          <select
            aria-label="Target"
            value={object.target ?? ''}
            onChange={(e) => set({ target: e.target.value === '' ? null : Number(e.target.value) }, 'Set target')}
          >
            <option value="">none</option>
            {targets.map((l) => (
              <option key={l.id} value={l.id}>
                {l.name}
              </option>
            ))}
          </select>
        </label>
      )}
      {kind(object.type).follows && <FollowPathRows object={object} set={set} paths={session.scene.objects.filter((o) => kind(o.type).isPath)} />}
      {object.spline !== null && <SplineRows spline={object.spline} set={set} />}
      {properties.map((property) => (
        <Fragment key={property.name}>
          {property === firstRotation && <RotationModeRow session={session} object={object} />}
          {property.name === 'color' ? (
            <ColourRow session={session} object={object} property={property} />
          ) : (
            <PropertyRows session={session} object={object} property={property} />
          )}
        </Fragment>
      ))}
      {/* Only a shape turns about a pivot of its own; the other kinds stand at theirs (kinds.ts). */}
      {kind(object.type).pivot && (
        <PivotRow object={object} set={(pivot) => set({ pivot }, 'Set pivot')} />
      )}
    </section>
  );
}

/**
 * The path the object follows and how (FollowPath.ts): none, or a Path with an offset along it and, when it turns
 * along the path, the axes it points forward and holds up. Its distance and bank are properties of their own, keyed
 * as any other (shownProperties shows them while it follows a path).
 */
function FollowPathRows({ object, set, paths }: { object: SceneObject; set: (p: Partial<ObjectProperties>, label: string) => void; paths: readonly SceneObject[] }) {
  const follow = object.follow;
  const change = (settings: Partial<FollowPath>, label: string) => follow && set({ follow: { ...follow, ...settings } }, label);
  return (
    <>
      <label className="row">
        <span>Follow path</span>
        <select
          aria-label="Follow path"
          value={follow?.path ?? ''}
          onChange={(e) => {
            const value = e.target.value;
            set({ follow: value === '' ? null : { ...DEFAULT_FOLLOW, ...follow, path: Number(value) } }, value === '' ? 'Stop following path' : 'Follow path');
          }}
        >
          <option value="">none</option>
          {paths.map((p) => (
            <option key={p.id} value={p.id}>
              {p.name}
            </option>
          ))}
        </select>
      </label>
      {follow && (
        <>
          <label className="row">
            <span>Path offset</span>
            <NumberField label="Path offset" value={follow.offset} step={0.1} onCommit={(offset) => change({ offset }, 'Set path offset')} />
          </label>
          <label className="row">
            <span>Follow curve</span>
            <input type="checkbox" aria-label="Follow curve" checked={follow.orient} onChange={(e) => change({ orient: e.target.checked }, 'Set follow curve')} />
          </label>
          {follow.orient && (
            <>
              <label className="row">
                <span>Forward axis</span>
                <select aria-label="Forward axis" value={follow.forward} onChange={(e) => change({ forward: e.target.value as ForwardAxis }, 'Set forward axis')}>
                  {FORWARD_AXES.filter((a) => !sameAxis(a, follow.up)).map((a) => (
                    <option key={a} value={a}>
                      {a}
                    </option>
                  ))}
                </select>
              </label>
              <label className="row">
                <span>Up axis</span>
                <select aria-label="Up axis" value={follow.up} onChange={(e) => change({ up: e.target.value as UpAxis }, 'Set up axis')}>
                  {UP_AXES.filter((a) => !sameAxis(follow.forward, a)).map((a) => (
                    <option key={a} value={a}>
                      {a}
                    </option>
                  ))}
                </select>
              </label>
            </>
          )}
        </>
      )}
    </>
  );
}

/** A path's spline: how many points it has and whether it closes. */
function SplineRows({ spline, set }: { spline: PathSpline; set: (p: Partial<ObjectProperties>, label: string) => void }) {
  return (
    <>
      <div className="row">
        <span>Points</span>
        <output aria-label="Points">{spline.pointCount}</output>
      </div>
      <label className="row">
        <span>Closed</span>
        <input
          type="checkbox"
          aria-label="Closed"
          checked={spline.closed}
          onChange={(e) => set({ spline: new PathSpline(spline.points(), e.target.checked) }, e.target.checked ? 'Close path' : 'Open path')}
        />
      </label>
    </>
  );
}

/**
 * The object's parent: any object but itself and those below it. A change keeps the object where it is (Keep
 * Transform, or Clear and Keep Transformation for none), one undo step.
 */
function ParentRow({ app, object }: { app: AppContext; object: SceneObject }) {
  const { session } = app;
  const below = new Set(descendants(session.scene.objects, [object.id]));
  const candidates = session.scene.objects.filter((o) => o.id !== object.id && !below.has(o.id));
  return (
    <label className="row">
      <span>Parent</span>
      <select
        aria-label="Parent"
        value={object.parent ?? ''}
        onChange={(e) => {
          const value = e.target.value;
          tryEdit(app, 'Not parented', () => (value === '' ? session.clearParent([object.id], 'keep-transform') : session.parent([object.id], Number(value), 'keep-transform')));
        }}
      >
        <option value="">none</option>
        {candidates.map((o) => (
          <option key={o.id} value={o.id}>
            {o.name}
          </option>
        ))}
      </select>
    </label>
  );
}

/** The rotation mode: an Euler order or the quaternion; a change keeps the pose at the current frame (one undo step). */
function RotationModeRow({ session, object }: { session: EditorSession; object: SceneObject }) {
  return (
    <label className="row">
      <span>Rotation mode</span>
      <select
        aria-label="Rotation mode"
        value={object.rotationMode}
        onChange={(e) => session.setRotationMode(object.id, e.target.value as RotationMode)}
      >
        {ROTATION_MODES.map((mode) => (
          <option key={mode} value={mode}>
            {mode === 'QUATERNION' ? 'Quaternion (WXYZ)' : `${mode} Euler`}
          </option>
        ))}
      </select>
    </label>
  );
}

/** As the panel names a property: its label, and its unit where it has one. */
function heading(property: PropertyDefinition): string {
  return property.unit === '' ? property.label : `${property.label} (${property.unit})`;
}

/** A property's channels, with a key button for all of them when it has several. */
function PropertyRows({ session, object, property }: { session: EditorSession; object: SceneObject; property: PropertyDefinition }) {
  const channels = propertyChannels(object, property);
  const name = property.label;
  const several = channels.length > 1;
  // Follows playback: renders again when the frame has keys on all channels or stops having them.
  const allKeyed = useFrameShown(session, () => channels.every((c) => session.channelState(object.id, c) === 'keyed'));
  return (
    <div className="vector" role="group" aria-label={name}>
      <div className="vector-head">
        <span>{heading(property)}</span>
        {several && (
          <button
            type="button"
            className={`key-button ${allKeyed ? 'on' : ''}`}
            aria-label={allKeyed ? `Remove ${name} keys` : `Key ${name}`}
            aria-pressed={allKeyed}
            title={allKeyed ? `Remove the ${name} keys at this frame` : `Key ${property.components.join(', ')} of ${name} at this frame`}
            onClick={() => (allKeyed ? session.unkeyChannels(object.id, channels) : session.keyChannels(object.id, channels))}
          >
            ◆
          </button>
        )}
      </div>
      {channels.map((c) => (
        <ChannelRow key={c} session={session} object={object} channel={c} property={property} />
      ))}
    </div>
  );
}

/**
 * One channel's field and key button. It follows playback, and renders again only in the frames where its text or
 * its state (animated, on a key, changed) changes: a field whose text stays writes nothing to the page. A value
 * beyond the property's bounds is taken as the bound.
 */
function ChannelRow(props: { session: EditorSession; object: SceneObject; channel: number; property: PropertyDefinition }) {
  const { session, object, channel: c, property } = props;
  const slot = object.slots[c]!;
  const { label } = slot;
  const axis = property.components[slot.component]!;
  const drag = useRef<EditDrag | null>(null);
  useFrameShown(session, () => `${fieldText(session.channelValue(object.id, c))} ${session.channelState(object.id, c)}`);
  const state = session.channelState(object.id, c);
  const keyed = state === 'keyed';
  const edit = (value: number) => [{ id: object.id, channel: c, value: clampToProperty(property, value) }];
  return (
    <div className={`channel axis-${axis.toLowerCase()}`}>
      <span className="axis">{axis}</span>
      <NumberField
        label={label}
        value={session.channelValue(object.id, c)}
        state={state}
        step={property.step}
        onCommit={(value) => session.edit(edit(value), `Set ${label}`)}
        onScrub={(value, phase) => {
          if (phase === 'start') {
            const begun = session.beginEdit(`Set ${label}`);
            // An undo in the middle of the scrub cancels it: the rest of the scrub changes nothing.
            begun.onCancel(() => (drag.current = null));
            drag.current = begun;
          } else if (phase === 'move') drag.current?.update(edit(value));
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

/**
 * The colour as a colour picker showing it at the current frame, with a key button for its three channels. A
 * change is an edit of the three as the keying policy has it (keys with auto-key on).
 */
function ColourRow({ session, object, property }: { session: EditorSession; object: SceneObject; property: PropertyDefinition }) {
  const channels = propertyChannels(object, property);
  const states = () => channels.map((c) => session.channelState(object.id, c));
  // Follows playback: renders again when the colour shown or the channels' states change.
  useFrameShown(session, () => `${channels.map((c) => session.channelValue(object.id, c)).join()} ${states().join()}`);
  const [r, g, b] = channels.map((c) => clampToProperty(property, session.channelValue(object.id, c)));
  const all = states();
  const allKeyed = all.every((s) => s === 'keyed');
  // One mark for the three, as a field's: changed before keyed (all three), keyed before animated.
  const state = all.includes('changed') ? 'changed' : allKeyed ? 'keyed' : all.some((s) => s !== 'static') ? 'animated' : 'static';
  const name = property.label;
  return (
    <div className="vector" role="group" aria-label={name}>
      <div className="vector-head">
        <span>{heading(property)}</span>
      </div>
      <div className="channel colour">
        <span className="axis" />
        <span className={`colour-field state-${state}`} data-state={state}>
          <input
            type="color"
            aria-label={name}
            value={toHex({ r: r!, g: g!, b: b! })}
            onChange={(e) => {
              const colour = fromHex(e.target.value);
              const values = [colour.r, colour.g, colour.b];
              session.edit(
                channels.map((channel, i) => ({ id: object.id, channel, value: values[i]! })),
                `Set ${name}`,
              );
            }}
          />
        </span>
        <button
          type="button"
          className={`key-button small ${allKeyed ? 'on' : ''}`}
          aria-label={allKeyed ? `Remove ${name} keys` : `Key ${name}`}
          aria-pressed={allKeyed}
          title={allKeyed ? `Remove the ${name} keys at this frame` : `Key ${name} at this frame`}
          onClick={() => (allKeyed ? session.unkeyChannels(object.id, channels) : session.keyChannels(object.id, channels))}
        >
          ◆
        </button>
      </div>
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
