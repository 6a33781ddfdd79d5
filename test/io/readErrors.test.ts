import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { FILE_VERSION } from '../../src/io/fileFormat.js';
import { writeScene } from '../../src/io/writeScene.js';
import { SEED_FILE } from '../support/fuzzCorpus.js';
import { lineOf, readError } from '../support/readRefusal.js';

const BALL = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');

/** Replaces the first match in the example and returns the broken file. */
function broken(search: string | RegExp, replacement: string): string {
  const text = BALL.replace(search, replacement);
  expect(text).not.toBe(BALL);
  return text;
}


describe('a broken file gives an error that says what and where', () => {
  const cases: [string, string, RegExp, string | null][] = [
    ['not well-formed', broken('</Scene>', '</Scen>'), /mismatched|closing tag|Scen/, null],
    ['an unknown element', broken('<Pivot>', '<Pivot><Wobble/>'), /unknown element <Wobble>/, 'Wobble'],
    ['an unknown object type', broken('Type="Sphere"', 'Type="Donut"'), /unknown Type "Donut"/, 'Object'],
    ['an unknown channel type', broken('Type="TRANSLATE_Y"', 'Type="TRANSLATE_W"'), /unknown Type "TRANSLATE_W"/, 'Channel'],
    ['an unknown attribute', broken('Visible="1"', 'Visible="1" Glow="3"'), /unknown attribute Glow/, 'Object'],
    ['a missing id', broken('<Keyframe Id="5" ', '<Keyframe '), /attribute Id is missing/, 'Keyframe'],
    ['an unknown attribute of a key', broken('<Keyframe Id="5" ', '<Keyframe Id="5" Ease="in" '), /unknown attribute Ease/, 'Keyframe'],
    ['an unknown handle type', broken(/(<Keyframe Id="5" [^>]*)Handle="\w+"/, '$1Handle="SMOOTH"'), /unknown Handle "SMOOTH"/, 'Keyframe'],
    ['a missing frame', broken(/(<Keyframe Id="5" )Frame="\d+" /, '$1'), /attribute Frame is missing/, 'Keyframe'],
    ['an unknown attribute of a tangent', broken(/<InTangent x=/, '<InTangent z="1" x='), /unknown attribute z/, 'InTangent'],
    ['a missing tangent value', broken(/<OutTangent x="[^"]*" /, '<OutTangent '), /attribute x is missing/, 'OutTangent'],
    ['a duplicate id', broken('Keyframe Id="5"', 'Keyframe Id="3"'), /Id 3 is used twice/, 'Keyframe'],
    ['NaN', broken('Value="4"', 'Value="NaN"'), /Value="NaN" is not a finite number/, 'Keyframe'],
    ['Infinity', broken('y="-0.5"', 'y="Infinity"'), /y="Infinity" is not a finite number/, 'Vector3D'],
    ['a hex number', broken('Value="4"', 'Value="0x4"'), /not a finite number/, 'Keyframe'],
    ['an empty number', broken('Value="4"', 'Value=""'), /not a finite number/, 'Keyframe'],
    ['two keys on one frame', broken('Frame="12" Value="0.5"', 'Frame="0" Value="0.5"'), /two keys on frame 0/, 'Keyframe'],
    ['a camera target that is no locator', broken(/Target="\d+"/, 'Target="2"'), /targets 2, which is no Locator/, 'Object'],
    ['a camera target that does not exist', broken(/Target="\d+"/, 'Target="999"'), /targets 999, which is no Locator/, 'Object'],
    ['a target of an object that is no camera', broken('Id="2" Name="Ball"', 'Id="2" Name="Ball" Target="37"'), /only a Camera has a target, not Sphere 2/, 'Object'],
    ['an element in the wrong place', broken('<Color r="1"', '<Time/><Color r="1"'), /<Time> is not allowed inside <Object>/, 'Time'],
    ['a second Time', broken('<ObjectIndex>', '<Time/><ObjectIndex>'), /a second <Time>/, 'Time'],
    ['a colour out of range', broken('<Color r="1"', '<Color r="2"'), /between 0 and 1/, 'Color'],
    ['text content', broken('<ObjectIndex>', '<ObjectIndex>hello'), /unexpected text "hello"/, 'ObjectIndex'],
    ['an end before the start', broken('FrameEnd="48"', 'FrameEnd="-5"'), /end frame -5 lies before the start 0/, 'Time'],
    ['a keyed scale of a camera', broken(/(<Object Type="Camera"[\s\S]*?<KeyframeIndex>)/, '$1<Channel Type="SCALE_X"><Keyframe Id="9000" Frame="1" Value="2"/></Channel>'), /a Camera has no SCALE_X channel/, 'Channel'],
    ['an empty channel the kind lacks', broken(/(<Object Type="Locator"[\s\S]*?<KeyframeIndex>)/, '$1<Channel Type="LENS"/>'), /a Locator has no LENS channel/, 'Channel'],
    ['an unknown channel', broken(/(<Object Type="Sphere"[\s\S]*?<KeyframeIndex>)/, '$1<Channel Type="TRANSLATE_W"/>'), /unknown Type "TRANSLATE_W"/, 'Channel'],
    ['an unknown static value', broken(/(<Object Type="Sphere"[\s\S]*?)<KeyframeIndex>/, '$1<Value Channel="FOCUS" Value="1"/><KeyframeIndex>'), /unknown Channel "FOCUS"/, 'Value'],
    ['a static value the kind lacks', broken(/(<Object Type="Sphere"[\s\S]*?)<KeyframeIndex>/, '$1<Value Channel="LENS" Value="35"/><KeyframeIndex>'), /a Sphere has no LENS channel/, 'Value'],
    ['a static value beyond its bounds', broken(/(<Object Type="Camera"[\s\S]*?)<KeyframeIndex>/, '$1<Value Channel="CLIP_START" Value="0"/><KeyframeIndex>'), /clip start lies between 0.000001 and .*, not 0/, 'Value'],
    ['a second static value of a channel', broken(/(<Object Type="Camera"[\s\S]*?)<KeyframeIndex>/, '$1<Value Channel="LENS" Value="35"/><KeyframeIndex>'), /a second value of LENS/, 'Value'],
  ];

  for (const [what, text, message, element] of cases) {
    it(`names ${what}`, () => {
      const error = readError(text);
      expect(error.message).toMatch(message);
      expect(error.message).toMatch(/^line \d+/);
      if (element) expect(error.element).toBe(element);
    });
  }

  it('names the line of the offending element', () => {
    const text = broken('Keyframe Id="5" Frame="0" Value="4"', 'Keyframe Id="5" Frame="0" Value="four"');
    expect(readError(text).line).toBe(lineOf(text, 'Value="four"'));
  });

  it('names the line of the object whose target breaks a rule, though the rule is checked at the end', () => {
    const text = broken('Id="2" Name="Ball"', 'Id="2" Name="Ball" Target="37"');
    expect(readError(text).line).toBe(lineOf(text, 'Target="37"'));
  });

  it('names the line of the second key on a frame', () => {
    const text = broken('Frame="12" Value="0.5"', 'Frame="0" Value="0.5"');
    expect(readError(text).line).toBe(lineOf(text, 'Frame="0" Value="0.5"'));
  });
});

describe('hostile files', () => {
  it('refuses a DOCTYPE without expanding anything (billion laughs)', () => {
    const laughs =
      '<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">]>\n' +
      '<AnimationPlaygroundFile><Scene><Time FrameStart="0" FrameEnd="1"/><ObjectIndex>' +
      '<Object Type="Cube" Id="1" Name="&lol2;"/></ObjectIndex></Scene></AnimationPlaygroundFile>';
    const error = readError(laughs);
    expect(error.message).toMatch(/DOCTYPE is not allowed/);
    expect(error.line).toBe(2);
  });

  it('refuses an external entity', () => {
    const text = '<!DOCTYPE x [<!ENTITY e SYSTEM "file:///etc/passwd">]><AnimationPlaygroundFile/>';
    expect(readError(text).message).toMatch(/DOCTYPE/);
  });

  it('refuses an undefined entity reference', () => {
    expect(readError(broken('Name="Ball"', 'Name="&secret;"')).message).toMatch(/entity/);
  });

  it('refuses a file over the size limit, and the limit can be set', () => {
    expect(readError(BALL, { maxBytes: 1000 }).message).toMatch(/larger than the limit of 1000 bytes/);
    expect(() => readScene(BALL, { maxBytes: BALL.length })).not.toThrow();
    // Multi-byte characters count as the bytes they take in UTF-8.
    const wide = BALL.replace('Name="Ball"', `Name="${'ä'.repeat(600)}"`);
    expect(readError(wide, { maxBytes: wide.length + 300 }).message).toMatch(/larger than the limit/);
  });
});

describe('the size limit counts UTF-8 bytes exactly', () => {
  it('for any text: at its byte length it passes the check, one byte below it is refused', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 60 }), fc.string({ unit: 'grapheme-ascii', maxLength: 5 }), (wide, ascii) => {
        const text = `${ascii}${wide}`;
        const bytes = Buffer.byteLength(text);
        if (text.length === 0) return;
        const sizeError = (maxBytes: number) => {
          try {
            readScene(text, { maxBytes });
            return false;
          } catch (error) {
            return /larger than the limit/.test((error as Error).message);
          }
        };
        expect(sizeError(bytes)).toBe(false);
        expect(sizeError(bytes - 1)).toBe(true);
      }),
    );
  });
});

