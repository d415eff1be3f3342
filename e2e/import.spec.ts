import { expect, test } from '@playwright/test';
import { sessionCsvText } from '../src/core/csv/session-csv-format.ts';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { phyphoxExport, phyphoxZip, sensorLoggerExport, TRUTH_ACC, TRUTH_GYRO } from '../tests/core/import/fixtures.ts';
import { smallRecording, tid } from './support.ts';

async function chooseFile(page: import('@playwright/test').Page, name: string, mimeType: string, buffer: Buffer) {
  await page.goto('./#/sessions');
  await tid(page, 'import-file').setInputFiles({ name, mimeType, buffer });
}

test('a CSV with a bad row is refused with its line and field, and nothing is stored', async ({ page }) => {
  const good = sessionCsvText(smallRecording(200));
  const lines = good.split('\n');
  const headerAt = lines.findIndex((l) => l.startsWith('time_s'));
  lines[headerAt + 51] = lines[headerAt + 51].replace(/,9\.8,/, ',oops,');
  await chooseFile(page, 'bad.csv', 'text/csv', Buffer.from(lines.join('\n')));
  await expect(tid(page, 'import-error')).toContainText(`bad.csv, line ${headerAt + 52}, field acc_z_mps2: "oops" is not a number`);
  await expect(tid(page, 'session-row')).toHaveCount(0);
});

test('an app CSV imports after showing what was detected', async ({ page }) => {
  await chooseFile(page, 'good.csv', 'text/csv', Buffer.from(sessionCsvText(smallRecording(300))));
  await expect(tid(page, 'import-detected')).toContainText('inertial-lab-csv');
  await expect(tid(page, 'import-detected')).toContainText('300');
  await tid(page, 'import-save').click();
  await expect(tid(page, 'import-done')).toBeVisible();
  await expect(tid(page, 'session-row')).toHaveCount(1);
  await tid(page, 'session-row').click();
  await expect(tid(page, 'info-samples')).toHaveText('300');
  await expect(tid(page, 'info-means')).toContainText('acc_z_mps2 9.8000');
});

test('a phyphox ZIP export imports with its gyro in deg/s and merged onto the accelerometer times', async ({ page }) => {
  await chooseFile(page, 'Raw Data 2024-01-01 10-00-00.zip', 'application/zip', Buffer.from(phyphoxZip({ durationS: 5 })));
  await expect(tid(page, 'import-detected')).toContainText('phyphox');
  await tid(page, 'import-save').click();
  await tid(page, 'session-row').click();
  const text = (await tid(page, 'info-means').textContent()) ?? '';
  const mean = (k: string) => Number(new RegExp(`${k} (-?[\\d.]+)`).exec(text)?.[1]);
  // 500 samples with 0.01 m/s² and 0.001 rad/s (0.057 °/s) noise: 5 σ of the mean is 2.2e-3 m/s², 0.013 °/s
  expect(Math.abs(mean('acc_z_mps2') - TRUTH_ACC[2])).toBeLessThan(2.5e-3);
  expect(Math.abs(mean('gyro_x_dps') - (TRUTH_GYRO[0] * 180) / Math.PI)).toBeLessThan(0.015); // rad/s → deg/s
});

test('several files of one phyphox export chosen at once import as one export', async ({ page }) => {
  const { files } = phyphoxExport({ durationS: 3 });
  await page.goto('./#/sessions');
  await tid(page, 'import-file').setInputFiles(['Accelerometer.csv', 'Gyroscope.csv'].map((name) => ({ name, mimeType: 'text/csv', buffer: Buffer.from(files[name]) })));
  await expect(tid(page, 'import-detected')).toContainText('phyphox-folder');
  await expect(tid(page, 'import-detected')).toContainText('300');
});

test('a Sensor Logger export folder (folder picker) imports, with meta files mapped like the ZIP entries', async ({ page }) => {
  const dir = join('.cache', 'test', 'e2e-folder', '2024-01-01_10-00-00');
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  for (const [name, text] of Object.entries(sensorLoggerExport({ platform: 'ios', durationS: 2, accFiles: ['Accelerometer'], gravity: true }).files)) {
    writeFileSync(join(dir, name), text);
  }
  await page.goto('./#/sessions');
  await tid(page, 'import-folder').setInputFiles(dir);
  await expect(tid(page, 'import-detected')).toContainText('sensor-logger-folder');
  await expect(tid(page, 'import-detected')).toContainText('Accelerometer.csv + Gravity.csv');
  await tid(page, 'import-save').click();
  await expect(tid(page, 'import-done')).toBeVisible();
});

test('a folder that is not an export is refused with a sentence naming it', async ({ page }) => {
  const dir = join('.cache', 'test', 'e2e-folder', 'Holiday photos');
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'list.csv'), 'item,price\nbread,2\n');
  await page.goto('./#/sessions');
  await tid(page, 'import-folder').setInputFiles(dir);
  await expect(tid(page, 'import-error')).toContainText('Holiday photos: a folder that is neither a phyphox nor a Sensor Logger export (CSV files: list.csv)');
  await expect(tid(page, 'session-row')).toHaveCount(0);
});

test('a phyphox import keeps each sensor on its own clock through IndexedDB: the Allan test uses them', async ({ page }) => {
  // gyro and accelerometer at 100 Hz, stamps 2.4 ms apart: the merged gyro is interpolated
  await chooseFile(page, 'own clocks.zip', 'application/zip', Buffer.from(phyphoxZip({ durationS: 60, accHz: 100, gyroHz: 100 })));
  await tid(page, 'import-save').click();
  await tid(page, 'session-row').click();
  await expect(tid(page, 'info-samples')).toBeVisible();
  const sessionId = page.url().split('/').pop()!;
  await page.goto(`./#/allan/${sessionId}`);
  await expect(tid(page, 'allan-span-proposal')).toHaveAttribute('data-span-s', /\d/);
  await tid(page, 'allan-run').click();
  await tid(page, 'allan-guess-white_noise').click();
  await expect(tid(page, 'allan-results-title')).toBeVisible({ timeout: 30_000 });
  await expect(tid(page, 'allan-notes')).toContainText('analysed on their own clocks (100.000 Hz and 100.000 Hz)');
  await expect(tid(page, 'allan-notes')).toContainText('Gyroscope: timestamps follow a 100.000 Hz clock');
});
