import { expect, test, type Page } from '@playwright/test';
import { tid } from './support.ts';

/**
 * Cancel and the job runner (issue 16: a no-op cancel left the specs green; issue 15 item 16: a
 * language switch silently cancelled a running analysis, and Cancel said "cancelled" for a run
 * that had finished). The cancel acts on every τ of 20 minutes of the 2-hour example, seconds of
 * work, so it lands mid-way; the language switch holds the Allan result back instead (the
 * WebAssembly kernel ends a dense run in about a second). Waits are on the progress bar's value.
 */

async function openAllan(page: Page) {
  await page.goto('./');
  await tid(page, 'add-examples').click();
  await expect(tid(page, 'examples-done')).toBeVisible({ timeout: 60_000 });
  await tid(page, 'exp-allan').click();
  const option = tid(page, 'allan-session').locator('option', { hasText: 'Allan variance: 2 h static' });
  await tid(page, 'allan-session').selectOption(await option.getAttribute('value'));
}

/** The progress bar's value (the worker's fraction done). */
const fraction = (page: Page) => tid(page, 'allan-progress').evaluate((el) => (el as HTMLProgressElement).value);

test('cancel mid-way: the analysis stops below 100 %, nothing is kept (no results, the report has no run on screen), the next run works', async ({ page }) => {
  test.setTimeout(180_000);
  await openAllan(page);
  // every τ of the first 20 minutes (72 000 samples: ~1.3e9 second differences, under the 'all'
  // grid's limit): several seconds even with the WebAssembly kernel, so the cancel lands mid-way
  await tid(page, 'allan-grid').selectOption('all');
  await tid(page, 'allan-from').fill('0');
  await tid(page, 'allan-to').fill('1200');
  const sessionId = await tid(page, 'allan-session').inputValue();
  await tid(page, 'allan-run').click();
  await tid(page, 'allan-guess-white_noise').click(); // answered, but the run will not finish: not kept
  // polled every 20 ms: the dense run computes for about a second here, and the cancel must land in it
  await expect.poll(() => fraction(page), { timeout: 60_000, intervals: [20] }).toBeGreaterThan(0.02); // past reading: computing
  await tid(page, 'allan-cancel').click();
  const cancelled = tid(page, 'allan-cancelled');
  await expect(cancelled).toContainText('cancelled and stopped', { timeout: 30_000 });
  // a cancel that did not stop the worker would end in results ("had already finished"), not here
  const stoppedAt = Number(await cancelled.getAttribute('data-fraction'));
  expect(stoppedAt).toBeGreaterThan(0.02);
  expect(stoppedAt).toBeLessThan(1);
  await expect(tid(page, 'allan-results')).toBeEmpty();
  await expect(tid(page, 'allan-finished-first')).toHaveCount(0);

  // the next run (octave grid, the whole record) completes, with results
  await tid(page, 'allan-grid').selectOption('octave');
  await tid(page, 'allan-from').fill('');
  await tid(page, 'allan-to').fill('');
  await tid(page, 'allan-run').click();
  await tid(page, 'allan-guess-skip').click();
  await expect(tid(page, 'allan-coef-table')).toBeVisible({ timeout: 60_000 });
  await expect(tid(page, 'allan-cancelled')).toHaveCount(0);
  // the cancelled run's answer was not stored: the report (of the finished run) has no prediction
  await page.goto(`./#/report/allan/${encodeURIComponent(sessionId)}`);
  await expect(tid(page, 'report-ready')).toBeVisible({ timeout: 60_000 });
  await expect(tid(page, 'report-no-prediction')).toBeVisible();
});

