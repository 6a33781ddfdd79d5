import { readFileSync } from 'node:fs';
import { ESLint } from 'eslint';
import { describe, expect, it } from 'vitest';

/**
 * The dependency rule of the layers (core and io, editor and three, viewport, ui), enforced by the lint configuration: each
 * fixture is linted as if it stood at the given place in src/.
 */
const eslint = new ESLint();

async function restrictedImports(fixture: string, filePath: string): Promise<string[]> {
  const text = readFileSync(`test/lint/fixtures/${fixture}`, 'utf8');
  const [result] = await eslint.lintText(text, { filePath });
  return result!.messages.filter((m) => m.ruleId === 'no-restricted-imports').map((m) => m.message);
}

describe('layer dependencies', () => {
  it('refuse a viewport import of the UI', async () => {
    expect(await restrictedImports('viewportImportsUi.ts', 'src/viewport/Fixture.ts')).toHaveLength(1);
  });

  it('refuse an editor import of a view or of three.js', async () => {
    expect(await restrictedImports('editorImportsViewport.ts', 'src/editor/Fixture.ts')).toHaveLength(1);
    expect(await restrictedImports('editorImportsThree.ts', 'src/editor/Fixture.ts')).toHaveLength(1);
  });

  it('refuse a core import of the editor', async () => {
    expect(await restrictedImports('coreImportsEditor.ts', 'src/core/Fixture.ts')).toHaveLength(1);
  });

  it('refuse an import of the editor by the three.js scene, and let the viewport build on it', async () => {
    expect(await restrictedImports('threeImportsEditor.ts', 'src/three/Fixture.ts')).toHaveLength(1);
    expect(await restrictedImports('viewportImportsThreeScene.ts', 'src/viewport/Fixture.ts')).toEqual([]);
  });

  it('let the UI mount the viewport', async () => {
    expect(await restrictedImports('uiMountsViewport.ts', 'src/ui/Fixture.ts')).toEqual([]);
  });
});
