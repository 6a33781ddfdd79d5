/**
 * A plain three.js page that plays a scene file: read it with readScene, build it with createPlayer, and pose it
 * at the frame the clock says. It is shown as the scene's render settings say: through their camera, on their
 * background, with their antialiasing and shadows, as the editor renders it.
 *
 * Query parameters: `scene` (a URL; the desk lamp, a rig of three joints, by default), `frame` (show that frame and stop), `width` and
 * `height` (a fixed picture size instead of the window's).
 */
import { PerspectiveCamera, Scene, WebGLRenderer } from 'three';
import { readScene } from 'animation-playground';
import { CAMERA_LENS, backgroundColor, createLights, createPlayer, enableShadows, fitShadows, hasSceneLights, lightStage } from 'animation-playground/three';

const query = new URLSearchParams(location.search);
const url = query.get('scene') ?? new URL('../desk-lamp.apg.xml', import.meta.url).href;
const scene = readScene(await (await fetch(url)).text());

const player = createPlayer(scene);
const world = new Scene();
const settings = scene.render;
world.background = backgroundColor(settings.background);
const lights = createLights();
// A scene with lights of its own is lit by them, the stage only fills in.
lightStage(lights, hasSceneLights(scene));
world.add(player.root, ...lights);

// Through the scene's camera, or from above and in front when it has none.
const sceneCamera = player.camera();
const camera: PerspectiveCamera = sceneCamera ?? new PerspectiveCamera(CAMERA_LENS.fov, 1, CAMERA_LENS.near, CAMERA_LENS.far);
if (!sceneCamera) {
  camera.position.set(8, 6, 10);
  camera.lookAt(0, 0, 0);
}

const renderer = new WebGLRenderer({ antialias: settings.antialias });
enableShadows(renderer, settings.shadows);
renderer.setPixelRatio(query.has('width') ? 1 : devicePixelRatio);
document.body.append(renderer.domElement);
const resize = () => {
  const width = Number(query.get('width') ?? innerWidth);
  const height = Number(query.get('height') ?? innerHeight);
  renderer.setSize(width, height);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
};
addEventListener('resize', resize);
resize();

const { frameStart, frameEnd, framesPerSecond } = scene.time;
if (query.has('frame')) {
  player.setFrame(Number(query.get('frame')));
  fitShadows(lights, world);
  renderer.render(world, camera);
  document.body.dataset.ready = 'true';
} else {
  // Loop the scene's range in real time.
  const length = frameEnd - frameStart + 1;
  renderer.setAnimationLoop((milliseconds) => {
    player.setFrame(frameStart + ((milliseconds / 1000) * framesPerSecond) % length);
    fitShadows(lights, world);
    renderer.render(world, camera);
  });
}
