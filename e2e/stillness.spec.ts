import { expect, test } from '@playwright/test';
import { sessionCsvText } from '../src/core/csv/session-csv-format.ts';
import { simulateScenario } from '../src/core/sim/simulate.ts';
import { tid } from './support.ts';

/**
 * Issue 14, stillness: a handled phone (still 10 s, turned and tilted at 100–280 °/s for 7.2 s,
 * still 20 s; Chrome's rounding) on the leveling results screen: the screen says where it
 * moved and shades it on the plot; the longest still span, or a span dragged on the plot, gives
 * angles from a still phone.
 */
test('leveling a handled phone: where it moved, then a still span picked', async ({ page }) => {
  const rec = simulateScenario('handled', { preset: 'current-phone-chrome', seed: 5 }).recording;
  await page.goto('./#/sessions');
  await tid(page, 'import-file').setInputFiles({ name: 'handled.csv', mimeType: 'text/csv', buffer: Buffer.from(sessionCsvText(rec)) });
  await tid(page, 'import-save').click();
  await tid(page, 'session-row').click();
  await tid(page, 'analyse-leveling').click();

  const results = tid(page, 'level-results');
  await expect(results).toHaveAttribute('data-state', 'moved');
  await expect(tid(page, 'level-motion')).toContainText(/step all: the phone moved between 10\.\d s and 1[67]\.\d s \(up to 2\d\d °\/s\)/);
  await expect(tid(page, 'level-plot-acc')).toHaveAttribute('data-moving', '1');
  await expect(tid(page, 'level-plot-acc').locator('.shapelayer path')).toHaveCount(2); // the step "all" and the moving span

  // the longest still span: after the handling, to the end
  const useLongest = tid(page, 'level-use-longest');
  await expect(useLongest).toContainText(/17\.\d–37\.\d s/);
  const box = await useLongest.boundingBox();
  expect(box!.height).toBeGreaterThanOrEqual(44);
  await useLongest.click();
  await expect(results).toHaveAttribute('data-state', 'still');
  await expect(tid(page, 'level-motion')).toHaveCount(0);
  expect(Number(await tid(page, 'level-from').inputValue())).toBeGreaterThan(17);
  const roll = Number((await tid(page, 'lv-raw-all-roll').textContent())!.replace('−', '-'));
  expect(Math.abs(roll)).toBeLessThan(2); // face up

  // back to the whole recording, then drag a span across the still part of the plot
  await tid(page, 'level-span-whole').click();
  await expect(results).toHaveAttribute('data-state', 'moved');
  const drag = tid(page, 'level-plot-acc').locator('.nsewdrag').first();
  await tid(page, 'level-plot-acc').scrollIntoViewIfNeeded();
  const b = (await drag.boundingBox())!;
  const y = b.y + b.height / 2;
  await page.mouse.move(b.x + b.width * 0.6, y);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width * 0.75, y, { steps: 5 });
  await page.mouse.move(b.x + b.width * 0.9, y, { steps: 5 });
  await page.mouse.up();
  await expect(results).toHaveAttribute('data-state', 'still');
  const from = Number(await tid(page, 'level-from').inputValue());
  const to = Number(await tid(page, 'level-to').inputValue());
  expect(from).toBeGreaterThan(18);
  expect(to).toBeGreaterThan(from);
  expect(to).toBeLessThan(38);
});
