/** The animation core and file formats: everything that runs without a browser. */
export * from './core/types.js';
export { type Keyframe, createKeyframe, DEFAULT_HANDLE, DEFAULT_INTERPOLATION } from './core/Keyframe.js';
export { Channel, ChannelError, createChannel, keyIndexAtFrame, KEY_STRIDE, KeyField, DEFAULT_EXTRAPOLATION } from './core/Channel.js';
export { recalculateHandles } from './core/handles.js';
export { SceneObject, type ObjectProperties, channelIndex } from './core/SceneObject.js';
export { Scene, SceneError, type SceneTime, type SceneChange, DEFAULT_TIME } from './core/Scene.js';
export { Evaluator, endSlope } from './core/Evaluator.js';
export { History, Drag } from './core/History.js';
export { type Command, CompositeCommand } from './core/commands/Command.js';
export { ChannelCommand } from './core/commands/ChannelCommand.js';
export {
  CreateObjectCommand,
  DeleteObjectsCommand,
  DuplicateObjectsCommand,
  SetObjectPropertiesCommand,
} from './core/commands/ObjectCommands.js';
export { SetTimeCommand } from './core/commands/SetTimeCommand.js';
export { SetRenderCommand } from './core/commands/SetRenderCommand.js';
export {
  type RenderSettings,
  DEFAULT_RENDER,
  MIN_RENDER_SIZE,
  MAX_RENDER_SIZE,
  renderCamera,
  renderSettingsProblem,
} from './core/RenderSettings.js';
export {
  RetimeCommand,
  MoveKeysInTimeCommand,
  ScaleKeysInTimeCommand,
  InsertTimeCommand,
  ALL_OBJECTS,
  type KeySelection,
  type RetimeScope,
} from './core/commands/RetimeCommand.js';
export { ConvertFrameRateCommand } from './core/commands/ConvertFrameRateCommand.js';
export * as retime from './core/retime.js';
export * as keyEdits from './core/keyEdits.js';
export { readScene, readSceneBytes, type ReadOptions } from './io/readScene.js';
export { writeScene, writeSceneBytes } from './io/writeScene.js';
export { SceneFileError } from './io/SceneFileError.js';
export { FILE_VERSION, DEFAULT_MAX_BYTES, DEFAULT_MAX_OBJECTS, DEFAULT_MAX_KEYS } from './io/fileFormat.js';
export { MAX_FRAME, MAX_VALUE, MIN_SPAN, MAX_NAME_LENGTH } from './core/limits.js';
