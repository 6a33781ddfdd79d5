import { useState } from 'react';
import { MAX_RENDER_SIZE, MIN_RENDER_SIZE, type RenderSettings, renderSettingsProblem, sceneCameras } from '../../core/RenderSettings.js';
import { SetRenderCommand } from '../../core/commands/SetRenderCommand.js';
import { fromHex, toHex } from '../hexColor.js';
import type { UiContext } from '../UiContext.js';
import { Dialog } from './Dialog.js';

/**
 * Render → Render Settings: what frames, videos and the command-line renderer make of the scene. Saved with the
 * scene; OK applies the changes as one undo step.
 */
export function RenderSettingsDialog({ app, onClose }: { app: UiContext; onClose: () => void }) {
  const { session } = app;
  const cameras = sceneCameras(session.scene);
  const [settings, setSettings] = useState<RenderSettings>(session.scene.render);
  const [error, setError] = useState<string | null>(null);
  const change = (part: Partial<RenderSettings>) => setSettings((s) => ({ ...s, ...part }));
  const camera = settings.camera !== null && cameras.some((c) => c.id === settings.camera) ? String(settings.camera) : 'first';

  const apply = () => {
    const problem = renderSettingsProblem(settings);
    setError(problem === null ? null : `${problem[0]!.toUpperCase()}${problem.slice(1)}.`);
    if (problem !== null) return;
    const before = session.scene.render;
    const changed = (Object.keys(settings) as (keyof RenderSettings)[]).filter((k) => JSON.stringify(settings[k]) !== JSON.stringify(before[k]));
    if (changed.length > 0) session.execute(new SetRenderCommand(Object.fromEntries(changed.map((k) => [k, settings[k]]))));
    onClose();
  };

  const size = (label: string, key: 'width' | 'height') => (
    <label className="row">
      <span>{label}</span>
      <input
        type="number"
        aria-label={label}
        min={MIN_RENDER_SIZE}
        max={MAX_RENDER_SIZE}
        value={Number.isNaN(settings[key]) ? '' : settings[key]}
        onChange={(e) => change({ [key]: e.target.value.trim() === '' ? NaN : Number(e.target.value) })}
      />
    </label>
  );
  const flag = (label: string, key: 'antialias' | 'shadows' | 'helpers') => (
    <label className="row">
      <span>{label}</span>
      <input type="checkbox" aria-label={label} checked={settings[key]} onChange={(e) => change({ [key]: e.target.checked })} />
    </label>
  );

  return (
    <Dialog title="Render settings" onClose={onClose}>
      {size('Width', 'width')}
      {size('Height', 'height')}
      <label className="row">
        <span>Camera</span>
        <select aria-label="Camera" value={camera} onChange={(e) => change({ camera: e.target.value === 'first' ? null : Number(e.target.value) })}>
          <option value="first">First camera</option>
          {cameras.map((c) => (
            <option key={c.id} value={c.id}>
              {c.name}
            </option>
          ))}
        </select>
      </label>
      <label className="row">
        <span>Background</span>
        <input type="color" aria-label="Background" value={toHex(settings.background)} onChange={(e) => change({ background: fromHex(e.target.value) })} />
      </label>
      {flag('Antialiasing', 'antialias')}
      {flag('Shadows', 'shadows')}
      {flag('Show helpers', 'helpers')}
      {error && <p role="alert">{error}</p>}
      <div className="buttons">
        <button type="button" onClick={apply}>
          OK
        </button>
        <button type="button" onClick={onClose}>
          Cancel
        </button>
      </div>
    </Dialog>
  );
}
