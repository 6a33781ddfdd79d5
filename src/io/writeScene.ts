import { type Channel, DEFAULT_EXTRAPOLATION, KEY_STRIDE, KeyField, easingAt, handleAt, interpolationAt } from '../core/Channel.js';
import { kind, kindDefault } from '../core/kinds.js';
import { PROPERTIES, channelName } from '../core/properties.js';
import { DEFAULT_AMPLITUDE, DEFAULT_BACK, DEFAULT_PERIOD } from '../core/easing.js';
import { DEFAULT_EASING } from '../core/Keyframe.js';
import type { FollowPath } from '../core/path/FollowPath.js';
import type { PathSpline } from '../core/path/PathSpline.js';
import type { Scene } from '../core/Scene.js';
import type { SceneObject } from '../core/SceneObject.js';
import type { Vec3 } from '../core/types.js';
import { ByteWriter } from './ByteWriter.js';
import { FILE_VERSION, SEED_ELEMENTS } from './fileFormat.js';
import { formatNumber as n } from './formatNumber.js';

/**
 * Writes a scene as the seed's XML format (figure 28), completed and versioned. The output depends only on the
 * scene, and numbers are written in JavaScript's shortest round-trip form, so save → load → save is byte-identical.
 */
export function writeScene(scene: Scene): string {
  const chunks: string[] = [];
  writeSceneChunks(scene, (chunk) => chunks.push(chunk));
  return chunks.join('');
}

/** The file as UTF-8 bytes in one buffer. To save a large scene, stream writeSceneChunks instead. */
export function writeSceneBytes(scene: Scene): Uint8Array {
  let keys = 0;
  let points = 0;
  for (const o of scene.objects) {
    for (const c of o.channels) keys += c.keyCount;
    points += o.spline?.pointCount ?? 0;
  }
  // About what a key, a path's point and an object take, so that the buffer rarely has to grow (and copy).
  const bytes = new ByteWriter(1024 + scene.objects.length * 1600 + keys * 120 + points * 180);
  writeSceneChunks(scene, (chunk) => bytes.text(chunk));
  return bytes.bytes();
}

/**
 * The most characters a chunk of writeSceneChunks has: its keys and a path's points are emitted in runs that stop
 * once they pass KEY_RUN characters, a key or a point takes fewer than 500, and an object's head (its name at most
 * MAX_NAME_LENGTH characters, each escaped to at most six), with which the first run of its points begins, fewer
 * than 4,000.
 */
export const MAX_CHUNK_CHARACTERS = 1 << 15;
const KEY_RUN = 1 << 14;

/**
 * Emits the file in chunks of at most MAX_CHUNK_CHARACTERS, in order. The fastest way to save: each chunk can be
 * encoded into a small reused buffer and written out, and no string or buffer of the whole file, nor of one
 * channel, is ever built, which for hundreds of megabytes costs more than the writing itself (and a channel of
 * millions of keys would not fit in one JavaScript string).
 */
export function writeSceneChunks(scene: Scene, emit: (chunk: string) => void): void {
  for (const chunk of sceneChunks(scene)) emit(chunk);
}

/** The chunks of writeSceneChunks, one at a time as they are asked for: a save can wait between them. */
export function* sceneChunks(scene: Scene): Generator<string, void, undefined> {
  const { frameStart, frameEnd, framesPerSecond } = scene.time;
  yield `<?xml version="1.0" encoding="UTF-8"?>\n<AnimationPlaygroundFile Version="${FILE_VERSION}">\n  <Scene>\n` +
    `    <Time FrameStart="${n(frameStart)}" FrameEnd="${n(frameEnd)}" FrameCurrent="${n(scene.frameCurrent)}" FramesPerSecond="${n(framesPerSecond)}"/>\n` +
    renderElement(scene) +
    '    <ObjectIndex>\n';
  for (const object of scene.objects) {
    yield* objectHead(object);
    for (const channel of object.channels) {
      // A channel without keys, cycles or an extrapolation of its own says nothing: the reader makes it again.
      if (channel.keyCount > 0 || channel.cycles !== null || channel.extrapolation !== DEFAULT_EXTRAPOLATION) yield* channelChunks(channel);
    }
    yield '        </KeyframeIndex>\n      </Object>\n';
  }
  yield '    </ObjectIndex>\n  </Scene>\n</AnimationPlaygroundFile>\n';
}

/** The render settings; a camera that names no camera any more (it was deleted) is left out, meaning the first. */
function renderElement(scene: Scene): string {
  const { width, height, camera: id, background, antialias, shadows, helpers } = scene.render;
  const named = id === null ? undefined : scene.object(id);
  const camera = named !== undefined && kind(named.type).role === 'camera' ? ` Camera="${id}"` : '';
  return (
    `    <Render Width="${width}" Height="${height}"${camera} Antialias="${antialias ? 1 : 0}" Shadows="${shadows ? 1 : 0}" Helpers="${helpers ? 1 : 0}">` +
    `<Background r="${n(background.r)}" g="${n(background.g)}" b="${n(background.b)}"/></Render>\n`
  );
}

/** An object up to its channels: one chunk, or for a Path the runs of its points, the head beginning the first. */
function* objectHead(o: SceneObject): Generator<string, void, undefined> {
  const target = o.target === null ? '' : ` Target="${o.target}"`;
  const parent = o.parent === null ? '' : ` Parent="${o.parent}"`;
  const head =
    `      <Object Type="${o.type}" Id="${o.id}" Name="${escapeAttribute(o.name)}" Visible="${o.visible ? 1 : 0}" ` +
    `RotationMode="${o.rotationMode}"${target}${parent}>\n` +
    `        <Color r="${n(o.color.r)}" g="${n(o.color.g)}" b="${n(o.color.b)}"/>\n` +
    vector('CurrentTransformation', o.translation) +
    vector('CurrentRotation', o.rotation) +
    vector('CurrentScale', o.scale) +
    vector('Pivot', o.pivot) +
    (o.parentInverse === null ? '' : `        <ParentInverse m="${o.parentInverse.map(n).join(' ')}"/>\n`) +
    (o.follow === null ? '' : followElement(o.follow)) +
    values(o);
  const rest = o.spline === null ? head : yield* splineChunks(head, o.spline);
  yield `${rest}        <KeyframeIndex>\n`;
}

