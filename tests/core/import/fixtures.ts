/**
 * Fixture builder: phyphox and Sensor Logger exports written from the layouts documented in
 * docs/formats.md (no real exports are committed). Seeded; fflate's zipSync.
 *
 * Truth (spec frame and sign, SI): a still phone with specific force TRUTH_ACC m/s² and a gyro
 * rate TRUTH_GYRO rad/s plus a slow sine on z (so interpolation has something to do), white
 * noise of ACC_SIGMA / GYRO_SIGMA when `noise` is on.
 */
import { strToU8, zipSync } from 'fflate';
import { createRng } from '../../../src/core/random/seeded.ts';

export const TRUTH_ACC = [0.31, -0.22, 9.78] as const;
export const TRUTH_GYRO = [0.011, -0.023, 0.037] as const;
export const GYRO_SINE_AMP = 0.1; // rad/s on z
export const GYRO_SINE_HZ = 0.5;
export const ACC_SIGMA = 0.01;
export const GYRO_SIGMA = 0.001;
export const G0 = 9.80665;

export function gyroTruth(tS: number): [number, number, number] {
  return [TRUTH_GYRO[0], TRUTH_GYRO[1], TRUTH_GYRO[2] + GYRO_SINE_AMP * Math.sin(2 * Math.PI * GYRO_SINE_HZ * tS)];
}

export type PhyphoxVariant = 'comma' | 'tab' | 'semicolon' | 'tab-comma' | 'semicolon-comma';
export const PHYPHOX_VARIANTS: PhyphoxVariant[] = ['comma', 'tab', 'semicolon', 'tab-comma', 'semicolon-comma'];

export interface Samples {
  timeS: number[];
  xyz: [number, number, number][];
}

/** Uniform samples from t0 at rateHz for durationS, values = truth(t) + noise. */
export function sampleSeries(
  t0: number, rateHz: number, durationS: number, truth: (t: number) => readonly number[], sigma: number, seed: number,
): Samples {
  const rng = createRng(seed);
  const n = Math.floor(durationS * rateHz);
  const timeS: number[] = [];
  const xyz: [number, number, number][] = [];
  for (let i = 0; i < n; i++) {
    const t = t0 + i / rateHz;
    const v = truth(t);
    timeS.push(t);
    xyz.push([v[0] + sigma * rng.normal(), v[1] + sigma * rng.normal(), v[2] + sigma * rng.normal()]);
  }
  return { timeS, xyz };
}

export interface PhyphoxOptions {
  variant?: PhyphoxVariant;
  platform?: 'android' | 'ios';
  durationS?: number;
  accHz?: number;
  gyroHz?: number;
  noise?: boolean;
  seed?: number;
  /** A pause at this experiment time lasting lostS of wall clock (experiment time does not count it). */
  pause?: { atS: number; lostS: number };
  /** Accelerometer row indices written as missing (NaN on Android, empty on iOS). */
  missingAccRows?: number[];
  /** Which sensor files to write. */
  files?: ('acc' | 'gyro' | 'linacc')[];
  startEpochS?: number;
}

const SEP: Record<PhyphoxVariant, string> = { comma: ',', tab: '\t', semicolon: ';', 'tab-comma': '\t', 'semicolon-comma': ';' };

/** A number as phyphox writes it: 10 significant digits, scientific (Android `1.751839330E-1`). */
export function phyphoxNumber(v: number, platform: 'android' | 'ios', decimalComma: boolean): string {
  let s = v.toExponential(9);
  s = platform === 'android' ? s.replace('e+', 'E').replace('e-', 'E-') : s;
  return decimalComma ? s.replace('.', ',') : s;
}

export function phyphoxHeader(kind: 'acc' | 'gyro' | 'linacc', platform: 'android' | 'ios'): string[] {
  const unit = kind === 'gyro' ? 'rad/s' : 'm/s^2';
  if (platform === 'ios') return ['Time (s)', ...['X', 'Y', 'Z'].map((a) => `${a} (${unit})`)];
  const q = kind === 'gyro' ? 'Gyroscope' : kind === 'linacc' ? 'Linear Acceleration' : 'Acceleration';
  const abs = kind === 'gyro' ? 'Absolute (rad/s)' : `Absolute acceleration (${unit})`;
  return ['Time (s)', ...['x', 'y', 'z'].map((a) => `${q} ${a} (${unit})`), abs];
}

