/** The animation-playground command: validate, inspect, evaluate, convert, retime and export scene files. */
import { readFileSync, statSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { Evaluator } from '../core/Evaluator.js';
import type { Scene } from '../core/Scene.js';
import type { Channel } from '../core/Channel.js';
import { CHANNEL_TYPES, isEased } from '../core/types.js';
import { DEFAULT_MAX_BYTES } from '../io/fileFormat.js';
import { readScene } from '../io/readScene.js';
import { SceneFileError } from '../io/SceneFileError.js';
import { writeSceneFile } from './writeSceneFile.js';
import { convertSceneFrameRate, scaleSceneKeys } from './retime.js';
import { exportGltfFile } from './exportGltfFile.js';

export const USAGE = `usage: animation-playground COMMAND ...
  validate FILE                 check a scene file; prints a summary, exit 1 with the error
  info FILE                     objects, their channels and key counts, frame range
  eval FILE [--frames START:END:STEP] [--object ID ...]
                                evaluated channels as JSON (END included; default: the scene's range, step 1)
  convert IN OUT                rewrite a scene file in the current version
  export IN OUT.glb|OUT.gltf [--frames START:END] [--subframes N] [--include-hidden]
                                glTF 2.0 with the animation (default: the scene's range, one sample a frame)
  retime IN OUT --scale K [--about FRAME] [--object ID ...]
                                scale keys in time by K about FRAME (default 0; --about=-10 when negative),
                                of all objects or those given
  retime IN OUT --fps N         convert to N frames per second: keys, frame range and current frame scale by N / fps
options: --max-bytes N          refuse files larger than N bytes (default ${DEFAULT_MAX_BYTES})`;

export class UsageError extends Error {}

export function main(argv: string[], out: (text: string) => void = (t) => process.stdout.write(t)): number {
  const { values, positionals } = parseArgs({
    args: argv,
    allowPositionals: true,
    allowNegative: false,
    options: {
      frames: { type: 'string' },
      object: { type: 'string', multiple: true },
      'max-bytes': { type: 'string' },
      scale: { type: 'string' },
      about: { type: 'string' },
      fps: { type: 'string' },
      subframes: { type: 'string' },
      'include-hidden': { type: 'boolean' },
      help: { type: 'boolean', short: 'h' },
    },
  });
  const [command, ...files] = positionals;
  if (values.help || !command) {
    out(`${USAGE}\n`);
    return values.help ? 0 : 2;
  }
  const maxBytes = values['max-bytes'] === undefined ? DEFAULT_MAX_BYTES : Number(values['max-bytes']);
  const load = (file: string | undefined): Scene => {
    if (!file) throw new UsageError(`${command} needs a FILE`);
    return loadScene(file, maxBytes);
  };

  switch (command) {
    case 'validate': {
      const scene = load(files[0]);
      out(`${files[0]}: valid, ${summary(scene)}\n`);
      return 0;
    }
    case 'info':
      out(info(load(files[0])));
      return 0;
    case 'eval': {
      const scene = load(files[0]);
      const frames = parseFrames(values.frames, scene);
      const ids = values.object?.map(Number);
      out(`${JSON.stringify(evaluateFrames(scene, frames, ids))}\n`);
      return 0;
    }
    case 'convert': {
      const [input, output] = files;
      if (!output) throw new UsageError('convert needs IN and OUT');
      writeSceneFile(load(input), output);
      out(`${input} → ${output}\n`);
      return 0;
    }
    case 'retime': {
      const [input, output] = files;
      if (!output) throw new UsageError('retime needs IN and OUT');
      const { scale, about, fps, object } = values;
      if ((scale === undefined) === (fps === undefined)) throw new UsageError('retime needs exactly one of --scale K and --fps N');
      if (fps !== undefined && (about !== undefined || object !== undefined)) throw new UsageError('retime --fps takes no --about or --object');
      const scene = load(input);
      const done = fps !== undefined ? convertSceneFrameRate(scene, fps) : scaleSceneKeys(scene, scale!, about, object);
      writeSceneFile(scene, output);
      out(`${input} → ${output}: ${done}\n`);
      return 0;
    }
    case 'export': {
      const [input, output] = files;
      if (!output) throw new UsageError('export needs IN and OUT');
      const options = { frames: values.frames, subframes: values.subframes, includeHidden: values['include-hidden'] ?? false };
      out(`${exportGltfFile(load(input), input!, output, options)}\n`);
      return 0;
    }
    case 'demo': {
      // What `npm start` shows of the example until a browser is at hand.
      const scene = load(files[0]);
      out(info(scene));
      const evaluator = new Evaluator(scene);
      const values = new Float64Array(evaluator.outputLength);
      out('\nframe  ' + scene.objects.map((o) => `${o.name} (x, y, z)`).join('   ') + '\n');
      for (let f = scene.time.frameStart; f <= scene.time.frameEnd; f += 4) {
        evaluator.evaluate(f, values);
        const cells = scene.objects.map((_, i) =>
          [0, 1, 2].map((c) => values[i * 9 + c]!.toFixed(2).padStart(6)).join(' '),
        );
        out(`${String(f).padStart(5)}  ${cells.join('   ')}\n`);
      }
      return 0;
    }
    default:
      throw new UsageError(`unknown command "${command}"`);
  }
}

function loadScene(file: string, maxBytes: number): Scene {
  // Refuse an oversized file before reading it into memory.
  const size = statSync(file).size;
  if (size > maxBytes) throw new SceneFileError(`the file is larger than the limit of ${maxBytes} bytes`, 1, 0, null);
  return readScene(readFileSync(file, 'utf8'), { maxBytes });
}

function summary(scene: Scene): string {
  let keys = 0;
  for (const o of scene.objects) for (const c of o.channels) keys += c.keyCount;
  const { frameStart, frameEnd, framesPerSecond } = scene.time;
  return `${scene.objects.length} objects, ${keys} keys, frames ${frameStart}..${frameEnd} at ${framesPerSecond} fps`;
}

function info(scene: Scene): string {
  const lines = [summary(scene)];
  for (const o of scene.objects) {
    const target = o.target === null ? '' : `, looks at ${o.target}`;
    lines.push(`${o.id} ${o.type} "${o.name}"${o.visible ? '' : ' (hidden)'}${target}`);
    for (const c of o.channels) {
      if (c.keyCount === 0) continue;
      lines.push(`  ${c.type.padEnd(12)} ${c.keyCount} keys, frames ${c.frame(0)}..${c.frame(c.keyCount - 1)}${easingInfo(c)}${cyclesInfo(c)}`);
    }
  }
  return `${lines.join('\n')}\n`;
}

/** The easings of a channel's segments, each once: ", eased: BOUNCE (AUTO), SINE (EASE_IN_OUT)". */
function easingInfo(channel: Channel): string {
  const eased = new Set<string>();
  for (const k of channel.keys.slice(0, -1)) {
    if (isEased(k.interpolation)) eased.add(`${k.interpolation} (${k.easing})`);
  }
  return eased.size === 0 ? '' : `, eased: ${[...eased].join(', ')}`;
}

/** ", cycles: REPEAT×0 before, MIRROR×2 after" (a count of 0 repeats without end). */
function cyclesInfo(channel: Channel): string {
  const c = channel.cycles;
  return c ? `, cycles: ${c.before}×${c.beforeCount} before, ${c.after}×${c.afterCount} after` : '';
}

/** "START:END:STEP", END included; accepts negative and fractional frames. */
export function parseFrames(spec: string | undefined, scene: Scene): number[] {
  const { frameStart, frameEnd } = scene.time;
  if (spec === undefined) return frameList(frameStart, frameEnd, 1);
  const parts = spec.split(':').map(Number);
  if (parts.length !== 3 || !parts.every(Number.isFinite) || !(parts[2]! > 0) || parts[1]! < parts[0]!) {
    throw new UsageError(`--frames wants START:END:STEP with START <= END and STEP > 0, not "${spec}"`);
  }
  return frameList(parts[0]!, parts[1]!, parts[2]!);
}

function frameList(start: number, end: number, step: number): number[] {
  // Multiply instead of accumulating, so that no rounding error builds up over many steps.
  const count = Math.floor((end - start) / step + 1e-9) + 1;
  if (count > 10_000_000) throw new UsageError(`--frames asks for ${count} frames; 10,000,000 at most`);
  return Array.from({ length: count }, (_, i) => start + i * step);
}

export function evaluateFrames(scene: Scene, frames: readonly number[], objectIds?: readonly number[]) {
  const evaluator = new Evaluator(scene);
  const ids = objectIds ?? scene.objects.map((o) => o.id);
  const indices = ids.map((id) => {
    const index = evaluator.objectIds.indexOf(id);
    if (index < 0) throw new UsageError(`--object ${id}: no object with that id`);
    return index;
  });
  const values = new Float64Array(evaluator.outputLength);
  const objects: Record<string, Record<string, number[]>> = {};
  for (const id of ids) objects[id] = Object.fromEntries(CHANNEL_TYPES.map((c) => [c, [] as number[]]));
  for (const frame of frames) {
    evaluator.evaluate(frame, values);
    ids.forEach((id, i) => {
      const channels = objects[id]!;
      CHANNEL_TYPES.forEach((c, k) => channels[c]!.push(values[indices[i]! * 9 + k]!));
    });
  }
  return { frames, objects };
}
