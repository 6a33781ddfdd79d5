import fc from 'fast-check';
import { readFileSync, readdirSync } from 'node:fs';
import { writeScene } from '../../src/io/writeScene.js';
import { randomScene } from './randomScene.js';

/** The seed's own format (version 1), as in its figure 28, with keys. */
export const SEED_FILE = `<?xml version="1.0" ?>
<AnimationPlaygroundFile>
  <Scene>
    <Time FrameStart="0" FrameEnd="24" FrameCurrent="24" />
    <ObjectIndex>
      <Object Type="Plane" Id="1">
        <CurrentTransformation><Vector3D x="0.000000" y="0.000000" z="0.000000" /></CurrentTransformation>
        <CurrentRotation><Vector3D x="0.000000" y="0.000000" z="0.000000" /></CurrentRotation>
        <CurrentScale><Vector3D x="8.000000" y="8.000000" z="8.000000" /></CurrentScale>
        <Pivot><Vector3D x="0.000000" y="0.000000" z="0.000000" /></Pivot>
        <KeyframeIndex>
          <Channel Type="TRANSLATE_Y">
            <Keyframe Id="2" Frame="0" Value="0" />
            <Keyframe Id="3" Frame="24" Value="2" Locked="1"><InTangent x="-8" y="-1"/><OutTangent x="8" y="0"/></Keyframe>
          </Channel>
        </KeyframeIndex>
      </Object>
    </ObjectIndex>
  </Scene>
</AnimationPlaygroundFile>
`;

/** Valid scene files to mutate: the examples, the seed's format, and generated scenes (fixed seed). */
export function fuzzCorpus(): string[] {
  const examples = readdirSync('examples')
    .filter((f) => f.endsWith('.apg.xml'))
    .map((f) => readFileSync(`examples/${f}`, 'utf8'));
  const generated = fc.sample(randomScene, { numRuns: 12, seed: 2026 }).map(writeScene);
  return [...examples, SEED_FILE, ...generated];
}
