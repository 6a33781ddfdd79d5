import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { readScene, readSceneBytes } from '../../src/index.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene, writeSceneBytes } from '../../src/io/writeScene.js';

/** A small scene file whose object (on line 4) has this name, after the XML declaration `declaration`. */
const file = (declaration: string, name: string) =>
  `${declaration}\n<AnimationPlaygroundFile Version="3">\n  <Scene><Time/><ObjectIndex>\n    <Object Type="Cube" Id="1" Name="${name}"/>\n  </ObjectIndex></Scene>\n</AnimationPlaygroundFile>\n`;
const declaring = (encoding: string) => `<?xml version="1.0" encoding="${encoding}"?>`;

const utf8 = (text: string) => new TextEncoder().encode(text);
function utf16(text: string, order: 'LE' | 'BE', bom: boolean): Uint8Array {
  const bytes = new Uint8Array((text.length + (bom ? 1 : 0)) * 2);
  const view = new DataView(bytes.buffer);
  (bom ? `\ufeff${text}` : text).split('').forEach((_, i, units) => view.setUint16(i * 2, units[i]!.charCodeAt(0), order === 'LE'));
  return bytes;
}
/** ISO-8859-1: each character one byte, its code point. */
const latin1 = (text: string) => Uint8Array.from(text, (c) => c.charCodeAt(0));

const nameIn = (bytes: Uint8Array) => readSceneBytes(bytes).requireObject(1).name;
function refusal(bytes: Uint8Array): SceneFileError {
  try {
    readSceneBytes(bytes);
  } catch (error) {
    expect(error).toBeInstanceOf(SceneFileError);
    return error as SceneFileError;
  }
  throw new Error('the bytes were read');
}