function followElement(f: FollowPath): string {
  return `        <FollowPath Path="${f.path}" Offset="${n(f.offset)}" Orient="${f.orient ? 1 : 0}" Forward="${f.forward}" Up="${f.up}"/>\n`;
}

/**
 * A path's <Spline> after `head`, in runs as keys are (a path may have MAX_PATH_POINTS points); returns the last
 * run, not yielded, for what follows to end it.
 */
function* splineChunks(head: string, spline: PathSpline): Generator<string, string, undefined> {
  let s = `${head}        <Spline Closed="${spline.closed ? 1 : 0}">\n`;
  // points() makes a copy: a few objects a point, fewer than the numbers' strings take.
  for (const { position: p, handleIn: hIn, handleOut: hOut, handle } of spline.points()) {
    s +=
      `          <Point x="${n(p.x)}" y="${n(p.y)}" z="${n(p.z)}" InX="${n(hIn.x)}" InY="${n(hIn.y)}" InZ="${n(hIn.z)}" ` +
      `OutX="${n(hOut.x)}" OutY="${n(hOut.y)}" OutZ="${n(hOut.z)}" Handle="${handle}"/>\n`;
    if (s.length >= KEY_RUN) {
      yield s;
      s = '';
    }
  }
  return `${s}        </Spline>\n`;
}

/** The static values of the kind's properties without an element of the seed's, where they differ from the kind's defaults. */
function values(o: SceneObject): string {
  let s = '';
  for (const name of kind(o.type).properties) {
    if (SEED_ELEMENTS[name] !== undefined) continue;
    const property = PROPERTIES[name];
    const own = property.read(o);
    const defaults = kindDefault(o.type, name);
    if (own.every((v, i) => Object.is(v, defaults[i]))) continue;
    own.forEach((v, i) => (s += `        <Value Channel="${channelName(property, i)}" Value="${n(v)}"/>\n`));
  }
  return s;
}

function vector(element: string, v: Vec3): string {
  return `        <${element}><Vector3D x="${n(v.x)}" y="${n(v.y)}" z="${n(v.z)}"/></${element}>\n`;
}

function* channelChunks(channel: Channel): Generator<string, void, undefined> {
  const open = `          <Channel Type="${channel.type}" Extrapolation="${channel.extrapolation}"`;
  const { cycles } = channel;
  if (channel.keyCount === 0 && !cycles) {
    yield `${open}/>\n`;
    return;
  }
  let s = `${open}>\n`;
  if (cycles) {
    s +=
      `            <Cycles Before="${cycles.before}" After="${cycles.after}" ` +
      `BeforeCount="${cycles.beforeCount}" AfterCount="${cycles.afterCount}"/>\n`;
  }
  // From the packed keys: saving a large scene makes no key objects.
  const d = channel.data;
  for (let i = 0; i < channel.keyCount; i++) {
    const at = i * KEY_STRIDE;
    const handle = handleAt(d, i);
    s +=
      `            <Keyframe Id="${d[at + KeyField.id]}" Frame="${n(d[at + KeyField.frame]!)}" Value="${n(d[at + KeyField.value]!)}" ` +
      `Handle="${handle}" Interpolation="${interpolationAt(d, i)}"${easingAttributes(d, i)}`;
    // Derived tangents are left out: the reader derives them again from the keys, exactly as they were.
    s +=
      handle === 'FREE' || handle === 'ALIGNED'
        ? `><InTangent x="${n(d[at + KeyField.inX]!)}" y="${n(d[at + KeyField.inY]!)}"/>` +
          `<OutTangent x="${n(d[at + KeyField.outX]!)}" y="${n(d[at + KeyField.outY]!)}"/></Keyframe>\n`
        : '/>\n';
    if (s.length >= KEY_RUN) {
      yield s;
      s = '';
    }
  }
  yield `${s}          </Channel>\n`;
}

/** The easing attributes that differ from their defaults (absent ones read as the defaults). */
function easingAttributes(d: Float64Array, i: number): string {
  const at = i * KEY_STRIDE;
  const easing = easingAt(d, i);
  const back = d[at + KeyField.back]!;
  const amplitude = d[at + KeyField.amplitude]!;
  const period = d[at + KeyField.period]!;
  let s = easing === DEFAULT_EASING ? '' : ` Easing="${easing}"`;
  if (back !== DEFAULT_BACK) s += ` Back="${n(back)}"`;
  if (amplitude !== DEFAULT_AMPLITUDE) s += ` Amplitude="${n(amplitude)}"`;
  if (period !== DEFAULT_PERIOD) s += ` Period="${n(period)}"`;
  return s;
}

const SPECIAL = /[&<>"\t\n\r]/;
const ESCAPES: Record<string, string> = {
  '&': '&amp;',
  '<': '&lt;',
  '>': '&gt;',
  '"': '&quot;',
  // Whitespace other than a space would be normalised away in an attribute; character references keep it.
  '\t': '&#9;',
  '\n': '&#10;',
  '\r': '&#13;',
};

function escapeAttribute(text: string): string {
  return SPECIAL.test(text) ? text.replace(/[&<>"\t\n\r]/g, (c) => ESCAPES[c]!) : text;
}