test('a language switch during an analysis: it goes on, its progress and results in the new language (phone)', async ({ page }) => {
  test.setTimeout(180_000);
  // The Allan result is held back on its way to the page (holdAllanResult), so for the page the
  // run is still going when the language changes, however fast the machine: the WebAssembly
  // kernel finished the dense run between two polls of the bar. Every other reply passes.
  await page.addInitScript(holdWorkerReplies);
  await openAllan(page);
  await tid(page, 'allan-grid').selectOption('dense');
  await page.evaluate(() => ((window as unknown as { __holdAllan: boolean }).__holdAllan = true));
  await tid(page, 'allan-run').click();
  await expect.poll(() => fraction(page), { timeout: 60_000 }).toBeGreaterThan(0.02);
  const before = await fraction(page);
  await tid(page, 'language-switch').click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'zh-CN');
  // the same job, adopted by the new mount, still running, its labels Chinese
  await expect(tid(page, 'allan-carried')).toHaveText('切换语言时分析继续进行。');
  await expect(tid(page, 'allan-cancelled')).toHaveCount(0);
  await expect(tid(page, 'allan-cancel')).toHaveText('取消');
  expect(await fraction(page)).toBeGreaterThanOrEqual(before); // it goes on from where it was, never from 0
  await page.evaluate(() => (window as unknown as { __release(): void }).__release());
  await tid(page, 'allan-guess-skip').click();
  await expect(tid(page, 'allan-coef-table')).toBeVisible({ timeout: 90_000 });
  await expect(tid(page, 'allan-results-title')).toContainText('结果');
});

/**
 * Holds the worker's replies to the page (Comlink's return messages on the Worker object) while
 * `__hold` is set; progress comes through its own MessagePort and is not held. So a Cancel can be
 * pressed after the worker has finished but before its result arrives, every time.
 */
function holdWorkerReplies() {
  const w = window as unknown as { __hold: boolean; __holdAllan: boolean; __held: (() => void)[]; __release(): void };
  w.__hold = false;
  w.__holdAllan = false; // only the reply that carries an Allan result (an object with sample_rate_hz and axes)
  w.__held = [];
  w.__release = () => {
    w.__hold = false;
    w.__holdAllan = false;
    for (const f of w.__held.splice(0)) f();
  };
  const carriesAllan = (v: unknown, depth = 0): boolean =>
    !!v && typeof v === 'object' && depth < 5 &&
    (('sample_rate_hz' in v && 'axes' in v) || Object.values(v).some((x) => carriesAllan(x, depth + 1)));
  const add = Worker.prototype.addEventListener;
  Worker.prototype.addEventListener = function (this: Worker, type: string, fn: EventListenerOrEventListenerObject, opts?: boolean | AddEventListenerOptions) {
    if (type !== 'message' || typeof fn !== 'function') return add.call(this, type, fn, opts);
    const held = (e: Event) => w.__hold || (w.__holdAllan && carriesAllan((e as MessageEvent).data));
    return add.call(this, type, (e: Event) => (held(e) ? w.__held.push(() => fn.call(this, e)) : fn.call(this, e)), opts);
  } as typeof Worker.prototype.addEventListener;
}

test('Cancel pressed once the worker has finished: the results are shown and the screen says the run had finished', async ({ page }) => {
  test.setTimeout(120_000);
  await page.addInitScript(holdWorkerReplies);
  await openAllan(page);
  await tid(page, 'allan-grid').selectOption('octave');
  await page.evaluate(() => ((window as unknown as { __hold: boolean }).__hold = true));
  await tid(page, 'allan-run').click();
  await tid(page, 'allan-guess-skip').click();
  // the worker's last progress report (100 %, phase done) comes right before its result
  await expect.poll(() => fraction(page), { timeout: 60_000 }).toBe(1);
  await tid(page, 'allan-cancel').click();
  await page.evaluate(() => (window as unknown as { __release(): void }).__release());
  await expect(tid(page, 'allan-finished-first')).toContainText('already finished', { timeout: 30_000 });
  await expect(tid(page, 'allan-cancelled')).toHaveCount(0);
  await expect(tid(page, 'allan-coef-table')).toBeVisible();
});
