import js from '@eslint/js';
import globals from 'globals';
import reactHooks from 'eslint-plugin-react-hooks';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  { ignores: ['dist/', 'node_modules/'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
    },
  },
  {
    files: ['src/ui/**', 'src/viewport/**', 'test/e2e/**', 'bench/browser/**'],
    languageOptions: { globals: { ...globals.browser } },
    plugins: { 'react-hooks': reactHooks },
    rules: { 'react-hooks/rules-of-hooks': 'error', 'react-hooks/exhaustive-deps': 'warn' },
  },
  {
    // The core runs in Node and in the browser alike: no DOM, no three.js, no UI.
    files: ['src/core/**', 'src/io/**'],
    rules: {
      'no-restricted-imports': ['error', { patterns: ['three', 'three/*', 'react', 'react-dom', '*/ui/*', '*/viewport/*'] }],
    },
  },
);
