import { kind, propertyIndices } from '../core/kinds.js';
import { type PropertyDefinition, type PropertyName, PROPERTIES } from '../core/properties.js';
import { rotationProperty } from '../core/rotationModes.js';
import type { SceneObject } from '../core/SceneObject.js';

/**
 * The properties the panel, the graph editor's channel list and the keying menus offer for an object: its kind's,
 * but of the Euler angles and the quaternion only the one its rotation mode turns it by, as Blender shows them, and
 * the distance and bank on a path only while it follows one. A property hidden so still shows while it has keys, so
 * that keys are never out of reach.
 */
export function shownProperties(object: SceneObject): PropertyDefinition[] {
  const used = rotationProperty(object.rotationMode);
  return kind(object.type)
    .properties.map((name) => PROPERTIES[name])
    .filter((p) => {
      const shown = isRotation(p.name) ? p.name === used : p.group === 'Path' ? object.follow !== null : true;
      return shown || propertyChannels(object, p).some((c) => object.channels[c]!.keyCount > 0);
    });
}

/** The indices of an object's channels of `property`; none when its kind lacks it. */
export function propertyChannels(object: SceneObject, property: PropertyDefinition): number[] {
  return propertyIndices(object.type, property.name);
}

function isRotation(name: PropertyName): boolean {
  return name === 'rotation' || name === 'quaternion';
}
