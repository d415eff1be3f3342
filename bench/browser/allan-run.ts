/**
 * The Allan test of the 8-h session in the built app, as a student runs it (issue 18): the Allan
 * screen open with its span proposed and its still-span plot drawn (the session read and its
 * stillness report made: worker/stillness-memo.ts), then Run → the job's result back on the page
 * (`allan-done`, shown while the predict-first card still waits for the student's guess). What
 * that includes beyond the job's compute: a fresh job worker and its chunk, the recording moved
 * to it (worker/movable-recording.ts), the result sent back. Median of 3 runs, each a new job.
 */
import type { Page } from 'playwright-core';

export interface AllanInApp {
  /** Run → `allan-done`, s. */
  runsS: number[];
  medianS: number;
  /** The analysis in the job itself (AllanSessionResult.jobComputeS), s: the same runs. */
  computeS: number[];
  medianComputeS: number;
}

export async function allanRunInApp(page: Page, url: string, sessionId: string): Promise<AllanInApp> {
  await page.goto('about:blank');
  await page.goto(`${url}#/allan/${sessionId}`);
  await page.waitForSelector('[data-testid="allan-span-proposal"][data-span-s]', { timeout: 120_000 });
  await page.waitForSelector('[data-testid="allan-span-plot"][data-state="ready"]', { timeout: 120_000 });
  await page.selectOption('[data-testid="allan-grid"]', 'octave');
  const runsS: number[] = [];
  const computeS: number[] = [];
  for (let k = 0; k < 3; k++) {
    const s = await page.evaluate(async () => {
      const done = () => document.querySelector('[data-testid="allan-done"]');
      const t0 = performance.now();
      const finished = new Promise<void>((ok) => {
        const obs = new MutationObserver(() => {
          if (done()) {
            obs.disconnect();
            ok();
          }
        });
        obs.observe(document.body, { subtree: true, childList: true });
      });
      (document.querySelector('[data-testid="allan-run"]') as HTMLButtonElement).click();
      await finished;
      return (performance.now() - t0) / 1000;
    });
    runsS.push(s);
    // the predict-first card is still up: Run is enabled again once the student has guessed
    await page.click('[data-testid="allan-guess-white_noise"]');
    await page.waitForSelector('[data-testid="allan-results-title"]');
    computeS.push(Number(await page.getAttribute('[data-testid="allan-results"]', 'data-job-compute-s')));
  }
  const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[1];
  return { runsS, medianS: median(runsS), computeS, medianComputeS: median(computeS) };
}
