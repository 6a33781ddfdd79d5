/** The animation-playground command: validate, inspect, evaluate, convert, retime and export scene files. */
import { writeSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { Evaluator } from '../core/Evaluator.js';
import type { Scene } from '../core/Scene.js';
import type { Channel } from '../core/Channel.js';
import { kindChannels } from '../core/kinds.js';
import { isEased } from '../core/types.js';
import { worldMatrices } from '../core/worldPose.js';
import { printable } from '../core/printable.js';
import { DEFAULT_MAX_BYTES } from '../io/fileFormat.js';
import { readSceneBytes } from '../io/readScene.js';
import { SceneFileError } from '../io/SceneFileError.js';
import { writeScene } from '../io/writeScene.js';
import { objectId, parseWholeNumber } from './arguments.js';
import { exportGltfFile } from './exportGltfFile.js';
import { parseFrameSpec } from './frameSpec.js';
import { isStandardOutput, isSystemError, readFileLimited, systemReason } from './files.js';
import { planRender, renderScene } from './render.js';
import { RenderProgress } from './RenderProgress.js';
import { InputError } from './InputError.js';
import { convertSceneFrameRate, scaleSceneKeys } from './retime.js';
import { saveSceneFile } from './writeSceneFile.js';

export class UsageError extends Error {}

/** Writes to the command's output; the default writes to stdout at once (see writeStdout). */
export type Output = (text: string) => void;


/**
 * A failure as the command says it: InputError, ChannelError and SceneError say what and where, anything else as the
 * system says it; on one line of at most 500 characters, with nothing a terminal would obey (printable).
 */
export function failureLine(error: unknown): string {
  const message = isSystemError(error) ? systemReason(error) : error instanceof Error ? error.message : String(error);
  return printable(message);
}

/** The options any command may be given (node:util parseArgs's table); each command reads those it takes. */
const OPTIONS = {
  frames: { type: 'string' },
  object: { type: 'string', multiple: true },
  world: { type: 'boolean' },
  'max-bytes': { type: 'string' },
  scale: { type: 'string' },
  about: { type: 'string' },
  fps: { type: 'string' },
  tolerance: { type: 'string' },
  'include-hidden': { type: 'boolean' },
  'exact-keys': { type: 'boolean' },
  output: { type: 'string', short: 'o' },
  size: { type: 'string' },
  camera: { type: 'string' },
  'chunk-size': { type: 'string' },
  'task-index': { type: 'string' },
  'skip-existing': { type: 'boolean' },
  video: { type: 'string' },
  help: { type: 'boolean', short: 'h' },
} as const;

type Values = ReturnType<typeof parseArgs<{ options: typeof OPTIONS; allowPositionals: true }>>['values'];

/** What a command is run with: its files, the options, how to read a scene, and where to write. */
interface Run {
  readonly files: readonly string[];
  /** The first and second files, for the commands that take IN and OUT or one FILE. */
  readonly input: string;
  readonly output: string;
  readonly values: Values;
  load(file: string): Scene;
  out: Output;
  errors: Output;
}

/**
 * A command, said once: its lines of the usage (none for demo, which `npm start` runs), the files it takes
 * (validate one or more, the others exactly as many as they use), and what it does; resolves to its exit code.
 */
interface Command {
  readonly usage: string | null;
  readonly files: { readonly names: string; readonly min: number; readonly max: number };
  run(run: Run): number | Promise<number>;
}

const ONE_FILE = { names: 'FILE', min: 1, max: 1 } as const;
const IN_AND_OUT = { names: 'IN and OUT', min: 2, max: 2 } as const;

const COMMANDS: Record<string, Command> = {
  validate: {
    usage: '  validate FILE ...             check scene files; prints a summary of each, exit 1 if one is refused',
    files: { names: 'FILE ...', min: 1, max: Infinity },
    run: ({ files, load, out, errors }) => {
      let refused = 0;
      for (const file of files) {
        try {
          out(`${file}: valid, ${summary(load(file))}\n`);
        } catch (error) {
          if (!(error instanceof InputError)) throw error;
          errors(`${error.message}\n`);
          refused++;
        }
      }
      return refused === 0 ? 0 : 1;
    },
  },
  info: {
    usage: '  info FILE                     objects, their channels and key counts, frame range',
    files: ONE_FILE,
    run: ({ input, load, out }) => {
      out(info(load(input)));
      return 0;
    },
  },
  eval: {
    usage: `  eval FILE [--frames SPEC] [--object ID ...] [--world]
                                evaluated channels as JSON at the frames of SPEC, decimals too: 0-48x0.25,
                                --frames=-20-170x0.125, 0,12.5,24 (default: the scene's range, step 1);
                                --world adds each object's world matrix per frame (WORLD: 16 numbers each,
                                column-major, the matrix that places its shape, pivot included)`,
    files: ONE_FILE,
    run: ({ input, values, load, out }) => {
      const scene = load(input);
      const frames = evaluatedFrames(values.frames, scene);
      const ids = values.object === undefined ? scene.objects.map((o) => o.id) : values.object.map((text) => objectId(scene, text));
      writeEvaluation(scene, frames, ids, values.world ?? false, out);
      return 0;
    },
  },
  convert: {
    usage: '  convert IN OUT                rewrite a scene file in the current version',
    files: IN_AND_OUT,
    run: async ({ input, output, load, out }) => {
      await saveSceneFile(load(input), output);
      // The file itself may be what standard output carries.
      if (!isStandardOutput(output)) out(`${input} → ${output}\n`);
      return 0;
    },
  },
  export: {
    usage: `  export IN OUT.glb|OUT.gltf [--frames SPEC] [--tolerance T] [--include-hidden] [--exact-keys]
                                glTF 2.0 with the animation over SPEC, one range of whole frames: 0-120,
                                --frames=-10-120 (default: the scene's range; sampled curves stay
                                within --tolerance of the editor's between frames too, default 1e-4;
                                --exact-keys: Beziers as CUBICSPLINE keys, the smallest file, for engines that
                                honour its tangents, which Blender's importer drops)`,
    files: IN_AND_OUT,
    run: async ({ input, output, values, load, out }) => {
      const options = { frames: values.frames, tolerance: values.tolerance, includeHidden: values['include-hidden'] ?? false, exactKeys: values['exact-keys'] ?? false };
      out(`${await exportGltfFile(load(input), input, output, options)}\n`);
      return 0;
    },
  },
  retime: {
    usage: `  retime IN OUT --scale K [--about FRAME] [--object ID ...]
                                scale keys in time by K about FRAME (default 0; --about=-10 when negative),
                                of all objects or those given
  retime IN OUT --fps N         convert to N frames per second: keys, frame range and current frame scale by N / fps`,
    files: IN_AND_OUT,
    run: async ({ input, output, values, load, out }) => {
      const { scale, about, fps, object } = values;
      if ((scale === undefined) === (fps === undefined)) throw new UsageError('retime needs exactly one of --scale K and --fps N');
      if (fps !== undefined && (about !== undefined || object !== undefined)) throw new UsageError('retime --fps takes no --about or --object');
      const scene = load(input);
      const done = fps !== undefined ? convertSceneFrameRate(scene, fps) : scaleSceneKeys(scene, scale!, about, object);
      await saveSceneFile(scene, output);
      if (!isStandardOutput(output)) out(`${input} → ${output}: ${done}\n`);
      return 0;
    },
  },
  render: {
    usage: `  render FILE [--frames SPEC] [--output PATTERN | --video OUT.mp4|OUT.webm] [--size WxH] [--camera NAME]
              [--chunk-size N [--task-index K]] [--skip-existing]
                                PNG frames with the editor's renderer in headless Chromium (CHROMIUM_PATH or
                                /usr/bin/chromium) at the whole frames of SPEC (default: the scene's range).
                                PATTERN: out/ball_####.png or out/ball_%04d.png (default: FILE's name
                                _####.png). --chunk-size N renders the K-th run of N frames of the list (K from
                                --task-index or JOB_COMPLETION_INDEX); --skip-existing leaves frames whose file
                                exists. --video: one H.264 or VP9 video of the frames (which follow one another)
                                at the scene's frame rate`,
    files: ONE_FILE,
    run: async ({ input, values, load }) => {
      const scene = load(input);
      const plan = planRender(scene, input, {
        frames: values.frames,
        output: values.output,
        size: values.size,
        camera: values.camera,
        chunkSize: values['chunk-size'],
        taskIndex: values['task-index'],
        skipExisting: values['skip-existing'] ?? false,
        video: values.video,
      });
      scene.setRender({ ...scene.render, ...plan.overrides });
      const progress = new RenderProgress(plan, process.stderr);
      // The page reads the scene as this program writes it, whatever the file's encoding and version.
      await renderScene(writeScene(scene), plan, (done, frame, file) => progress.frame(done, frame, file));
      progress.finish();
      return 0;
    },
  },
  demo: {
    // What `npm start` shows of the example until a browser is at hand.
    usage: null,
    files: ONE_FILE,
    run: ({ input, load, out }) => {
      const scene = load(input);
      out(info(scene));
      const evaluator = new Evaluator(scene);
      const values = new Float64Array(evaluator.outputLength);
      const matrices = new Float64Array(scene.objects.length * 16);
      out('\nframe  ' + scene.objects.map((o) => `${o.name} (x, y, z)`).join('   ') + '\n');
      for (let f = scene.time.frameStart; f <= scene.time.frameEnd; f += 4) {
        evaluator.evaluate(f, values);
        worldMatrices(scene.objects, values, evaluator.objectOffsets, matrices);
        // Where each object stands in the world: its matrix's translation.
        const cells = scene.objects.map((_, i) =>
          [12, 13, 14].map((c) => matrices[i * 16 + c]!.toFixed(2).padStart(6)).join(' '),
        );
        out(`${String(f).padStart(5)}  ${cells.join('   ')}\n`);
      }
      return 0;
    },
  },
};

export const USAGE = [
  'usage: animation-playground COMMAND ...',
  ...Object.values(COMMANDS).flatMap((c) => (c.usage === null ? [] : [c.usage])),
  `options: --max-bytes N          refuse files larger than N bytes (default ${DEFAULT_MAX_BYTES})`,
  `         --frames SPEC          frames as render farms write them (fileseq's FrameSet): 5, 1-100, 10-1,
                                1-100x5 (every fifth), 1-100y5 (the others), 1-100:5 (staggered), 1,4,9-12,
                                --frames=-10--1 (negative)`,
].join('\n');

/**
 * Runs the command; resolves to its exit code. Throws UsageError for a mistake in how it is called and InputError
 * (or the scene's ChannelError and SceneError) for input it cannot use; `errors` hears the files validate refuses.
 */
export async function main(argv: string[], out: Output = writeStdout, errors: Output = (t) => process.stderr.write(t)): Promise<number> {
  const { values, positionals } = parseArgs({ args: argv, allowPositionals: true, allowNegative: false, options: OPTIONS });
  const [name, ...files] = positionals;
  if (values.help || !name) {
    out(`${USAGE}\n`);
    return values.help ? 0 : 2;
  }
  const command = Object.hasOwn(COMMANDS, name) ? COMMANDS[name] : undefined;
  if (!command) throw new UsageError(`unknown command "${name}"`);
  const takes = command.files;
  if (files.length < takes.min || files.length > takes.max) {
    throw new UsageError(`${name} takes ${takes.names}, not ${files.length === 0 ? 'nothing' : files.map((f) => `"${f}"`).join(' ')}`);
  }
  const maxBytes = values['max-bytes'] === undefined ? DEFAULT_MAX_BYTES : parseWholeNumber('--max-bytes', values['max-bytes']);
  const [input, output] = files as [string, string];
  return command.run({ files, input, output, values, load: (file) => loadScene(file, maxBytes), out, errors });
}

/**
 * Writes to stdout synchronously, so that output of any length streams out as it is made, with the pipe's pace
 * (process.stdout would queue it in memory). A pipe the reader has closed throws EPIPE.
 */
function writeStdout(text: string): void {
  const bytes = Buffer.from(text);
  for (let offset = 0; offset < bytes.length; ) {
    try {
      offset += writeSync(1, bytes, offset, bytes.length - offset);
    } catch (error) {
      // A pipe set to non-blocking by whoever shares it: wait a millisecond for room.
      if ((error as NodeJS.ErrnoException).code !== 'EAGAIN') throw error;
      Atomics.wait(PAUSE, 0, 0, 1);
    }
  }
}
const PAUSE = new Int32Array(new SharedArrayBuffer(4));

/** Reads a scene file in the encoding it declares; an InputError names the file and what is wrong with it. */
function loadScene(file: string, maxBytes: number): Scene {
  const bytes = readFileLimited(file, maxBytes);
  try {
    return readSceneBytes(bytes, { maxBytes });
  } catch (error) {
    if (error instanceof SceneFileError) throw new InputError(`${file}: ${error.message}`);
    throw error;
  }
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
    const path = o.follow === null ? '' : `, follows ${o.follow.path}`;
    const spline = o.spline === null ? '' : `, ${o.spline.pointCount} points${o.spline.closed ? ', closed' : ''}`;
    lines.push(`${o.id} ${o.type} "${printable(o.name, 300)}"${o.visible ? '' : ' (hidden)'}${spline}${target}${path}`);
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

/**
 * The most frames eval evaluates. Their list is held while the values stream out (80 MB at most), and a spec with
 * decimals is bounded by it before any frame is made, repeats included.
 */
const MAX_EVALUATED_FRAMES = 10_000_000;

/**
 * The frames `eval` evaluates: `--frames` as every command reads it, decimals too (`-20-170x0.125`), at most
 * MAX_EVALUATED_FRAMES; the scene's range by whole frames from its start when not given (which may be fractional).
 */
function evaluatedFrames(spec: string | undefined, scene: Scene): Float64Array {
  if (spec !== undefined) return parseFrameSpec(spec, { fractions: true, maxFrames: MAX_EVALUATED_FRAMES });
  const { frameStart, frameEnd } = scene.time;
  // A fractional range's end a rounding error short of a whole number of frames from its start is its last frame.
  const count = Math.floor(frameEnd - frameStart + 1e-9) + 1;
  return Float64Array.from({ length: count }, (_, i) => frameStart + i);
}

/** Characters collected before they are written out. */
const OUTPUT_PIECE = 1 << 16;

/**
 * Writes the JSON of `eval` as it evaluates: {"frames": [...], "objects": {"ID": {"TRANSLATE_X": [...], ...}}},
 * objects in the order of their ids, as JSON.stringify orders them, each with its kind's channels. Channel after
 * channel, frame after frame, so that nothing of the size of the output is ever held, only the list of frames (8 bytes
 * a frame). With `world`, each object also has "WORLD": [[16 numbers], ...], a matrix per frame from the world pose
 * (which needs every object's values of the frame, so the whole scene is evaluated per matrix).
 */
function writeEvaluation(scene: Scene, frames: Float64Array, objectIds: readonly number[], world: boolean, out: Output): void {
  const evaluator = new Evaluator(scene);
  let text = '{"frames":';
  const put = (piece: string) => {
    text += piece;
    if (text.length >= OUTPUT_PIECE) {
      out(text);
      text = '';
    }
  };
  const list = (value: (frame: number) => number) => {
    put('[');
    for (let i = 0; i < frames.length; i++) put(i === 0 ? String(value(frames[i]!)) : `,${value(frames[i]!)}`);
    put(']');
  };
  list((frame) => frame);
  put(',"objects":{');
  [...new Set(objectIds)].sort((a, b) => a - b).forEach((id, o) => {
    put(`${o === 0 ? '' : ','}"${id}":{`);
    kindChannels(scene.requireObject(id).type).forEach((slot, c) => {
      put(`${c === 0 ? '' : ','}"${slot.type}":`);
      list((frame) => evaluator.evaluateChannel(id, c, frame));
    });
    if (world) {
      const index = scene.indexOf(id);
      const values = new Float64Array(evaluator.outputLength);
      const matrices = new Float64Array(scene.objects.length * 16);
      put(',"WORLD":[');
      for (let i = 0; i < frames.length; i++) {
        evaluator.evaluate(frames[i]!, values);
        worldMatrices(scene.objects, values, evaluator.objectOffsets, matrices);
        put(`${i === 0 ? '' : ','}[${Array.from(matrices.subarray(index * 16, index * 16 + 16)).join(',')}]`);
      }
      put(']');
    }
    put('}');
  });
  out(`${text}}}\n`);
}