describe('the bytes of a file are decoded in the encoding it declares, or refused (finding 11)', () => {
  it('reads UTF-8 with and without a byte order mark, UTF-16 in both byte orders with and without one', () => {
    const name = 'Größe ✓ 😀';
    expect(nameIn(utf8(file(declaring('UTF-8'), name)))).toBe(name);
    expect(nameIn(Uint8Array.from([0xef, 0xbb, 0xbf, ...utf8(file('', name))]))).toBe(name);
    for (const order of ['LE', 'BE'] as const) {
      expect(nameIn(utf16(file(declaring('UTF-16'), name), order, true))).toBe(name);
      expect(nameIn(utf16(file(declaring('UTF-16'), name), order, false))).toBe(name);
    }
  });

  it('reads ISO-8859-1 as ISO-8859-1: every byte its own code point, 0x80 to 0x9F too (not windows-1252)', () => {
    const name = 'Gr\u00f6\u00dfe \u00e9t\u00e9 \u0080\u009f\u00ff';
    expect(nameIn(latin1(file(declaring('ISO-8859-1'), name)))).toBe(name);
    expect(nameIn(latin1(file(declaring('latin1'), name)))).toBe(name);
    // Written back as UTF-8, it reads the same.
    const scene = readSceneBytes(latin1(file(declaring('iso-8859-1'), name)));
    expect(readSceneBytes(writeSceneBytes(scene)).requireObject(1).name).toBe(name);
  });

  it('refuses an encoding it does not read by its name, and a declaration the first bytes contradict', () => {
    expect(refusal(latin1(file(declaring('windows-1252'), 'x'))).message).toBe(
      'line 1: the file is in the encoding "windows-1252", which this program does not read: it reads UTF-8, UTF-16 and ISO-8859-1',
    );
    expect(refusal(utf8(file(declaring('Shift_JIS'), 'x'))).message).toMatch(/"Shift_JIS", which this program does not read/);
    expect(refusal(utf8(file(declaring('UTF-16'), 'x'))).message).toMatch(/declares encoding="UTF-16" but is not in UTF-16/);
    expect(refusal(utf16(file(declaring('UTF-8'), 'x'), 'LE', true)).message).toMatch(/is in UTF-16 \(its first bytes say so\) but declares encoding="UTF-8"/);
  });

  it('refuses invalid bytes with their line instead of turning them into U+FFFD', () => {
    const broken = (text: string, replace: number[]) => {
      const bytes = utf8(text);
      const at = bytes.indexOf(0x40); // "@" marks the place
      return Uint8Array.from([...bytes.subarray(0, at), ...replace, ...bytes.subarray(at + 1)]);
    };
    for (const [bytes, reason] of [
      [[0xff], /invalid UTF-8: byte 0xFF cannot start a UTF-8 character/],
      [[0xc3, 0x28], /invalid UTF-8: byte 0x28 cannot continue a UTF-8 character/],
      [[0xed, 0xa0, 0x80], /invalid UTF-8: byte 0xA0 cannot continue/], // an encoded surrogate
      [[0xc0, 0xaf], /invalid UTF-8: byte 0xC0 cannot start/], // an overlong "/"
    ] as const) {
      const error = refusal(broken(file(declaring('UTF-8'), 'a@b'), [...bytes]));
      expect([error.line, error.message]).toEqual([4, expect.stringMatching(reason)]);
    }
    const truncated = refusal(Uint8Array.from([...utf8(file('', 'x')), 0xf0, 0x9f]));
    expect([truncated.line, truncated.message]).toEqual([7, 'line 7: invalid UTF-8: the file ends inside the UTF-8 character that byte 0xF0 starts']);
    const lone = refusal(utf16(file(declaring('UTF-16'), 'a\ud800b'), 'BE', true));
    expect([lone.line, lone.message]).toEqual([4, 'line 4: invalid UTF-16: a UTF-16 high surrogate without its low one']);
    const ascii = refusal(latin1(file(declaring('US-ASCII'), 'caf\u00e9')));
    expect([ascii.line, ascii.message]).toEqual([4, 'line 4: invalid US-ASCII: byte 0xE9 is not ASCII']);
    // Windows and old Mac line ends count as the parser counts them.
    const crlf = refusal(broken(file('', 'a@b').replace(/\n/g, '\r\n'), [0xff]));
    const cr = refusal(broken(file('', 'a@b').replace(/\n/g, '\r'), [0xff]));
    expect([crlf.line, cr.line]).toEqual([4, 4]);
  });

  it('decodes piece by piece: a character split between pieces, progress in bytes, and what readScene reads', () => {
    const MiB = 1 << 20;
    // Objects named in ASCII up to an emoji whose four bytes straddle the first MiB, then more objects.
    const written = (names: string[]) => {
      const scene = new Scene();
      names.forEach((name, i) => scene.insertObject(new SceneObject(i + 1, 'Cube', { name })));
      for (let i = 0; i < 2000; i++) scene.insertObject(new SceneObject(names.length + i + 1, 'Sphere', { name: 'ü' }));
      return scene;
    };
    const emojiAt = (fillers: number) => {
      const text = writeScene(written(new Array<string>(fillers + 1).fill('')));
      return text.lastIndexOf('Name="', text.indexOf('Type="Sphere"')) + 'Name="'.length;
    };
    let fillers = Math.floor(MiB / (emojiAt(1) - emojiAt(0)));
    while (emojiAt(fillers) > MiB - 2) fillers--;
    let missing = MiB - 2 - emojiAt(fillers);
    const names = Array.from({ length: fillers }, () => {
      const length = Math.min(missing, 256);
      missing -= length;
      return 'x'.repeat(length);
    });
    const scene = written([...names, `${'a'.repeat(missing)}😀`]);
    const bytes = writeSceneBytes(scene);
    expect([...bytes.subarray(MiB - 2, MiB + 2)]).toEqual([...utf8('😀')]);
    const reports: number[] = [];
    const read = readSceneBytes(bytes, { onProgress: (done, total) => reports.push(done / total) });
    expect(read.objects[fillers]!.name.endsWith('😀')).toBe(true);
    expect(writeScene(read)).toBe(writeScene(scene));
    expect(writeScene(read)).toBe(writeScene(readScene(new TextDecoder().decode(bytes))));
    expect(reports.length).toBe(Math.ceil(bytes.length / MiB) + 1);
    expect(reports.at(-1)).toBe(1);
  });

  it('the command line reads the declared encoding and refuses invalid bytes, naming the file and the line', () => {
    const bin = 'dist/cli/main.js';
    if (!existsSync(bin)) throw new Error(`${bin} is missing: run npm run build (npm test does)`);
    const dir = mkdtempSync(join(tmpdir(), 'apg-encodings-'));
    const run = (...args: string[]) => spawnSync(process.execPath, [bin, ...args], { encoding: 'utf8' });
    const latin = join(dir, 'latin.apg.xml');
    writeFileSync(latin, latin1(file(declaring('ISO-8859-1'), 'K\u00e4se')));
    const converted = join(dir, 'converted.apg.xml');
    expect(run('convert', latin, converted).status).toBe(0);
    expect(readFileSync(converted, 'utf8')).toContain('Name="Käse"');
    const invalid = join(dir, 'invalid.apg.xml');
    // "Käse" in ISO-8859-1 in a file that declares no encoding, so UTF-8.
    writeFileSync(invalid, utf8(file('', 'K@se')).map((b) => (b === 0x40 ? 0xe4 : b)));
    const refused = run('convert', invalid, join(dir, 'not-written.apg.xml'));
    expect([refused.status, refused.stderr]).toEqual([1, `${invalid}: line 4: invalid UTF-8: byte 0x73 cannot continue a UTF-8 character\n`]);
    expect(existsSync(join(dir, 'not-written.apg.xml'))).toBe(false);
  });
});
