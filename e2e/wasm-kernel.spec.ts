import { expect, test } from '@playwright/test';
import { OVERLAPPING_SUMS_WASM } from '../src/core/allan/overlapping-sums-wasm.ts';
import { ROW_SCANNER_WASM } from '../src/core/csv/row-scanner-wasm.ts';
import { tid } from './support.ts';

/**
 * Issue 18: core's WebAssembly (the Allan kernel, core/allan/wasm-kernel.ts; the CSV row scanner,
 * core/csv/row-scanner.ts) compiles in the built app:
 * the page's CSP allows it ('wasm-unsafe-eval'), and so does the app's worker, where the analyses
 * run. Refused, the JS kernel would run silently (same numbers, 2.5× slower): this is the check.
 */
test('the WebAssembly modules compile on the page and in the worker under the production CSP', async ({ page }) => {
  const refused: string[] = [];
  page.on('console', (m) => {
    if (/WebAssembly|wasm-unsafe-eval|Content Security Policy/i.test(m.text())) refused.push(m.text());
  });
  await page.goto('./');
  await expect(tid(page, 'home-record')).toBeVisible();
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(csp).toMatch(/script-src 'self' 'wasm-unsafe-eval'/); // the production build (not the dev server)
  const compile = (modules: string[]) =>
    modules.map((base64) => {
      try {
        const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        const exports = new WebAssembly.Instance(new WebAssembly.Module(bytes), { env: { progress: () => undefined } }).exports;
        return Object.keys(exports).sort().join(' ');
      } catch (e) {
        return String(e);
      }
    });
  const modules = [OVERLAPPING_SUMS_WASM, ROW_SCANNER_WASM];
  const exported = ['memory overlappingSums phase32 phase64', 'lastTime memory scanRows stoppedAt'];
  expect(await page.evaluate(compile, modules)).toEqual(exported);
  // the app's worker starts with the first screen that asks it something (the sessions list)
  await tid(page, 'tab-sessions').click();
  await expect.poll(() => page.workers().length).toBeGreaterThan(0);
  for (const w of page.workers()) expect(await w.evaluate(compile, modules)).toEqual(exported);
  expect(refused).toEqual([]);
});
