import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';

/**
 * Issue 14's acceptance check: a 2-h 60 Hz browser-like recording (dispatch jitter, 2 % of
 * events up to 3 frames late) against the same sensor samples on a perfect clock (the simulator
 * generates every sensor sample whatever the delivery, so the two share their data).
 */
const root = join(__dirname, '../..');
const cli = (...args: string[]) => spawnSync('node', ['scripts/cli.mjs', ...args], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 26 });
let dir = '';
const json = (...args: string[]) => {
  const r = cli(...args, '--json');
  expect(r.stderr).toBe('');
  expect(r.status).toBe(0);
  return JSON.parse(r.stdout);
};

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'late-frames-'));
  const sim = (out: string, ...extra: string[]) => {
    const r = cli('simulate', 'static', '--preset', 'current-phone', '--duration', '7200', '--seed', '21', '--out', join(dir, out), ...extra);
    expect(r.status).toBe(0);
  };
  sim('browser.csv', '--timing', 'browser');
  sim('perfect.csv');
}, 120_000);

describe('a 2-hour browser recording with late frames', () => {
  it('info: no gaps, the late frames counted apart, the same rate as allan', () => {
    const info = json('info', join(dir, 'browser.csv'));
    expect(info.gaps).toEqual([]);
    expect(info.late_frames.missed).toBeGreaterThan(0.01 * 432_000); // the recording really has them
    expect(info.late_frames.fraction_of_time).toBeLessThan(0.05);
    const allan = json('allan', join(dir, 'browser.csv'));
    expect(allan.sample_rate_hz).toBe(info.sample_rate_hz); // one timing model
    expect(allan.span.missed_frames).toBe(info.late_frames.missed);
  }, 60_000);

  it('allan: analyses ≥ 95 % of it, and its coefficients match the perfect clock within their uncertainties', () => {
    const b = json('allan', join(dir, 'browser.csv'));
    const p = json('allan', join(dir, 'perfect.csv'));
    expect(b.span.duration_s).toBeGreaterThan(0.95 * 7200);
    expect(b.span.timing).toBe('on-grid');
    let compared = 0;
    for (const ax of Object.keys(p.axes)) {
      for (const term of ['white_noise', 'bias_instability', 'random_walk']) {
        const cp = p.axes[ax].coefficients[term];
        const cb = b.axes[ax].coefficients[term];
        if (!cp || !cb) continue; // identified in one record only: compared below where both read it
        // both estimates come from almost the same samples, so their own uncertainties bound the
        // difference; 2σ of the two combined (a 68 % σ each) keeps the check at 95 %
        const sigma = Math.hypot(cp.uncertainty, cb.uncertainty);
        expect(Math.abs(cb.value - cp.value), `${ax} ${term}`).toBeLessThan(2 * sigma);
        compared++;
      }
    }
    expect(compared).toBeGreaterThanOrEqual(6); // white noise on every axis at least
  }, 60_000);
});
