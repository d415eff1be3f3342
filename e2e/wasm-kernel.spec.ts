import { expect, test } from '@playwright/test';
import { OVERLAPPING_SUMS_WASM } from '../src/core/allan/overlapping-sums-wasm.ts';
import { tid } from './support.ts';

/**
 * Issue 18: the Allan kernel's WebAssembly (core/allan/wasm-kernel.ts) compiles in the built app:
 * the page's CSP allows it ('wasm-unsafe-eval'), and so does the app's worker, where the analyses
 * run. Refused, the JS kernel would run silently (same numbers, 2.5× slower): this is the check.
 */
test('the WebAssembly Allan kernel compiles on the page and in the worker under the production CSP', async ({ page }) => {
  const refused: string[] = [];
  page.on('console', (m) => {
    if (/WebAssembly|wasm-unsafe-eval|Content Security Policy/i.test(m.text())) refused.push(m.text());
  });
  await page.goto('./');
  await expect(tid(page, 'home-record')).toBeVisible();
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(csp).toMatch(/script-src 'self' 'wasm-unsafe-eval'/); // the production build (not the dev server)
  const compile = (base64: string) => {
    try {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      const exports = new WebAssembly.Instance(new WebAssembly.Module(bytes), { env: { progress: () => undefined } }).exports;
      return typeof exports.overlappingSums;
    } catch (e) {
      return String(e);
    }
  };
  expect(await page.evaluate(compile, OVERLAPPING_SUMS_WASM)).toBe('function');
  // the app's worker starts with the first screen that asks it something (the sessions list)
  await tid(page, 'tab-sessions').click();
  await expect.poll(() => page.workers().length).toBeGreaterThan(0);
  for (const w of page.workers()) expect(await w.evaluate(compile, OVERLAPPING_SUMS_WASM)).toBe('function');
  expect(refused).toEqual([]);
});
