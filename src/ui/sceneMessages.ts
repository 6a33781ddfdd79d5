import { SceneAssembly, type TransferredScene } from '../io/sceneTransfer.js';

/**
 * How a scene crosses to a worker that writes or exports it: its outline, then its keys in parts (moved, not
 * copied), then the word of what to do with it, which each worker says itself.
 */
export type SceneMessage =
  | { readonly kind: 'write-outline'; readonly outline: TransferredScene; readonly lengths: readonly number[] }
  /** Keys of channels: (channel, offset, count) triples saying where each run of `keys` goes. */
  | { readonly kind: 'write-keys'; readonly runs: readonly number[]; readonly keys: Float64Array };

/** The scene being received after `message`: a new one for an outline, `assembly` with the keys added for keys. */
export function receiveSceneMessage(assembly: SceneAssembly | null, message: SceneMessage): SceneAssembly {
  if (message.kind === 'write-outline') return new SceneAssembly(message.outline, message.lengths);
  if (!assembly) throw new Error('keys came without a scene');
  const { runs, keys } = message;
  for (let i = 0, at = 0; i < runs.length; at += runs[i + 2]!, i += 3) assembly.add(runs[i]!, runs[i + 1]!, keys.subarray(at, at + runs[i + 2]!));
  return assembly;
}
