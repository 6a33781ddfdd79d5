import { FILE_VERSION } from './fileFormat.js';

/**
 * Upgrades of a file's elements from one version to the next. The reader passes each element's attributes through
 * every step from the file's version to FILE_VERSION before it interprets them, so only the current version's
 * meaning is coded in the reader. A step may rename, add or remove attributes; it returns the attributes to use.
 */
type Attributes = Record<string, string>;
type Step = (element: string, attributes: Attributes) => Attributes;

const STEPS: Record<number, Step> = {
  // Version 1 is the seed's format. Its keys had "locked tangents" (ALIGNED) or free ones, and an unspecified key
  // got the seed's default ease-in/ease-out curve, which AUTO_CLAMPED handles reproduce.
  1: (element, attributes) => {
    if (element !== 'Keyframe') return attributes;
    const { Locked, ...rest } = attributes;
    if (rest.Handle !== undefined) return attributes;
    const handle = Locked === undefined ? 'AUTO_CLAMPED' : Locked === '1' || Locked === 'true' ? 'ALIGNED' : 'FREE';
    return { ...rest, Handle: handle };
  },
  // Version 3 added attributes and an element with defaults for their absence: a version 2 file means the same.
  2: (_element, attributes) => attributes,
  // Version 4 added <Render>; a version 3 file renders with the default settings.
  3: (_element, attributes) => attributes,
};

export function migrationSteps(fromVersion: number): Step[] {
  const steps: Step[] = [];
  for (let v = fromVersion; v < FILE_VERSION; v++) steps.push(STEPS[v]!);
  return steps;
}
