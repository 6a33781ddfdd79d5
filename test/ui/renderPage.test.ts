import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

/**
 * The project's modules a module loads, itself included, following the imports that stay in the JavaScript (an
 * `import type` goes; with verbatimModuleSyntax, an import of types named one by one stays, as a module loaded).
 */
function moduleGraph(entry: string): Set<string> {
  const seen = new Set<string>();
  const visit = (file: string) => {
    if (seen.has(file)) return;
    seen.add(file);
    const source = ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.Latest, true);
    const specifiers: string[] = [];
    const walk = (node: ts.Node) => {
      if (ts.isImportDeclaration(node) && !node.importClause?.isTypeOnly) specifiers.push((node.moduleSpecifier as ts.StringLiteral).text);
      if (ts.isExportDeclaration(node) && !node.isTypeOnly && node.moduleSpecifier) specifiers.push((node.moduleSpecifier as ts.StringLiteral).text);
      if (ts.isCallExpression(node) && node.expression.kind === ts.SyntaxKind.ImportKeyword && ts.isStringLiteral(node.arguments[0]!)) specifiers.push(node.arguments[0].text);
      ts.forEachChild(node, walk);
    };
    walk(source);
    for (const specifier of specifiers.filter((s) => s.startsWith('.'))) {
      const base = join(dirname(file), specifier).replace(/\.js$/, '');
      const resolved = [`${base}.ts`, `${base}.tsx`].find((f) => existsSync(f));
      if (!resolved) throw new Error(`${file} imports ${specifier}, which is no module of the project`);
      visit(resolved);
    }
  };
  visit(entry);
  return new Set([...seen].map((f) => relative('.', f)));
}

describe('the render page', () => {
  it('draws with a SceneRenderer alone: neither the editor nor its viewport is among the modules it loads', () => {
    const modules = moduleGraph('src/ui/renderPage.ts');
    expect([...modules].filter((m) => m.startsWith('src/viewport/') || m.startsWith('src/editor/'))).toEqual([]);
    expect(modules).toContain('src/three/SceneRenderer.ts');
  });

  it('finds what a module loads through others (the check above would pass on a graph that missed them)', () => {
    const modules = moduleGraph('src/viewport/Viewport.ts');
    expect(modules).toContain('src/viewport/SessionScene.ts');
    expect(modules).toContain('src/viewport/MotionPathView.ts');
    expect(modules).toContain('src/three/SceneRenderer.ts');
  });
});
