import { DEFAULT_CYCLES, createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { DEFAULT_TIME, Scene } from '../../src/core/Scene.js';
import { SceneObject, channelIndex } from '../../src/core/SceneObject.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { GraphSession } from '../../src/editor/GraphSession.js';
import { KeyEditing } from '../../src/editor/KeyEditing.js';

/** A cube whose height has the given keys (and cycles), selected, in a graph editor 800 × 300 pixels, at `fps`. */
export function cubeGraph(keys: Parameters<typeof createKeyframe>[], fps = 24, cyclic = false): GraphSession {
  const scene = new Scene();
  scene.setTime({ ...DEFAULT_TIME, framesPerSecond: fps });
  // Ids above the keys' (from 101): ids are unique across objects and keys.
  for (let i = 0; i < 200; i++) scene.allocateId();
  const id = scene.allocateId();
  const cube = new SceneObject(id, 'Cube');
  cube.channels[channelIndex('Cube', 'TRANSLATE_Y')] = createChannel('TRANSLATE_Y', keys.map((k) => createKeyframe(...k)), 'CONSTANT', cyclic ? DEFAULT_CYCLES : null);
  scene.insertObject(cube);
  const session = new EditorSession(scene, null);
  session.select([id]);
  const graph = new GraphSession(new KeyEditing(session));
  graph.view.width = 800;
  graph.view.height = 300;
  return graph;
}
