import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without types
import { compiledModuleTs, OUT } from '../../scripts/build-wasm.mjs';

describe('the WebAssembly Allan kernel', () => {
  it('overlapping-sums-wasm.ts is overlapping-sums.wat compiled (node scripts/build-wasm.mjs writes it)', async () => {
    expect(readFileSync(OUT, 'utf8')).toBe(await compiledModuleTs());
  });
});
