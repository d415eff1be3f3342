import { expect, test } from '@playwright/test';
import { flatPhoneCsv } from './csv.ts';
import { tid } from './support.ts';

test('the app loads offline after one visit, lazily loaded screens included', async ({ page, context }) => {
  await page.goto('./');
  await expect(tid(page, 'home-record')).toBeVisible();
  await page.evaluate(async () => {
    const reg = await navigator.serviceWorker.ready;
    return reg.active?.state;
  });
  // let the service worker take control and finish precaching
  await page.reload();
  await expect.poll(() => page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
  await context.setOffline(true);
  await page.reload();
  await expect(tid(page, 'home-record')).toBeVisible();
  for (const tab of ['sessions', 'settings', 'record']) {
    await tid(page, `tab-${tab}`).click();
    await expect(page.locator('main h2')).toBeVisible();
  }
  // the worker, the importer and the lazily loaded Plotly chunk all come from the cache
  const csv = flatPhoneCsv(120, 'offline import');
  await tid(page, 'tab-sessions').click();
  await tid(page, 'import-file').setInputFiles({ name: 'offline.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
  await tid(page, 'import-save').click();
  await tid(page, 'session-row').filter({ hasText: 'offline import' }).click();
  await expect(tid(page, 'plot-channels').locator('.main-svg').first()).toBeVisible({ timeout: 20_000 });
  await context.setOffline(false);
});