/** One phyphox sensor CSV. */
export function phyphoxCsv(kind: 'acc' | 'gyro' | 'linacc', s: Samples, o: PhyphoxOptions, missing: number[] = []): string {
  const variant = o.variant ?? 'comma';
  const platform = o.platform ?? 'android';
  const sep = SEP[variant];
  const dc = variant.endsWith('-comma');
  const header = phyphoxHeader(kind, platform);
  const lines = [header.map((h) => `"${h}"`).join(sep)];
  const miss = new Set(missing);
  s.timeS.forEach((t, i) => {
    const v = s.xyz[i];
    const cells = [t, ...v].map((x) => phyphoxNumber(x, platform, dc));
    if (header.length === 5) cells.push(phyphoxNumber(Math.hypot(...v), platform, dc));
    if (miss.has(i)) cells[2] = platform === 'android' ? 'NaN' : '';
    lines.push(cells.join(sep));
  });
  // Android ends with a newline, iOS does not (docs/formats.md)
  return lines.join('\n') + (platform === 'android' ? '\n' : '');
}

export interface PhyphoxExport {
  files: Record<string, string>;
  acc: Samples;
  gyro: Samples;
}

export function phyphoxExport(o: PhyphoxOptions = {}): PhyphoxExport {
  const platform = o.platform ?? 'android';
  const dur = o.durationS ?? 10;
  const seed = o.seed ?? 1;
  const noise = o.noise ?? true;
  const acc = sampleSeries(0.0031, o.accHz ?? 100, dur, () => TRUTH_ACC, noise ? ACC_SIGMA : 0, seed);
  const gyro = sampleSeries(0.0007, o.gyroHz ?? 200, dur, gyroTruth, noise ? GYRO_SIGMA : 0, seed + 1);
  const files: Record<string, string> = {};
  const sep = SEP[o.variant ?? 'comma'];
  const dc = (o.variant ?? 'comma').endsWith('-comma');
  const want = o.files ?? ['acc', 'gyro'];
  const accName = platform === 'ios' ? 'Accelerometer.csv' : 'Accelerometer.csv';
  if (want.includes('acc')) files[accName] = phyphoxCsv('acc', acc, o, o.missingAccRows);
  if (want.includes('gyro')) files['Gyroscope.csv'] = phyphoxCsv('gyro', gyro, o);
  if (want.includes('linacc')) files['Linear Accelerometer.csv'] = phyphoxCsv('linacc', acc, o);
  const q = (cells: string[]) => cells.map((c) => `"${c}"`).join(sep);
  const device =
    platform === 'ios'
      ? [['deviceModel', 'iPhone14,2'], ['deviceBrand', 'Apple'], ['deviceRelease', '17.4']]
      : [['deviceModel', 'Pixel 7'], ['deviceBrand', 'google'], ['deviceRelease', '14'],
          ['accelerometer Name', 'LSM6DSR Accelerometer'], ['accelerometer Resolution', dc ? '0,0023956299' : '0.0023956299'],
          ['gyroscope Name', 'LSM6DSR Gyroscope'], ['gyroscope Resolution', dc ? '0,0010652645' : '0.0010652645']];
  files['meta/device.csv'] = [q(['property', 'value']), ...device.map(q)].join('\n') + '\n';
  const s0 = o.startEpochS ?? 1700000000.25;
  const num = (v: number) => phyphoxNumber(v, platform, dc);
  // system time: Unix seconds with ms (10 digits would round it to whole seconds)
  const sysNum = (v: number) => (dc ? v.toFixed(3).replace('.', ',') : v.toFixed(3));
  const ev = (e: string, exp: number, sys: number) => [`"${e}"`, num(exp), sysNum(sys), `"t${sys}"`].join(sep);
  const rows = [q(['event', 'experiment time', 'system time', 'system time text']), ev('START', 0, s0)];
  if (o.pause) {
    const p = o.pause;
    rows.push(ev('PAUSE', p.atS, s0 + p.atS), ev('START', p.atS, s0 + p.atS + p.lostS));
  }
  rows.push(ev('PAUSE', dur, s0 + dur + (o.pause?.lostS ?? 0)));
  files['meta/time.csv'] = rows.join('\n') + '\n';
  return { files, acc, gyro };
}

export function zip(files: Record<string, string | Uint8Array>): Uint8Array {
  const entries: Record<string, Uint8Array> = {};
  for (const [k, v] of Object.entries(files)) entries[k] = typeof v === 'string' ? strToU8(v) : v;
  return zipSync(entries, { level: 6 });
}

export function phyphoxZip(o: PhyphoxOptions = {}): Uint8Array {
  return zip(phyphoxExport(o).files);
}

// ---------------------------------------------------------------- Sensor Logger

export interface SensorLoggerOptions {
  platform?: 'android' | 'ios';
  standardised?: boolean;
  durationS?: number;
  accHz?: number;
  gyroHz?: number;
  noise?: boolean;
  seed?: number;
  /** Which accelerometer files to write (Accelerometer = gravity removed). */
  accFiles?: ('AccelerometerUncalibrated' | 'TotalAcceleration' | 'Accelerometer')[];
  gyroFiles?: ('GyroscopeUncalibrated' | 'Gyroscope')[];
  /** Write Gravity.csv (the gravity part of TRUTH_ACC, platform sign, m/s²), its rows at gravityHz from gravityT0S. */
  gravity?: boolean;
  gravityHz?: number;
  gravityT0S?: number;
  metadata?: boolean;
  /** Epoch ns of the first accelerometer row (beyond 2^53). */
  firstNs?: bigint;
}

