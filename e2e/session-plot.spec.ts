import { expect, test, type Page } from '@playwright/test';
import { sessionCsvText } from '../src/core/csv/session-csv-format.ts';
import { flatPhoneCsv } from './csv.ts';
import { tid } from './support.ts';

/** Plotly's state of the session figure (the graph div's data and full layout). */
function figure(page: Page) {
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="plot-channels"]') as unknown as {
      data: { x: ArrayLike<number>; visible?: boolean | string }[];
      _fullLayout: { xaxis: { range: [number, number] } };
    };
    return { firstTimeS: gd.data.map((d) => d.x[0]), visible: gd.data.map((d) => d.visible ?? true), xRange: gd._fullLayout.xaxis.range };
  });
}

/**
 * Issue 18: the session's six channels are one Plotly figure (two subplots, one time axis), not two.
 * What the student sees and can do stays: both titles, an x/y/z legend, a zoom that re-reads the
 * zoomed span at full detail (refine), for both sensors at once.
 */
test('the session plot: both sensors in one figure; a zoom in the gyro refines both, the legend hides an axis in both', async ({ page }) => {
  // 10 min at 60 Hz: 36 000 samples, decimated to one min/max bucket per pixel, so a zoom reads new data
  const n = 36_000;
  const csv = sessionCsvText({
    timeS: Float64Array.from({ length: n }, (_, i) => i / 60),
    accMps2: [Float64Array.from({ length: n }, (_, i) => Math.sin(i / 500)), new Float64Array(n), new Float64Array(n).fill(9.8)],
    gyroDps: [new Float64Array(n), Float64Array.from({ length: n }, (_, i) => Math.cos(i / 700)), new Float64Array(n)],
    steps: [], gaps: [], meta: { sourceFormat: 'inertial-lab-csv', name: 'plot check' },
  });
  await page.goto('./#/sessions');
  await tid(page, 'import-file').setInputFiles({ name: 'plot.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
  await tid(page, 'import-save').click();
  await tid(page, 'session-row').filter({ hasText: 'plot check' }).click();
  await expect(tid(page, 'session-plot')).toHaveAttribute('data-ready', 'true', { timeout: 20_000 });

  const fig = tid(page, 'plot-channels');
  await expect(tid(page, 'session-plot').locator('.js-plotly-plot')).toHaveCount(1); // ONE figure (was two)
  await expect(fig.locator('.subplot.xy')).toHaveCount(1);
  await expect(fig.locator('.subplot.xy2')).toHaveCount(1);
  await expect(fig.locator('.gtitle')).toHaveText('Accelerometer: specific force (m/s²)');
  await expect(fig.locator('.annotation')).toHaveText('Gyroscope: angular rate (°/s)');
  await expect(fig.locator('.xtitle')).toHaveText('time (s)');
  await expect(fig.locator('.legend .traces')).toHaveCount(3);
  const before = await figure(page);
  expect(before.firstTimeS).toEqual([0, 0, 0, 0, 0, 0]);
  expect(before.xRange[1]).toBeGreaterThan(599); // the whole 600 s

  // a horizontal drag across the gyro's subplot, 40 % → 60 % of the width, once the summary above
  // the plot is filled in (it comes after the plot and moves it down)
  await expect(tid(page, 'info-samples')).toHaveText(String(n));
  await expect(tid(page, 'session-export')).toBeVisible();
  await fig.scrollIntoViewIfNeeded();
  const drag = fig.locator('.draglayer .xy2 .nsewdrag');
  const b = (await drag.boundingBox())!;
  const y = b.y + b.height / 2;
  await page.mouse.move(b.x + b.width * 0.4, y);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width * 0.5, y, { steps: 5 });
  await page.mouse.move(b.x + b.width * 0.6, y, { steps: 5 });
  await page.mouse.up();
  // the shared time axis: ~240–360 s (±10 s: the drag's pixel rounding on a ~300 px axis)
  await expect.poll(async () => (await figure(page)).xRange[0]).toBeGreaterThan(230);
  const zoomed = await figure(page);
  expect(zoomed.xRange[0]).toBeLessThan(250);
  expect(zoomed.xRange[1]).toBeGreaterThan(350);
  expect(zoomed.xRange[1]).toBeLessThan(370);
  // refine: every trace, accelerometer and gyro, now starts inside the zoomed span (not at 0 s)
  await expect.poll(async () => Math.min(...(await figure(page)).firstTimeS)).toBeGreaterThanOrEqual(zoomed.xRange[0] - 1);

  // the legend's x: hidden in both sensors
  await fig.locator('.legend .traces').first().click();
  await expect.poll(async () => (await figure(page)).visible).toEqual(['legendonly', true, true, 'legendonly', true, true]);
});

/**
 * Issue 18: the list's idle prefetch draws a small figure off screen to warm Plotly
 * (channel-plot.ts warmChannelPlot) and removes it: nothing of it stays in the page.
 */
test('the sessions list warms Plotly off screen and leaves no figure behind', async ({ page }) => {
  const csv = flatPhoneCsv(600, 'warm check');
  await page.goto('./#/sessions');
  await tid(page, 'import-file').setInputFiles({ name: 'warm.csv', mimeType: 'text/csv', buffer: Buffer.from(csv) });
  await tid(page, 'import-save').click();
  await expect(tid(page, 'session-row').filter({ hasText: 'warm check' })).toBeVisible({ timeout: 20_000 });
  await page.waitForFunction(() => performance.getEntriesByName('sessions:prefetched').length > 0, undefined, { timeout: 30_000 });
  expect(await page.evaluate(() => document.querySelectorAll('.js-plotly-plot, .plot-container').length)).toBe(0);
  // (Plotly's own text-measuring svg, off screen too, stays: every page that plots has it)
  expect(await page.evaluate(() => document.querySelectorAll('body > div[aria-hidden="true"][style*="-10000px"]').length)).toBe(0);
});
