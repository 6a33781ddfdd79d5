import js from '@eslint/js';
import globals from 'globals';
import reactHooks from 'eslint-plugin-react-hooks';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  { ignores: ['dist/', 'node_modules/', 'test/lint/fixtures/'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
    },
  },
  {
    files: ['src/ui/**', 'src/viewport/**', 'test/e2e/**', 'bench/browser/**', 'examples/**'],
    languageOptions: { globals: { ...globals.browser } },
    plugins: { 'react-hooks': reactHooks },
    rules: { 'react-hooks/rules-of-hooks': 'error', 'react-hooks/exhaustive-deps': 'warn' },
  },
  // The layers: core and io; then the three.js scene (src/three: the shapes, the player, glTF) beside the editor
  // engine; then the viewport, then the UI. Each imports only those before it; the UI alone mounts the viewport.
  // test/lint/layers.test.ts checks that a wrong import fails here.
  {
    // The core runs in Node and in the browser alike: no DOM, no three.js, no editor.
    files: ['src/core/**', 'src/io/**'],
    rules: { 'no-restricted-imports': ['error', { patterns: layerPatterns(['editor', 'three', 'viewport', 'ui'], true) }] },
  },
  {
    // A scene as three.js objects, for any page and for Node: no editor, no DOM of its own, no React.
    files: ['src/three/**'],
    rules: { 'no-restricted-imports': ['error', { patterns: [...layerPatterns(['editor', 'viewport', 'ui'], false), 'react', 'react/*', 'react-dom', 'react-dom/*'] }] },
  },
  {
    // The editor engine: the editor's state and rules, usable headless; the views subscribe to it.
    files: ['src/editor/**'],
    rules: { 'no-restricted-imports': ['error', { patterns: layerPatterns(['three', 'viewport', 'ui'], true) }] },
  },
  {
    files: ['src/viewport/**'],
    rules: { 'no-restricted-imports': ['error', { patterns: [...layerPatterns(['ui'], false), 'react', 'react-dom', 'react-dom/*'] }] },
  },
);

/** Import patterns of the given layers' folders, and of three.js and React when `libraries` is set. */
function layerPatterns(layers, libraries) {
  const folders = layers.flatMap((layer) => [`**/${layer}/*`, `**/${layer}`]);
  return libraries ? [...folders, 'three', 'three/*', 'react', 'react/*', 'react-dom', 'react-dom/*'] : folders;
}
