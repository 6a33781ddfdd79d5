import { channelIndex } from '../core/SceneObject.js';
import { CHANNEL_TYPES, type ChannelType } from '../core/types.js';
import { writeScene } from '../io/writeScene.js';
import type { UiContext } from './UiContext.js';
import { type Autosave, autosaveText, autosaves } from './autosave.js';
import { drawDopeSheet } from './dopesheet/drawDopeSheet.js';
import { drawGraph } from './graph/drawGraph.js';
import type { VideoExportRun, VideoTarget } from './exportVideo.js';

/**
 * `window.playground`: a small scripting handle on the running editor, for tests and for users who script it
 * from the console. Everything goes through the same session and commands as the mouse.
 */
export interface PlaygroundHandle {
  /** The open scene as a file. */
  getSceneXML(): string;
  /** Opens scene text; returns false (and shows the error) when it cannot be read, keeping the open scene. */
  loadSceneXML(text: string, name?: string): boolean;
  setFrame(frame: number): void;
  getFrame(): number;
  selectedIds(): number[];
  select(ids: number[]): void;
  /** A channel's value at a frame, as the Evaluator gives it (without unkeyed changes). */
  evaluate(id: number, channel: ChannelType, frame: number): number;
  /** The value a channel shows now, with unkeyed changes. */
  shownValue(id: number, channel: ChannelType): number;
  /** An object's world matrix as shown now (16 numbers, column-major): the world pose, with unkeyed changes. */
  worldMatrix(id: number): number[];
  /** Where an object's pivot is on screen, in page pixels. */
  screenPosition(id: number): { x: number; y: number } | null;
  /** Where to grab a handle of the manipulator ('X', 'Y', 'Z'), in page pixels; null when none is shown. */
  handlePosition(axis: string): { x: number; y: number } | null;
  /** Where a point or handle of the path in edit mode is drawn, in page pixels; null outside edit mode. */
  pathPartPosition(point: number, part: 'position' | 'handleIn' | 'handleOut'): { x: number; y: number } | null;
  /** Where the dot of an object's key on a frame is drawn on its motion path, in page pixels; null when not shown. */
  motionPathKeyPosition(id: number, frame: number): { x: number; y: number } | null;
  isModified(): boolean;
  isPlaying(): boolean;
  /** Milliseconds of the last viewport frame: evaluation plus update, and rendering. */
  frameTiming(): { update: number; render: number };
  /** Writes the autosave now and resolves when it is stored; the newest autosave's scene file. */
  autosaveNow(): Promise<void>;
  /** Resolves once the periodic autosave has stored the scene as it is now (without writing it sooner). */
  autosaveSettled(): Promise<void>;
  newestAutosave(): Promise<string | null>;
  /** Resolves when the start-up look for unsaved work is done: whether it offered any back. */
  recoveryChecked(): Promise<boolean>;
  /** Ids of the selected keys: the graph editor's and the dope sheet's selection. */
  selectedKeys(): number[];
  selectKeys(ids: number[]): void;
  undo(): boolean;
  redo(): boolean;
  /** The name of the step Ctrl+Z would undo, or null. */
  undoLabel(): string | null;
  /**
   * Redraws the graph editor now and returns the milliseconds it took, rasterising included (a one-pixel read
   * forces the canvas to finish); -1 when it is closed.
   */
  redrawGraph(): number;
  /** The frames of a channel's keys, in order. */
  keyFrames(id: number, channel: ChannelType): number[];
  /** The tangents of a channel's key on a frame (derived ones too, which files leave out), or null without a key there. */
  keyTangents(id: number, channel: ChannelType, frame: number): { in: { x: number; y: number }; out: { x: number; y: number } } | null;
  /**
   * The labels of the dope sheet's rows from the top ("Summary", "Ball", "Ball Translate", "Ball Translate Y",
   * "Camera Focal Length").
   */
  dopeSheetRows(): string[];
  /** Where a row's diamond on a frame is drawn, in page pixels; null when the dope sheet or the row is not shown. */
  dopeSheetPoint(row: string, frame: number): { x: number; y: number } | null;
  /** As redrawGraph, for the dope sheet. */
  redrawDopeSheet(): number;
  /** Every channel name; an object has those of its kind (kindChannels). */
  channels: readonly ChannelType[];
  /**
   * Renders frames into a video written into `run.target`, a WritableStream of `{ type: 'write', data, position }`
   * chunks (see VideoTarget in exportVideo.ts): for scripts that take the video out of the page, as a command-line
   * renderer does. Resolves when the video is complete and the stream closed.
   */
  exportVideo(run: VideoExportRun<Exclude<VideoTarget, 'memory'>>): Promise<void>;
}

