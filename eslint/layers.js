/**
 * The layer rule of the house style, as an ESLint rule: each folder of src/ may import only from
 * the layers below it,
 *
 *   core  <-  sensors, storage, worker  <-  ui  <-  main.ts;   cli -> core
 *
 * Imports are resolved to paths (so `../../ui/x.ts` from deep inside core is caught, which a
 * pattern on the import string is not). Packages are not this rule's business (see the
 * no-restricted-imports rules in eslint.config.js).
 */
import { dirname, relative, resolve, sep } from 'node:path';

/** Which src/ layers each layer may import from (itself included). */
export const ALLOWED = {
  core: ['core'],
  sensors: ['sensors', 'core'],
  storage: ['storage', 'core'],
  worker: ['worker', 'storage', 'core'],
  ui: ['ui', 'worker', 'storage', 'sensors', 'core'],
  cli: ['cli', 'core'],
  'main.ts': ['ui', 'worker', 'storage', 'sensors', 'core'],
};

/** The layer of a path under src/ (undefined outside src/ or for files not in a layer). */
function layerOf(srcDir, file) {
  const rel = relative(srcDir, file);
  if (rel.startsWith('..') || rel === '') return undefined;
  const top = rel.split(sep)[0];
  return top in ALLOWED ? top : undefined;
}

export const layersPlugin = {
  rules: {
    'allowed-imports': {
      meta: {
        type: 'problem',
        docs: { description: 'src/ layers import only from the layers below them (house style)' },
        schema: [],
        messages: { forbidden: 'src/{{from}} may not import from src/{{to}} (layers: core <- sensors, storage, worker <- ui <- main.ts; cli -> core)' },
      },
      create(context) {
        const srcDir = resolve(context.cwd, 'src');
        const from = layerOf(srcDir, context.filename);
        if (!from) return {};
        const check = (node, source) => {
          if (typeof source !== 'string' || !source.startsWith('.')) return;
          const to = layerOf(srcDir, resolve(dirname(context.filename), source));
          if (to && !ALLOWED[from].includes(to)) context.report({ node, messageId: 'forbidden', data: { from, to } });
        };
        return {
          ImportDeclaration: (node) => check(node, node.source.value),
          ExportNamedDeclaration: (node) => node.source && check(node, node.source.value),
          ExportAllDeclaration: (node) => check(node, node.source.value),
          ImportExpression: (node) => node.source.type === 'Literal' && check(node, node.source.value),
        };
      },
    },
  },
};