describe('limits', () => {
  it('refuses a scene over the object or key limit, naming the limit', () => {
    expect(readError(BALL, { maxObjects: 3 }).message).toMatch(/more objects than the limit of 3/);
    expect(readError(BALL, { maxKeys: 10 }).message).toMatch(/more than 10 keys, the most a scene may have/);
    expect(() => readScene(BALL, { maxObjects: 4, maxKeys: 38 })).not.toThrow();
  });
});

describe('versions', () => {
  it('reads the seed file of figure 28 (no Version) with the seed defaults', () => {
    const seed = SEED_FILE;
    const scene = readScene(seed);
    expect(scene.time).toEqual({ frameStart: 0, frameEnd: 24, framesPerSecond: 24 });
    expect(scene.frameCurrent).toBe(24);
    const plane = scene.objects[0]!;
    expect(plane.name).toBe('Plane 1');
    expect(plane.scale).toEqual({ x: 8, y: 8, z: 8 });
    const [ease, locked] = plane.channel('TRANSLATE_Y').keys;
    expect(ease!.handle).toBe('AUTO_CLAMPED');
    expect(locked!.handle).toBe('ALIGNED');
    // Locked tangents are collinear after loading: the in-tangent turns to the out-tangent.
    expect(locked!.inTangent.y / locked!.inTangent.x).toBeCloseTo(locked!.outTangent.y / locked!.outTangent.x, 12);
    // Written in the current version, and read back the same.
    const text = writeScene(scene);
    expect(text).toContain(`Version="${FILE_VERSION}"`);
    expect(writeScene(readScene(text))).toBe(text);
  });

  it('refuses a newer version with a clear message', () => {
    const error = readError(BALL.replace(`Version="${FILE_VERSION}"`, `Version="${FILE_VERSION + 1}"`));
    expect(error.message).toMatch(`version ${FILE_VERSION + 1}, newer than this program reads (up to ${FILE_VERSION})`);
    expect(error.line).toBe(2);
  });

  it('refuses a version that is no whole number', () => {
    expect(readError(BALL.replace(`Version="${FILE_VERSION}"`, 'Version="2.5"')).message).toMatch(/Version must be a whole number/);
  });
});
