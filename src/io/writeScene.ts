import type { Channel } from '../core/Channel.js';
import type { Keyframe } from '../core/Keyframe.js';
import type { Scene } from '../core/Scene.js';
import type { SceneObject } from '../core/SceneObject.js';
import type { Vec3 } from '../core/types.js';
import { FILE_VERSION } from './fileFormat.js';

/**
 * Writes a scene as the seed's XML format (figure 28), completed and versioned. The output depends only on the
 * scene, and numbers are written in JavaScript's shortest round-trip form, so save → load → save is byte-identical.
 */
export function writeScene(scene: Scene): string {
  const { frameStart, frameEnd, framesPerSecond } = scene.time;
  const parts: string[] = [
    '<?xml version="1.0" encoding="UTF-8"?>\n',
    `<AnimationPlaygroundFile Version="${FILE_VERSION}">\n`,
    '  <Scene>\n',
    `    <Time FrameStart="${n(frameStart)}" FrameEnd="${n(frameEnd)}" FrameCurrent="${n(scene.frameCurrent)}" FramesPerSecond="${n(framesPerSecond)}"/>\n`,
    '    <ObjectIndex>\n',
  ];
  for (const object of scene.objects) parts.push(writeObject(object));
  parts.push('    </ObjectIndex>\n', '  </Scene>\n', '</AnimationPlaygroundFile>\n');
  return parts.join('');
}

function writeObject(o: SceneObject): string {
  const target = o.target === null ? '' : ` Target="${o.target}"`;
  let s =
    `      <Object Type="${o.type}" Id="${o.id}" Name="${escapeAttribute(o.name)}" Visible="${o.visible ? 1 : 0}" ` +
    `RotationOrder="${o.rotationOrder}"${target}>\n` +
    `        <Color r="${n(o.color.r)}" g="${n(o.color.g)}" b="${n(o.color.b)}"/>\n` +
    vector('CurrentTransformation', o.translation) +
    vector('CurrentRotation', o.rotation) +
    vector('CurrentScale', o.scale) +
    vector('Pivot', o.pivot) +
    '        <KeyframeIndex>\n';
  for (const channel of o.channels) s += writeChannel(channel);
  return s + '        </KeyframeIndex>\n      </Object>\n';
}

function vector(element: string, v: Vec3): string {
  return `        <${element}><Vector3D x="${n(v.x)}" y="${n(v.y)}" z="${n(v.z)}"/></${element}>\n`;
}

function writeChannel(channel: Channel): string {
  const open = `          <Channel Type="${channel.type}" Extrapolation="${channel.extrapolation}"`;
  if (channel.keys.length === 0) return `${open}/>\n`;
  let s = `${open}>\n`;
  for (const key of channel.keys) s += writeKeyframe(key);
  return s + '          </Channel>\n';
}

function writeKeyframe(k: Keyframe): string {
  return (
    `            <Keyframe Id="${k.id}" Frame="${n(k.frame)}" Value="${n(k.value)}" Handle="${k.handle}" Interpolation="${k.interpolation}">\n` +
    `              <InTangent x="${n(k.inTangent.x)}" y="${n(k.inTangent.y)}"/><OutTangent x="${n(k.outTangent.x)}" y="${n(k.outTangent.y)}"/>\n` +
    '            </Keyframe>\n'
  );
}

/** Shortest round-trip form; also keeps the sign of -0, which String() drops. */
function n(value: number): string {
  return value === 0 && 1 / value < 0 ? '-0' : String(value);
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

export function escapeAttribute(text: string): string {
  return SPECIAL.test(text) ? text.replace(/[&<>"\t\n\r]/g, (c) => ESCAPES[c]!) : text;
}
