import { srgbFromLinear } from '../core/colour.js';
import { kind, type ObjectType } from '../core/kinds.js';
import { LEGACY_LENS } from '../core/lens.js';
import type { ObjectProperties } from '../core/SceneObject.js';
import { FILE_VERSION } from './fileFormat.js';
import { formatNumber } from './formatNumber.js';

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
  // Version 5 calls an object's rotation order its rotation mode, which may also be QUATERNION. Its colours are
  // sRGB, as a colour picker shows them; before, they were lit as linear values: the same colour in sRGB.
  4: (element, attributes) => {
    if (element === 'Color') return srgbColour(attributes);
    if (element !== 'Object' || attributes.RotationOrder === undefined) return attributes;
    const { RotationOrder, ...rest } = attributes;
    return { ...rest, RotationMode: RotationOrder };
  },
  // Version 6 added parents; a version 5 file's objects have none.
  5: (_element, attributes) => attributes,
  // Version 7 added paths and objects that follow them; a version 6 file has neither.
  6: (_element, attributes) => attributes,
};

/**
 * Whether a channel that an object's kind does not have is left out rather than refused: before version 5 every
 * object had the seed's nine channels, and cameras and locators held theirs without keys (meaning nothing).
 */
export function dropsForeignChannel(version: number, keyCount: number): boolean {
  return version < 5 && keyCount === 0;
}

/**
 * Values an object of a file of `version` has where the file says nothing, other than the kinds' defaults: a
 * camera of a file from before lenses keeps the fixed view it had (40° vertical at 16:9), not Blender's 50 mm.
 */
export function versionDefaults(version: number, type: ObjectType): Partial<ObjectProperties> {
  return version < 5 && kind(type).role === 'camera' ? { lens: LEGACY_LENS } : {};
}

/** A <Color> of linear components as sRGB ones; what is no number in 0..1 is left for the reader to refuse. */
function srgbColour(attributes: Attributes): Attributes {
  const out = { ...attributes };
  for (const c of ['r', 'g', 'b'] as const) {
    const text = attributes[c];
    const value = text === undefined ? NaN : Number(text);
    if (text !== undefined && text.trim() !== '' && value >= 0 && value <= 1) out[c] = formatNumber(srgbFromLinear(value));
  }
  return out;
}

export function migrationSteps(fromVersion: number): Step[] {
  const steps: Step[] = [];
  for (let v = fromVersion; v < FILE_VERSION; v++) steps.push(STEPS[v]!);
  return steps;
}
