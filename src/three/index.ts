/**
 * animation-playground/three: a scene as three.js objects, for any page that plays one (createPlayer), and as
 * glTF 2.0 (exportGltf). Read the scene with `readScene` from the main entry.
 */
export { createPlayer, type Player, type PlayerOptions } from './Player.js';
export { ObjectNode } from './ObjectNode.js';
export { LensCamera } from './LensCamera.js';
export type { KindParts } from './kindViews.js';
export { createLights, lightStage, hasSceneLights, fitShadows, enableShadows, backgroundColor, BACKGROUND } from './stage.js';
export { CAMERA_LENS } from './shapes.js';
export { exportGltf, GltfExportError, DEFAULT_TOLERANCE, type GltfExport, type GltfExportOptions } from './gltf/exportGltf.js';
