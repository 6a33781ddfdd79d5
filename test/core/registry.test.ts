import { describe, expect, it } from 'vitest';
import { KINDS, OBJECT_TYPES, kindChannels, kindDefault } from '../../src/core/kinds.js';
import { CHANNEL_PROPERTY, CHANNEL_TYPES, PROPERTIES, PROPERTY_GROUPS, PROPERTY_NAMES, channelName } from '../../src/core/properties.js';
import { SceneObject, propertiesProblem } from '../../src/core/SceneObject.js';

/** What every entry of the property registry and every kind must say, so that nothing downstream guesses. */
describe('the property registry', () => {
  it.each(PROPERTY_NAMES)('%s has a label, a noun, a file name, components, defaults within bounds, a step', (name) => {
    const p = PROPERTIES[name];
    expect(p.name).toBe(name);
    expect(p.label).toMatch(/^[A-Z][a-z]+( [A-Z][a-z]+)*$/);
    expect(p.noun).toMatch(/^[a-z]+( [a-z]+)*$/);
    expect(p.file).toMatch(/^[A-Z]+(_[A-Z]+)*$/);
    expect(PROPERTY_GROUPS).toContain(p.group);
    expect(p.components.length).toBeGreaterThan(0);
    expect(p.components.length === 1 ? p.components[0] : p.components.join('')).toMatch(p.components.length === 1 ? /^$/ : /^[A-Z]+$/);
    expect(p.defaults.length).toBe(p.components.length);
    expect(Number.isFinite(p.min) && Number.isFinite(p.max) && p.min < p.max).toBe(true);
    for (const d of p.defaults) expect(d >= p.min && d <= p.max).toBe(true);
    expect(p.step).toBeGreaterThan(0);
    expect(typeof p.unit).toBe('string');
  });

  it('reads back what it writes, through the field of its name', () => {
    for (const name of PROPERTY_NAMES) {
      const p = PROPERTIES[name];
      const values = p.components.map((_, i) => p.min + ((p.max - p.min) * (i + 1)) / (p.components.length + 2));
      const written = p.write(values);
      expect(Object.keys(written)).toEqual([name]);
      expect(p.read(new SceneObject(1, 'Cube', written))).toEqual(values);
    }
  });

  it('names every channel once', () => {
    expect(new Set(CHANNEL_TYPES).size).toBe(CHANNEL_TYPES.length);
    for (const name of PROPERTY_NAMES) {
      PROPERTIES[name].components.forEach((_, i) => expect(CHANNEL_PROPERTY.get(channelName(PROPERTIES[name], i))).toEqual({ property: PROPERTIES[name], component: i }));
    }
  });

  it('refuses a static value beyond its bounds, naming it', () => {
    expect(propertiesProblem({ lens: 0.5 })).toMatch(/the focal length lies between 1 and 5000, not 0.5/);
    expect(propertiesProblem({ color: { r: 0, g: 1.5, b: 0 } })).toMatch(/the colour g lies between 0 and 1, not 1.5/);
    expect(propertiesProblem({ spotBlend: 0.3, intensity: 12 })).toBeNull();
  });
});

describe('the object kinds', () => {
  it.each(OBJECT_TYPES)('%s has a label, properties of the registry, a position, a colour, defaults within bounds', (type) => {
    const k = KINDS[type];
    expect(k.label.length).toBeGreaterThan(0);
    expect(k.properties[0]).toBe('translation');
    expect(new Set(k.properties).size).toBe(k.properties.length);
    for (const name of k.properties) expect(PROPERTY_NAMES).toContain(name);
    for (const c of [k.color.r, k.color.g, k.color.b]) expect(c >= 0 && c <= 1).toBe(true);
    for (const name of PROPERTY_NAMES) {
      const values = kindDefault(type, name);
      expect(values.length).toBe(PROPERTIES[name].components.length);
      for (const v of values) expect(v >= PROPERTIES[name].min && v <= PROPERTIES[name].max).toBe(true);
    }
    // An object made without values is a valid one.
    expect(propertiesProblem(new SceneObject(1, type).properties())).toBeNull();
  });

  it("lays out each kind's channels in the order of its properties, each slot naming its own", () => {
    for (const type of OBJECT_TYPES) {
      const slots = kindChannels(type);
      expect(slots.map((s) => s.index)).toEqual(slots.map((_, i) => i));
      expect(slots.map((s) => s.type)).toEqual(KINDS[type].properties.flatMap((name) => PROPERTIES[name].components.map((_, i) => channelName(PROPERTIES[name], i))));
      const object = new SceneObject(1, type);
      expect(object.channels.map((c) => c.type)).toEqual(slots.map((s) => s.type));
    }
  });

  it('has a target kind and an aiming kind, and no kind both', () => {
    expect(OBJECT_TYPES.some((t) => KINDS[t].aims)).toBe(true);
    expect(OBJECT_TYPES.some((t) => KINDS[t].canBeTarget)).toBe(true);
    expect(OBJECT_TYPES.filter((t) => KINDS[t].aims && KINDS[t].canBeTarget)).toEqual([]);
  });
});
