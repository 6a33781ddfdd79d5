import { memo } from 'react';
import { channelColour } from '../graph/drawGraph.js';
import { type GraphSession, channelName } from '../../editor/GraphSession.js';
import { propertyChannels, shownProperties } from '../../editor/shownProperties.js';

/** What the channel list shows; it draws again only when this changes, not on every drag update of the keys. */
export function channelListSignature(graph: GraphSession): string {
  const objects = graph.objects().map((o) => `${o.id}:${o.name}:${o.rotationMode}:${o.channels.map((c) => (c.keyCount > 0 ? 1 : 0)).join('')}`);
  return `${graph.version}|${objects.join(',')}`;
}

/**
 * The graph editor's tool toggles and channel list: the selected objects' channels grouped by property (those of
 * the rotation mode in use, shownProperties), each with its visibility and lock toggle. A click on a channel shows it alone, Shift+click shows
 * or hides it; the last one clicked is the active channel.
 */
export const GraphChannelList = memo(
  function GraphChannelList({ graph }: { graph: GraphSession; signature: string }) {
    const objects = graph.objects();
    return (
      <div className="graph-channels">
        <div className="graph-tools" role="toolbar" aria-label="Graph tools">
          <label title="Key frames snap to whole frames">
            <input type="checkbox" checked={graph.keys.snap} onChange={(e) => graph.keys.setSnap(e.target.checked)} aria-label="Snap to frames" /> Snap
          </label>
          <label title="Handles drawn at a third of their length">
            <input type="checkbox" checked={graph.thirds} onChange={(e) => graph.set('thirds', e.target.checked)} aria-label="Handles at a third" /> ⅓
          </label>
          <label title="Each curve scaled to -1..1">
            <input type="checkbox" checked={graph.normalised} onChange={(e) => graph.set('normalised', e.target.checked)} aria-label="Normalised view" /> Norm
          </label>
          <label title="Each curve drawn as its speed, value per second (read-only)">
            <input type="checkbox" checked={graph.speed} onChange={(e) => graph.set('speed', e.target.checked)} aria-label="Speed view" /> Speed
          </label>
        </div>
        {/* The tree holds the channels alone: a group per object, an item per channel with its two toggles. */}
        <div role="tree" aria-label="Channels" aria-multiselectable="true">
          {objects.map((o) => (
            <div key={o.id} role="group" aria-label={o.name}>
              <div className="graph-object">{o.name}</div>
              {shownProperties(o).map((property) =>
                propertyChannels(o, property).map((channel) => {
                  const slot = o.slots[channel]!;
                  const name = channelName(o.id, channel);
                  const label = `${o.name} ${slot.label}`;
                  const shownNow = !graph.hidden.has(name);
                  const locked = graph.locked.has(name);
                  const keyed = o.channels[channel]!.keyCount > 0;
                  const showOnly = (e: React.MouseEvent | React.KeyboardEvent) => graph.toggleShown(name, !e.shiftKey);
                  return (
                    <div
                      key={name}
                      role="treeitem"
                      aria-selected={shownNow}
                      aria-label={label}
                      tabIndex={0}
                      className={`graph-channel${graph.active === name ? ' active' : ''}${keyed ? '' : ' unkeyed'}`}
                      title="Click: show only this channel; Shift+click: show or hide it"
                      onClick={showOnly}
                      onKeyDown={(e) => {
                        if (e.target !== e.currentTarget || (e.key !== 'Enter' && e.key !== ' ')) return;
                        e.preventDefault();
                        showOnly(e);
                      }}
                    >
                      <button
                        type="button"
                        className={`eye${shownNow ? '' : ' off'}`}
                        aria-label={`Show ${label}`}
                        aria-pressed={shownNow}
                        title="Show or hide the curve"
                        onClick={(e) => {
                          e.stopPropagation();
                          graph.toggleShown(name, false);
                        }}
                      >
                        ◉
                      </button>
                      <button
                        type="button"
                        className={`lock${locked ? ' on' : ''}`}
                        aria-label={`Lock ${label}`}
                        aria-pressed={locked}
                        title="Lock: the curve shows but its keys cannot be edited"
                        onClick={(e) => {
                          e.stopPropagation();
                          graph.toggleLocked(name);
                        }}
                      >
                        <LockIcon locked={locked} />
                      </button>
                      <span className={`name${shownNow ? '' : ' off'}`}>
                        {slot.component === 0 ? property.label : ''}{' '}
                        <span style={{ color: channelColour(slot) }}>{property.components[slot.component]}</span>
                      </span>
                    </div>
                  );
                }),
              )}
            </div>
          ))}
        </div>
      </div>
    );
  },
  (before, after) => before.signature === after.signature,
);

function LockIcon({ locked }: { locked: boolean }) {
  return (
    <svg width="10" height="12" viewBox="0 0 10 12" aria-hidden="true">
      <rect x="1" y="5" width="8" height="6" rx="1" fill="currentColor" />
      <path d={locked ? 'M3 5V3.5a2 2 0 0 1 4 0V5' : 'M3 5V3.5a2 2 0 0 1 4 0V2.5'} stroke="currentColor" fill="none" strokeWidth="1.4" />
    </svg>
  );
}