export const SL_FIRST_NS = 1_700_000_000_123_456_789n;
/** Accelerometer row i is at SL_FIRST_NS + i·ACC_STEP_NS + (i % 3) ns: odd ns test exactness. */
export const SL_ACC_STEP_NS = 10_000_000n;

export interface SensorLoggerExport {
  files: Record<string, string>;
  accNs: bigint[];
  gyroNs: bigint[];
  acc: Samples;
  gyro: Samples;
}

export function sensorLoggerExport(o: SensorLoggerOptions = {}): SensorLoggerExport {
  const platform = o.platform ?? 'android';
  const std = o.standardised ?? false;
  const dur = o.durationS ?? 10;
  const seed = o.seed ?? 7;
  const noise = o.noise ?? true;
  const first = o.firstNs ?? SL_FIRST_NS;
  const accHz = o.accHz ?? 100;
  const gyroHz = o.gyroHz ?? 200;
  const acc = sampleSeries(0, accHz, dur, () => TRUTH_ACC, noise ? ACC_SIGMA : 0, seed);
  const gyro = sampleSeries(0.0013, gyroHz, dur, gyroTruth, noise ? GYRO_SIGMA : 0, seed + 1);
  const accNs = acc.timeS.map((_, i) => first + BigInt(i) * (1_000_000_000n / BigInt(accHz)) + BigInt(i % 3));
  const gyroNs = gyro.timeS.map((t) => first + BigInt(Math.round(t * 1e9)));
  const flip = platform === 'ios' && !std;
  const files: Record<string, string> = {};
  const write = (name: string, ns: bigint[], s: Samples, f: (v: number, axis: number) => number) => {
    const lines = ['time,seconds_elapsed,z,y,x'];
    ns.forEach((t, i) => {
      const v = s.xyz[i];
      const el = Number(t - first) / 1e9 - 0.5; // seconds_elapsed: relative to Start, may be negative
      lines.push([t.toString(), String(el), String(f(v[2], 2)), String(f(v[1], 1)), String(f(v[0], 0))].join(','));
    });
    files[`${name}.csv`] = lines.join('\n') + '\n';
  };
  for (const name of o.accFiles ?? ['AccelerometerUncalibrated', 'TotalAcceleration', 'Accelerometer']) {
    const inG = flip && name === 'AccelerometerUncalibrated';
    const sign = flip ? -1 : 1;
    const gravityFree = name === 'Accelerometer';
    write(name, accNs, acc, (v, axis) => {
      const w = gravityFree ? v - TRUTH_ACC[axis] : v;
      return (sign * w) / (inG ? G0 : 1);
    });
  }
  if (o.gravity) {
    // Gravity.csv: the phone's gravity estimate = the still phone's specific force TRUTH_ACC
    // (noise-free, it is a filtered estimate), in m/s² with the platform's sign, own timestamps.
    const gHz = o.gravityHz ?? accHz;
    const g = sampleSeries(0, gHz, dur + 0.5, () => TRUTH_ACC, 0, seed + 2);
    const t0 = BigInt(Math.round((o.gravityT0S ?? 0) * 1e9));
    const gNs = g.timeS.map((t) => first + t0 + BigInt(Math.round(t * 1e9)));
    write('Gravity', gNs, g, (v) => (flip ? -v : v));
  }
  for (const name of o.gyroFiles ?? ['GyroscopeUncalibrated', 'Gyroscope']) {
    write(name, gyroNs, gyro, (v) => (name === 'Gyroscope' ? v - 0.001 : v)); // calibrated: bias removed
  }
  files['Orientation.csv'] = 'time,seconds_elapsed,qz,qy,qx,qw,roll,pitch,yaw\n' + `${first},0,0,0,0,1,0,0,0\n`;
  if (o.metadata ?? true) {
    const model = platform === 'ios' ? 'iPhone 15' : 'Pixel 8';
    files['Metadata.csv'] =
      'version,device name,recording epoch time,recording time,recording timezone,platform,appVersion,sensors,sampleRateMs,standardisation,platform version\n' +
      `3,${model},${first / 1_000_000n},2023-11-14_22-13-20,Europe/Berlin,${platform},1.32.1,"Accelerometer|Gyroscope",10,${std},${platform === 'ios' ? '17.4' : '14'}\n`;
  }
  return { files, accNs, gyroNs, acc, gyro };
}

export function sensorLoggerZip(o: SensorLoggerOptions = {}): Uint8Array {
  return zip(sensorLoggerExport(o).files);
}
