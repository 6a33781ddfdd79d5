import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { linearFromSrgb, srgbFromLinear } from '../../src/core/colour.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { LEGACY_LENS, verticalFov } from '../../src/core/lens.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { FILE_VERSION } from '../../src/io/fileFormat.js';

/** The bouncing ball as version 4 wrote it: every object with the seed's nine channels, RotationOrder, no lens. */
const V4 = readFileSync('test/io/fixtures/bouncing-ball.v4.apg.xml', 'utf8');
/** The same scene as this version writes it (the example). */
const CURRENT = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');

describe('version 4 → 5', () => {
  it('reads RotationOrder as the rotation mode', () => {
    const scene = readScene(V4.replace('RotationOrder="XYZ"', 'RotationOrder="ZXY"'));
    expect(scene.objects[0]!.rotationMode).toBe('ZXY');
    expect(writeScene(scene)).toContain('RotationMode="ZXY"');
    expect(writeScene(scene)).not.toContain('RotationOrder');
  });

  it('keeps the fixed 40° vertical view at 16:9 of cameras from before lenses', () => {
    const camera = readScene(V4).objects.find((o) => o.type === 'Camera')!;
    expect(camera.lens).toBe(LEGACY_LENS);
    expect(verticalFov(camera.lens, 16 / 9)).toBeCloseTo(40, 12);
    // A version 5 camera without a lens has Blender's 50 mm.
    const v5 = CURRENT.replace(/<Value Channel="LENS" Value="28"\/>\n/, '');
    expect(readScene(v5).objects.find((o) => o.type === 'Camera')!.lens).toBe(50);
  });

  it('reads the colours, which were lit as linear values, as the sRGB ones that look the same; the background was sRGB already', () => {
    const old = V4.replace(/(<Object Type="Sphere"[^\n]*\n\s*)<Color [^>]*\/>/, '$1<Color r="0.5" g="0" b="1"/>');
    const scene = readScene(old);
    const ball = scene.objects.find((o) => o.type === 'Sphere')!;
    expect(ball.color).toEqual({ r: srgbFromLinear(0.5), g: 0, b: 1 });
    expect(linearFromSrgb(ball.color.r)).toBeCloseTo(0.5, 15);
    expect(scene.render.background).toEqual(readScene(CURRENT).render.background);
  });

  it('leaves out the empty channels a kind does not have, and still refuses keys on them', () => {
    const scene = readScene(V4);
    const locator = scene.objects.find((o) => o.type === 'Locator')!;
    expect(locator.channels.map((c) => c.type)).toEqual(['TRANSLATE_X', 'TRANSLATE_Y', 'TRANSLATE_Z', 'PATH_DISTANCE', 'PATH_BANK']);
    const keyed = V4.replace(
      /(<Object Type="Locator"[\s\S]*?)<Channel Type="SCALE_X" Extrapolation="CONSTANT"\/>/,
      '$1<Channel Type="SCALE_X"><Keyframe Id="9000" Frame="1" Value="2"/></Channel>',
    );
    expect(() => readScene(keyed)).toThrow(/a Locator has no SCALE_X channel/);
  });

  it('evaluates every channel as version 5 of the same scene does, but the lens, which the example sets to 28 mm', () => {
    const old = readScene(V4);
    const now = readScene(CURRENT);
    const a = new Evaluator(old);
    const b = new Evaluator(now);
    for (let f = -5; f <= 53; f += 0.5) {
      for (const object of now.objects) {
        for (const slot of object.slots) {
          if (slot.type === 'LENS') continue;
          expect(a.evaluateChannel(object.id, slot.type, f)).toBe(b.evaluateChannel(object.id, slot.type, f));
        }
      }
    }
  });

  it('writes the current version, which reads back byte for byte', () => {
    const text = writeScene(readScene(V4));
    expect(text).toContain(`Version="${FILE_VERSION}"`);
    expect(writeScene(readScene(text))).toBe(text);
  });
});

describe('version 5 → 6', () => {
  it('a version 5 file, from before parents, reads as a flat scene of the same curves', () => {
    const v5 = CURRENT.replace(`Version="${FILE_VERSION}"`, 'Version="5"');
    const scene = readScene(v5);
    expect(scene.objects.every((o) => o.parent === null && o.parentInverse === null)).toBe(true);
    expect(writeScene(scene)).toBe(CURRENT);
  });
});

describe('version 6 → 7', () => {
  it('a version 6 file, from before paths, reads as it was: no paths, no followers, the same curves', () => {
    const v6 = CURRENT.replace(`Version="${FILE_VERSION}"`, 'Version="6"');
    const scene = readScene(v6);
    const current = readScene(CURRENT);
    expect(scene.objects.every((o) => o.spline === null && o.follow === null)).toBe(true);
    const [a, b] = [new Evaluator(scene), new Evaluator(current)];
    const [va, vb] = [new Float64Array(a.outputLength), new Float64Array(b.outputLength)];
    for (let f = -5; f <= 55; f += 0.5) {
      a.evaluate(f, va);
      b.evaluate(f, vb);
      expect(va).toEqual(vb);
    }
    expect(writeScene(scene)).toBe(CURRENT);
  });
});

describe('versions 3 → 4, 2 → 3 and 1 → 2', () => {
  it('a version 3 file has no <Render>: the defaults', () => {
    const v3 = V4.replace('Version="4"', 'Version="3"').replace(/ {4}<Render [^\n]*\n/, '');
    const scene = readScene(v3);
    expect(scene.render.width).toBe(1280);
    expect(scene.objects.length).toBe(readScene(V4).objects.length);
  });

  it('a version 2 file reads as it is', () => {
    const v2 = V4.replace('Version="4"', 'Version="2"').replace(/ {4}<Render [^\n]*\n/, '');
    expect(writeScene(readScene(v2))).toBe(writeScene(readScene(V4.replace(/ {4}<Render [^\n]*\n/, ''))));
  });

  it("a version 1 (the seed's) key without a handle gets the seed's ease-in/ease-out, Locked the ALIGNED one", () => {
    const v1 = V4.replace(' Version="4"', '').replace(/ {4}<Render [^\n]*\n/, '')
      .replace(/ Handle="AUTO_CLAMPED"/g, '')
      .replace(/ Handle="ALIGNED"/g, ' Locked="1"');
    const scene = readScene(v1);
    const ball = scene.objects.find((o) => o.name === 'Ball')!;
    const handles = new Set(ball.channel('TRANSLATE_Y').keys.map((k) => k.handle));
    expect([...handles].every((h) => h === 'AUTO_CLAMPED' || h === 'ALIGNED' || h === 'FREE')).toBe(true);
    expect(handles.has('AUTO_CLAMPED')).toBe(true);
  });
});
