import { expect, test } from '@playwright/test';
import { tid } from './support.ts';

/**
 * The paper's 8-hour Allan example (2.88 M samples at 100 Hz) on a phone-sized profile: opened
 * from the sessions screen it is generated in the worker with progress, stored in ~1 s chunks,
 * and the Allan screen analyses it. Times are printed (measured on the 2-core VM, README).
 */
test('the paper’s 8-hour Allan example is generated when first opened, stored, and analysed', async ({ page }) => {
  test.setTimeout(300_000);
  await page.goto('./#/');
  await tid(page, 'home-paper-examples').click();
  await expect(page).toHaveURL(/#\/sessions$/);
  const id = 'paper-allan-8h';
  await expect(tid(page, `paper-example-${id}`)).toContainText('8 h static');
  await expect(tid(page, `paper-example-${id}`)).toContainText(/2[,.\s ]?880[,.\s ]?000 samples/);

  const t0 = Date.now();
  await tid(page, `paper-example-make-${id}`).click();
  const bar = tid(page, `paper-example-progress-${id}`);
  await expect(bar).toBeVisible();
  // progress moves while it is made
  await expect.poll(async () => Number(await bar.getAttribute('value') ?? (await bar.evaluate((b: HTMLProgressElement) => b.value))), { timeout: 120_000 })
    .toBeGreaterThan(0.05);
  await expect(tid(page, `paper-example-stored-${id}`)).toBeVisible({ timeout: 240_000 });
  const genS = (Date.now() - t0) / 1000;
  console.log(`paper 8-h example: generated and stored in ${genS.toFixed(1)} s`);

  // stored like a recording: complete, 8 h at 100 Hz, in the list above
  const row = tid(page, 'session-row').filter({ hasText: 'The paper’s Allan test' });
  await expect(row).toHaveCount(1);
  await expect(row).toContainText(/2[,.\s ]?880[,.\s ]?000 samples/);
  await expect(row.locator('[data-testid="session-status"]')).toHaveCount(0);

  const t1 = Date.now();
  await tid(page, `paper-example-open-${id}`).click();
  await expect(page).toHaveURL(/#\/allan\//);
  await expect(tid(page, 'allan-session').locator('option:checked')).toContainText('The paper’s Allan test');
  await tid(page, 'allan-run').click();
  await expect(tid(page, 'allan-predict')).toBeVisible({ timeout: 60_000 });
  await tid(page, 'allan-guess-white_noise').click();
  await expect(tid(page, 'allan-results-title')).toBeVisible({ timeout: 180_000 });
  console.log(`paper 8-h example: Allan analysis shown ${((Date.now() - t1) / 1000).toFixed(1)} s after opening`);
  // the paper's logging app: the sensor's own clock, nothing late
  await expect(tid(page, 'allan-notes')).toContainText('2880000 samples at 100 Hz');
  await expect(tid(page, 'allan-notes')).toContainText('Timestamps follow a 100.000 Hz clock');
  await expect(tid(page, 'allan-notes')).toContainText('no late or dropped frames');
  await tid(page, 'allan-show-gyro').click();
  await expect(tid(page, 'allan-coef-value-gyro_x-white_noise')).toContainText('°/√h');
});

test('a paper example can be cancelled; nothing of it is kept, and it can be made again', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./#/sessions');
  const id = 'paper-calibration';
  await tid(page, `paper-example-make-${id}`).click();
  await expect(tid(page, `paper-example-progress-${id}`)).toBeVisible();
  await tid(page, `paper-example-cancel-${id}`).click();
  await expect(tid(page, `paper-example-${id}`)).toContainText('nothing of this example was kept');
  await expect(tid(page, 'session-row')).toHaveCount(0);
  // the short drift test of the paper: made, then it opens in the drift screen
  await tid(page, 'paper-example-make-paper-drift').click();
  await expect(tid(page, 'paper-example-stored-paper-drift')).toBeVisible({ timeout: 60_000 });
  await tid(page, 'paper-example-open-paper-drift').click();
  await expect(page).toHaveURL(/#\/drift\//);
});
