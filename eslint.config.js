import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';
import { layersPlugin } from './eslint/layers.js';

const impure = 'src/core must stay pure (house style): pass it in as an argument instead.';

export default tseslint.config(
  { ignores: ['dist/**', '.cache/**', 'node_modules/**', 'test-results/**', 'playwright-report/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      '@typescript-eslint/no-non-null-assertion': 'off',
    },
  },
  {
    files: ['src/**/*.ts'],
    plugins: { layers: layersPlugin },
    rules: { 'layers/allowed-imports': 'error' },
  },
  {
    files: ['src/**/*.ts'],
    ignores: ['src/ui/plots/**'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ group: ['plotly.js*'], message: 'Plotly is imported only under src/ui/plots/, lazily.' }] },
      ],
    },
  },
  {
    files: ['src/core/**/*.ts'],
    rules: {
      'no-restricted-globals': [
        'error',
        ...['window', 'document', 'indexedDB', 'self', 'localStorage', 'navigator', 'performance'].map((name) => ({
          name,
          message: impure,
        })),
      ],
      'no-restricted-properties': [
        'error',
        { object: 'Date', property: 'now', message: impure },
        { object: 'Math', property: 'random', message: impure },
      ],
      'no-restricted-imports': [
        'error',
        { patterns: [{ group: ['plotly.js*', 'idb', 'comlink', 'node:*', '../ui/*', '../storage/*'], message: impure }] },
      ],
    },
  },
);
