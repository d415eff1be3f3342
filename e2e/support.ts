import type { BrowserContext, CDPSession, Page } from '@playwright/test';
import type { Recording } from '../src/core/recording/recording.ts';

/** Page-object helpers for the end-to-end tests (locators by data-testid). */
export const tid = (page: Page, id: string) => page.locator(`[data-testid="${id}"]`);

export interface Xyz {
  x: number;
  y: number;
  z: number;
}

/**
 * CDP virtual sensors: Chrome then fires real, trusted devicemotion events at ~60 Hz with its
 * 0.1 rounding (docs/platform.md). Overrides must be enabled before the page adds listeners.
 */
export async function enableVirtualSensors(context: BrowserContext, page: Page): Promise<CDPSession> {
  await context.grantPermissions(['accelerometer', 'gyroscope']).catch(() => undefined);
  const cdp = await context.newCDPSession(page);
  for (const type of ['accelerometer', 'linear-acceleration', 'gyroscope']) {
    await cdp.send('Emulation.setSensorOverrideEnabled', { enabled: true, type: type as never });
  }
  return cdp;
}

export async function setReadings(cdp: CDPSession, accMps2: Xyz, gyroRps: Xyz): Promise<void> {
  await cdp.send('Emulation.setSensorOverrideReadings', { type: 'accelerometer' as never, reading: { xyz: accMps2 } });
  await cdp.send('Emulation.setSensorOverrideReadings', {
    type: 'linear-acceleration' as never,
    reading: { xyz: { x: 0, y: 0, z: 0 } },
  });
  await cdp.send('Emulation.setSensorOverrideReadings', { type: 'gyroscope' as never, reading: { xyz: gyroRps } });
}

/** Records all requests so a test can check that nothing leaves the app's origin. */
export function collectRequests(page: Page): string[] {
  const urls: string[] = [];
  page.on('request', (r) => urls.push(r.url()));
  return urls;
}

/** A short constant recording with one step, to write as a session CSV and import. */
export function smallRecording(n: number): Recording {
  const t = Float64Array.from({ length: n }, (_, i) => i / 100);
  const c = (v: number) => new Float64Array(n).fill(v);
  return {
    timeS: t, accMps2: [c(0.1), c(0.2), c(9.8)], gyroDps: [c(1), c(2), c(3)],
    steps: [{ label: 'pos1', startS: 0.1, endS: 0.5 }], gaps: [], meta: { sourceFormat: 'inertial-lab-csv', name: 'from a file' },
  };
}
