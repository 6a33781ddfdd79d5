import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { failureLine, main } from '../../src/cli/cli.js';
import { printable } from '../../src/core/printable.js';
import { readScene, readSceneBytes } from '../../src/io/readScene.js';

/**
 * What the command line says of a failure is one line, has no character a terminal would obey (controls, escapes,
 * direction marks) and is at most 500 characters, whatever the input.
 */
// eslint-disable-next-line no-control-regex
const OBEYED = /[\u0000-\u001f\u007f-\u009f\u202a-\u202e\u2066-\u2069]/u;

function expectSayable(line: string): void {
  expect(line).not.toMatch(OBEYED);
  expect(line.length).toBeLessThanOrEqual(500);
  expect(line.length).toBeGreaterThan(0);
}

/** The failure of running the command with `argv`, as it prints it. */
async function failure(argv: string[]): Promise<string> {
  const noise = () => {};
  try {
    await main(argv, noise, noise);
  } catch (error) {
    return failureLine(error);
  }
  throw new Error(`${JSON.stringify(argv)} did not fail`);
}

/** Any text, controls and escapes and direction marks among the characters, long or short. */
const hostile = fc.string({
  unit: fc.oneof(fc.constantFrom('\n', '\r', '\t', '\u001b', '\u0007', '\u009b', '\u0085', '\u202e', '\u2066', '\u007f', ']', '['), fc.string({ unit: 'binary', minLength: 1, maxLength: 1 })),
  maxLength: 2000,
});

const head = '<?xml version="1.0" encoding="UTF-8"?>\n<AnimationPlaygroundFile Version="6"><Scene><Time FrameStart="0" FrameEnd="48" FrameCurrent="0" FramesPerSecond="24"/><ObjectIndex>';
const escapeXml = (text: string) =>
  [...text].map((c) => (c === '<' || c === '&' || c === '"' || c.codePointAt(0)! < 0x20 || (c.codePointAt(0)! >= 0x7f && c.codePointAt(0)! <= 0x9f) ? `&#x${c.codePointAt(0)!.toString(16)};` : c)).join('');

describe('failures are said on one line, bounded, with nothing a terminal would obey', () => {
  it('for any file name the command is given', async () => {
    await fc.assert(
      fc.asyncProperty(hostile, async (name) => expectSayable(await failure(['info', `/nonexistent/${name}`]))),
      { numRuns: 200 },
    );
  });

  it('for any scene file: names, values and bytes of any kind', () => {
    fc.assert(
      fc.property(hostile, hostile, fc.uint8Array({ maxLength: 300 }), (name, value, bytes) => {
        const sayings: string[] = [];
        const attempt = (read: () => unknown) => {
          try {
            read();
          } catch (error) {
            sayings.push(failureLine(error));
          }
        };
        // A name of any characters, then a value that is refused, and an element and an attribute of unknown names.
        attempt(() => readScene(`${head}<Object Type="Cube" Id="1" Name="${escapeXml(name)}" Visible="${escapeXml(value)}"/></ObjectIndex></Scene></AnimationPlaygroundFile>`));
        attempt(() => readScene(`${head}<x${name.replace(/[^\p{L}]/gu, '')}y/></ObjectIndex></Scene></AnimationPlaygroundFile>`));
        attempt(() => readSceneBytes(bytes));
        for (const line of sayings) expectSayable(line);
      }),
      { numRuns: 300 },
    );
  });

  it('an element name of a megabyte makes a message of a line, which names it cut', () => {
    const name = `e${'x'.repeat(1_000_000)}`;
    let message = '';
    try {
      readScene(`${head}<${name}/></ObjectIndex></Scene></AnimationPlaygroundFile>`);
    } catch (error) {
      message = failureLine(error);
    }
    expectSayable(message);
    expect(message).toMatch(/unknown element <exxxx+…>/);
  });

  it('info shows a name with C1 controls as their escapes, and a refusal of one with ESC as its escape', async () => {
    const lines: string[] = [];
    const { mkdtempSync, writeFileSync } = await import('node:fs');
    const { join } = await import('node:path');
    const { tmpdir } = await import('node:os');
    const file = join(mkdtempSync(join(tmpdir(), 'apg-names-')), 'scene.apg.xml');
    writeFileSync(file, `${head}<Object Type="Locator" Id="1" Name="red&#x9b;31mtext&#x85;end" Visible="1" RotationMode="XYZ"><Color r="1" g="1" b="0"/><CurrentTransformation><Vector3D x="0" y="0" z="0"/></CurrentTransformation><CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation><CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale><Pivot><Vector3D x="0" y="0" z="0"/></Pivot><KeyframeIndex/></Object></ObjectIndex></Scene></AnimationPlaygroundFile>`);
    expect(await main(['info', file], (t) => lines.push(t))).toBe(0);
    const shown = lines.join('');
    expect(shown).toContain('"red\\x9b31mtext\\x85end"');
    expect(shown).not.toMatch(/[\u0085\u009b]/);
    // An XML 1.1 file may carry ESC, which the name refuses: the refusal shows it as its escape.
    writeFileSync(file, `<?xml version="1.1" encoding="UTF-8"?>${head.slice(head.indexOf('\n'))}<Object Type="Locator" Id="1" Name="&#x1b;[31mred&#x1b;]0;title&#x7;" Visible="1" RotationMode="XYZ"/></ObjectIndex></Scene></AnimationPlaygroundFile>`);
    const said = await failure(['info', file]);
    expectSayable(said);
    expect(said).toContain('U+001B');
  });

  it('printable cuts at its bound with "…", never inside an escape', () => {
    expect(printable('a\nb')).toBe('a\\nb');
    expect(printable('x'.repeat(10), 10)).toBe('x'.repeat(10));
    expect(printable('x'.repeat(11), 10)).toBe(`${'x'.repeat(9)}…`);
    expect(printable(`${'x'.repeat(7)}\u001b`, 10)).toBe(`${'x'.repeat(7)}…`);
  });
});
