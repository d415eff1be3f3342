import { expect, test } from '@playwright/test';
import { enableVirtualSensors, setReadings, tid } from './support.ts';

/**
 * Issue 14: a recording from CDP sensors with realistic timing. The page's main thread is kept
 * busy for 40–110 ms at a time (what a phone does when it renders, collects garbage or is
 * throttled), so Chrome's 60 Hz devicemotion timer delivers late and drops ticks. The live
 * counters, the saved session and the Allan span must agree: late frames are counted, not gaps.
 */
test('late and dropped frames: the same gap count live and saved, and the Allan span covers the recording', async ({ page, context }) => {
  const cdp = await enableVirtualSensors(context, page);
  await setReadings(cdp, { x: 0.31, y: -0.52, z: 9.81 }, { x: 0.01, y: 0.0001, z: -0.02 });
  await page.goto('./#/record');
  await tid(page, 'record-source').selectOption('phone');
  await tid(page, 'record-name').fill('e2e late frames');
  await tid(page, 'record-start').click();
  await expect(tid(page, 'live-rate')).toBeVisible({ timeout: 10_000 });

  // the stimulus: 12 stalls of the main thread, each followed by a quiet stretch
  await page.evaluate(async () => {
    for (let k = 0; k < 12; k++) {
      const until = performance.now() + 40 + ((k * 37) % 70);
      while (performance.now() < until) {
        /* busy: no event is dispatched meanwhile */
      }
      await new Promise((r) => setTimeout(r, 350));
    }
  });
  // wait until the counters have refreshed after the last stall (they update once a second)
  const samplesNow = Number(await tid(page, 'live-samples').textContent());
  await expect.poll(async () => Number(await tid(page, 'live-samples').textContent()), { timeout: 10_000 }).toBeGreaterThan(samplesNow + 90);
  expect(Number(await tid(page, 'live-late').textContent())).toBeGreaterThan(0); // the stalls made late frames
  expect(Number(await tid(page, 'live-gaps').textContent())).toBe(0);
  await tid(page, 'record-stop').click();
  // the recorder's own counts at the stop, as the screen says them
  const liveGaps = Number(await tid(page, 'record-saved-gaps').textContent());
  const liveLate = Number(await tid(page, 'record-saved-late').textContent());
  await tid(page, 'record-open-session').click();

  await expect(tid(page, 'session-title')).toHaveText('e2e late frames');
  const gapsRow = tid(page, 'info-gaps');
  const savedLate = Number(await tid(page, 'info-late').locator('[data-count]').getAttribute('data-count'));
  expect(liveGaps).toBe(0);
  await expect(gapsRow).toContainText(/none|无/);
  // the same FrameClock live and saved, but the live one's period comes from the first 2 s and the
  // saved one's from the whole record: under this VM's load Chrome's stamps scatter by ~30 % of a
  // frame, and a borderline frame can settle either way (same data replayed: 55 vs 56)
  expect(Math.abs(savedLate - liveLate)).toBeLessThanOrEqual(Math.max(3, 0.15 * liveLate));

  const sessionId = page.url().split('/').pop()!;
  await page.goto(`./#/allan/${sessionId}`);
  const proposal = tid(page, 'allan-span-proposal');
  await expect(proposal).toHaveAttribute('data-span-s', /\d/);
  const spanS = Number(await proposal.getAttribute('data-span-s'));
  const recordS = Number(await proposal.getAttribute('data-record-s'));
  expect(spanS).toBe(recordS); // the whole recording: late frames do not split it
  expect(recordS).toBeGreaterThan(5);
});
