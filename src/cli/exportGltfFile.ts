import { basename, extname } from 'node:path';
import type { Scene } from '../core/Scene.js';
import { GltfExportError, exportGltf } from '../three/gltf/exportGltf.js';
import { parseNumber } from './arguments.js';
import { replaceFile } from './files.js';
import { parseFrameSpec } from './frameSpec.js';
import { InputError } from './InputError.js';

export interface ExportOptions {
  frames?: string;
  tolerance?: string;
  includeHidden: boolean;
  exactKeys: boolean;
}

/**
 * The `export` command: writes a scene as .glb (binary) or .gltf (JSON with the buffer embedded), chosen by OUT's
 * extension. The file is written beside OUT and renamed over it at the end (replaceFile), so a failed or interrupted
 * export leaves no file. Returns the summary line.
 */
export async function exportGltfFile(scene: Scene, input: string, output: string, options: ExportOptions): Promise<string> {
  const extension = extname(output).toLowerCase();
  if (extension !== '.glb' && extension !== '.gltf') throw new InputError(`export writes .glb or .gltf, not "${basename(output)}"`);
  const { start, end } = parseRange(options.frames, scene);
  const tolerance = options.tolerance === undefined ? undefined : parseNumber('--tolerance', options.tolerance);
  let result;
  try {
    result = exportGltf(scene, {
      start,
      end,
      tolerance,
      includeHidden: options.includeHidden,
      exactKeys: options.exactKeys,
      name: basename(input).replace(/(\.apg)?\.xml$/i, ''),
      format: extension === '.gltf' ? 'gltf' : 'glb',
    });
  } catch (error) {
    if (error instanceof GltfExportError) throw new InputError(error.message);
    throw error;
  }
  const { bytes } = result;
  await replaceFile(output, async (file) => {
    for (let offset = 0; offset < bytes.length; ) offset += (await file.write(bytes, offset)).bytesWritten;
  });
  const { STEP, LINEAR, CUBICSPLINE, sampled } = result.tracks;
  const { samples, refined, unmet } = result.sampling;
  const bound = unmet > 0 ? `, ${unmet} intervals where a curve stands vertical beyond it` : '';
  return `${input} → ${output}: frames ${start}..${end}, ${result.bytes.length} bytes; tracks from keys: ${STEP} STEP, ${LINEAR} LINEAR, ${CUBICSPLINE} CUBICSPLINE; sampled: ${sampled} (${samples} samples, ${refined} intervals split to the tolerance${bound})`;
}

/**
 * The range of the animation: `--frames` as every command reads it, where export takes one range of whole frames that
 * follow one another, at least two (a glTF sampler of one sample is refused); the scene's range when not given.
 */
function parseRange(spec: string | undefined, scene: Scene): { start: number; end: number } {
  if (spec === undefined) return { start: scene.time.frameStart, end: scene.time.frameEnd };
  const frames = parseFrameSpec(spec, { wholeFramesBecause: 'export takes a range of whole frames' });
  const start = frames[0]!;
  const refuse = (why: string): never => {
    throw new InputError(`--frames ${JSON.stringify(spec)}: ${why}`);
  };
  if (frames.some((frame, i) => frame !== start + i)) {
    const [first, last] = [frames.reduce((a, b) => Math.min(a, b)), frames.reduce((a, b) => Math.max(a, b))];
    refuse(`export takes one range of frames that follow one another, such as ${first}-${last}`);
  }
  if (frames.length === 1) refuse(`export takes a range of two frames or more, such as ${start}-${start + 1}`);
  return { start, end: frames[frames.length - 1]! };
}