export function installAutomation(app: UiContext, autosave: Autosave, recoveryChecked: Promise<boolean>): PlaygroundHandle {
  const { session } = app;
  const handle: PlaygroundHandle = {
    getSceneXML: () => writeScene(session.scene),
    loadSceneXML: (text, name = 'script.apg.xml') => app.files.openText(text, name),
    setFrame: (frame) => session.setFrame(frame),
    getFrame: () => session.frame,
    selectedIds: () => [...session.selection.all],
    select: (ids) => session.select(ids),
    evaluate: (id, channel, frame) => session.evaluator.evaluateChannel(id, channel, frame),
    shownValue: (id, channel) => session.channelValue(id, channelIndex(session.scene.requireObject(id).type, channel)),
    worldMatrix: (id) => Array.from(session.pose().world(id)),
    screenPosition: (id) => app.viewport?.screenPosition(id) ?? null,
    handlePosition: (axis) => app.viewport?.handleScreenPosition(axis) ?? null,
    pathPartPosition: (point, part) => app.viewport?.pathEdit.partScreenPosition({ point, part }) ?? null,
    motionPathKeyPosition: (id, frame) => app.viewport?.motionPathKeys.keyScreenPosition(id, frame) ?? null,
    isModified: () => session.history.isModified,
    isPlaying: () => session.playing,
    frameTiming: () => ({ ...(app.viewport?.timing ?? { update: 0, render: 0 }) }),
    autosaveNow: () => autosave.saveNow(),
    autosaveSettled: () => autosave.settled(),
    recoveryChecked: () => recoveryChecked,
    newestAutosave: async () => {
      const newest = (await autosaves())[0];
      return newest ? autosaveText(newest) : null;
    },
    selectedKeys: () => [...app.graph.selection],
    selectKeys: (ids) => app.graph.select(ids, 'replace'),
    undo: () => session.history.undo(),
    redo: () => session.history.redo(),
    undoLabel: () => session.history.undoLabel ?? null,
    redrawGraph: () => {
      const canvas = document.querySelector<HTMLCanvasElement>('canvas.graph-canvas');
      if (!canvas) return -1;
      const start = performance.now();
      drawGraph(canvas, app.graph, app.graph.curves());
      canvas.getContext('2d')!.getImageData(0, 0, 1, 1);
      return performance.now() - start;
    },
    keyFrames: (id, channel) => session.scene.requireObject(id).channel(channel).keys.map((k) => k.frame),
    keyTangents: (id, channel, frame) => {
      const key = session.scene.requireObject(id).channel(channel).keys.find((k) => k.frame === frame);
      return key ? { in: { ...key.inTangent }, out: { ...key.outTangent } } : null;
    },
    dopeSheetRows: () => app.dopeSheet.rows().map((r) => r.label),
    dopeSheetPoint: (row, frame) => {
      const canvas = document.querySelector<HTMLCanvasElement>('canvas.dope-sheet-canvas');
      const index = app.dopeSheet.rows().findIndex((r) => r.label === row);
      if (!canvas || index < 0) return null;
      const rect = canvas.getBoundingClientRect();
      const v = app.dopeSheet.view;
      return { x: rect.left + v.x(frame), y: rect.top + v.rowTop(index) + v.rowHeight / 2 };
    },
    redrawDopeSheet: () => {
      const canvas = document.querySelector<HTMLCanvasElement>('canvas.dope-sheet-canvas');
      if (!canvas) return -1;
      const start = performance.now();
      drawDopeSheet(canvas, app.dopeSheet);
      canvas.getContext('2d')!.getImageData(0, 0, 1, 1);
      return performance.now() - start;
    },
    channels: CHANNEL_TYPES,
    exportVideo: async (run) => {
      if (!app.viewport) throw new Error('the viewport is not ready');
      const { exportVideo } = await import('./exportVideo.js');
      await exportVideo(app.viewport, run);
    },
  };
  (window as unknown as { playground: PlaygroundHandle }).playground = handle;
  return handle;
}
