import type { EditorSession } from '../../editor/EditorSession.js';
import { MIN_FRAME_SIZE, type StillRange } from '../stills.js';
import { renderCamera, sceneCameras } from '../../core/RenderSettings.js';

/** What the export dialogs ask first, as their fields hold it: frames, size, and a camera's id or 'view'. */
export interface StillRangeSettings {
  start: number;
  end: number;
  width: number;
  height: number;
  camera: string;
}

/** The visible frame range, 640 × 360, through the scene's first camera (the current view when it has none). */
/** The range shown in the timeline, with the size and camera of the scene's render settings (as the command line renders). */
export function initialStillRange(session: EditorSession): StillRangeSettings {
  const { width, height } = session.scene.render;
  const camera = renderCamera(session.scene);
  return { start: session.viewRange.start, end: session.viewRange.end, width, height, camera: camera === null ? 'view' : String(camera) };
}

export function stillRange({ start, end, width, height, camera }: StillRangeSettings): StillRange {
  return { start, end, width, height, cameraId: camera === 'view' ? null : Number(camera) };
}

/** The first rows of an export dialog: first and last frame, width, height and camera. */
export function StillRangeFields({
  session,
  value,
  onChange,
}: {
  session: EditorSession;
  value: StillRangeSettings;
  onChange: (value: StillRangeSettings) => void;
}) {
  const cameras = sceneCameras(session.scene);
  const number = (label: string, key: 'start' | 'end' | 'width' | 'height', min = -100000) => (
    <label className="row">
      <span>{label}</span>
      <input
        type="number"
        aria-label={label}
        value={Number.isNaN(value[key]) ? '' : value[key]}
        min={min}
        onChange={(e) => onChange({ ...value, [key]: e.target.value.trim() === '' ? NaN : Number(e.target.value) })}
      />
    </label>
  );
  return (
    <>
      {number('First frame', 'start')}
      {number('Last frame', 'end')}
      {number('Width', 'width', MIN_FRAME_SIZE)}
      {number('Height', 'height', MIN_FRAME_SIZE)}
      <label className="row">
        <span>Camera</span>
        <select aria-label="Camera" value={value.camera} onChange={(e) => onChange({ ...value, camera: e.target.value })}>
          {cameras.map((c) => (
            <option key={c.id} value={c.id}>
              {c.name}
            </option>
          ))}
          <option value="view">Current view</option>
        </select>
      </label>
    </>
  );
}
