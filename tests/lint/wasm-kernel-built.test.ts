import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without types
import { compiledModuleTs, MODULES } from '../../scripts/build-wasm.mjs';

describe('the WebAssembly modules of core', () => {
  for (const m of MODULES as { wat: string; out: string }[]) {
    it(`${m.out.split('/src/')[1]} is ${m.wat.split('/').pop()} compiled (node scripts/build-wasm.mjs writes it)`, async () => {
      expect(readFileSync(m.out, 'utf8')).toBe(await compiledModuleTs(m));
    });
  }
});
