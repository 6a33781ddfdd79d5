import { describe, expect, it } from 'vitest';
import { kindChannels } from '../../src/core/kinds.js';
import { channelColour } from '../../src/ui/graph/drawGraph.js';

describe('curve colours', () => {
  it('X and R are red, Y and G green, Z and B blue; W and one-component channels have a colour of their own', () => {
    const colours = (type: 'Cube' | 'Camera') => new Map(kindChannels(type).map((slot) => [slot.type, channelColour(slot)]));
    const cube = colours('Cube');
    expect(cube.get('TRANSLATE_X')).toBe(cube.get('COLOR_R'));
    expect(cube.get('ROTATE_Y')).toBe(cube.get('COLOR_G'));
    expect(cube.get('SCALE_Z')).toBe(cube.get('COLOR_B'));
    expect(cube.get('QUATERNION_X')).toBe(cube.get('TRANSLATE_X'));
    expect(new Set([cube.get('TRANSLATE_X'), cube.get('TRANSLATE_Y'), cube.get('TRANSLATE_Z'), cube.get('QUATERNION_W')]).size).toBe(4);
    expect(colours('Camera').get('LENS')).toBe(cube.get('QUATERNION_W'));
  });
});
