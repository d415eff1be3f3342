import { spawnSync } from 'node:child_process';
import { mkdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createRng } from '../../src/core/random/seeded.ts';
import { phyphoxExport, sensorLoggerExport } from '../core/import/fixtures.ts';

const root = join('.cache', 'test', 'cli-folder');
rmSync(root, { recursive: true, force: true });
mkdirSync(root, { recursive: true });
const cli = (...args: string[]) => spawnSync('node', ['scripts/cli.mjs', ...args], { encoding: 'utf8' });

function writeFolder(name: string, files: Record<string, string>): string {
  const dir = join(root, name);
  for (const [rel, text] of Object.entries(files)) {
    mkdirSync(dirname(join(dir, rel)), { recursive: true });
    writeFileSync(join(dir, rel), text);
  }
  return dir;
}

/** Exit 2, nothing on stdout, one line on stderr that names `name`. */
function refused(path: string, name: string): string {
  const r = cli('info', path, '--json');
  expect(r.status).toBe(2);
  expect(r.stdout).toBe('');
  const lines = r.stderr.trim().split('\n');
  expect(lines).toHaveLength(1);
  expect(lines[0]).toContain(`inertial-lab info: ${name}`);
  return lines[0];
}

describe('cli on unzipped exports (folders)', () => {
  it('a phyphox export folder (Accelerometer.csv, Gyroscope.csv, meta/time.csv, meta/device.csv)', () => {
    const dir = writeFolder('Simple experiment 2024-03-01 10-20-30', phyphoxExport({ durationS: 3, pause: { atS: 1, lostS: 0.5 } }).files);
    const r = cli('info', dir, '--json');
    expect(r.stderr).toBe('');
    const info = JSON.parse(r.stdout);
    expect(info.source_format).toBe('phyphox');
    expect(info.samples).toBe(300);
    expect(info.gaps.map((g: { reason: string }) => g.reason)).toEqual(['pause']);
    expect(info.mean.acc_z_mps2).toBeCloseTo(9.78, 2); // σ/√300 ≈ 6e-4
  });

  it('a Sensor Logger export folder (iOS: Accelerometer.csv + Gravity.csv, no gravity-inclusive file)', () => {
    const dir = writeFolder('2024-01-01_10-00-00', sensorLoggerExport({ platform: 'ios', durationS: 2, accFiles: ['Accelerometer'], gravity: true }).files);
    const r = cli('info', dir, '--json');
    expect(r.stderr).toBe('');
    const info = JSON.parse(r.stdout);
    expect(info.source_format).toBe('sensor-logger');
    expect(info.mean.acc_z_mps2).toBeCloseTo(9.78, 2);
    // every command reads folders through load-recording
    expect(cli('allan', dir, '--json').status).toBe(0);
  });

  it('any other folder, and every other odd input, exits 2 with one line (never 1)', () => {
    expect(refused(writeFolder('not-an-export', { 'prices.csv': 'item,price\nbread,2\n', 'a.txt': 'x' }), 'not-an-export')).toMatch(
      /neither a phyphox nor a Sensor Logger export \(CSV files: prices\.csv\); the CSV files of an unzipped export/,
    );
    const empty = join(root, 'empty');
    mkdirSync(empty, { recursive: true });
    expect(refused(empty, 'empty')).toMatch(/the folder is empty/);
    const rng = createRng(5);
    const junk = Uint8Array.from({ length: 4000 }, () => Math.floor(rng.uniform() * 256));
    const random = join(root, 'random');
    mkdirSync(random, { recursive: true });
    writeFileSync(join(random, 'a.bin'), junk);
    writeFileSync(join(random, 'b.csv'), junk);
    refused(random, 'random');
    refused(join(random, 'a.bin'), 'a.bin');
    refused(join(root, 'does-not-exist'), 'does-not-exist');
    const loop = join(root, 'loop');
    mkdirSync(loop, { recursive: true });
    symlinkSync('.', join(loop, 'self'));
    symlinkSync('b-link', join(root, 'a-link'));
    symlinkSync('a-link', join(root, 'b-link'));
    refused(loop, 'loop');
    expect(refused(join(root, 'a-link'), 'a-link')).toMatch(/symbolic links/);
    if (spawnSync('mkfifo', [join(root, 'fifo')]).status === 0) expect(refused(join(root, 'fifo'), 'fifo')).toMatch(/neither a file nor a folder/);
  });

  it('a problem inside a folder names folder/file, line and field', () => {
    const files = phyphoxExport({ durationS: 1 }).files;
    const lines = files['Gyroscope.csv'].split('\n');
    lines[3] = lines[3].replace(/^([^,]+),/, '$1,oops');
    const dir = writeFolder('Bad', { ...files, 'Gyroscope.csv': lines.join('\n') });
    expect(refused(dir, 'Bad')).toMatch(/^inertial-lab info: Bad\/Gyroscope\.csv, line 4, field Gyroscope x \(rad\/s\): /);
  });
});
