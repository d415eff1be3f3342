import { describe, expect, it } from 'vitest';
import { describeImport, importBytes } from '../../../src/core/import/import.ts';
import { ACC_SIGMA, sensorLoggerExport, TRUTH_ACC, zip } from './fixtures.ts';
import { problemOf } from '../problem-of.ts';

const mean = (a: ArrayLike<number>) => Array.from(a).reduce((s, v) => s + v, 0) / a.length;
const META_ANDROID =
  'version,device name,recording epoch time,recording time,recording timezone,platform,appVersion,sensors,sampleRateMs,standardisation,platform version\n' +
  '3,Pixel 8,1700000000000,2023-11-14_22-13-20,Europe/Berlin,android,1.32.1,"Accelerometer|Gravity|Gyroscope",10,false,14\n';


describe('Sensor Logger Accelerometer.csv (gravity removed) + Gravity.csv → specific force', () => {
  for (const platform of ['android', 'ios'] as const) {
    it(`${platform}: the sum equals the gravity-inclusive TotalAcceleration.csv of the same samples, with the spec sign`, () => {
      const sum = importBytes('sl.zip', zip(sensorLoggerExport({ platform, durationS: 3, accFiles: ['Accelerometer'], gravity: true }).files));
      const total = importBytes('sl.zip', zip(sensorLoggerExport({ platform, durationS: 3, accFiles: ['TotalAcceleration'] }).files));
      expect(sum.timeS.length).toBe(total.timeS.length);
      for (let k = 0; k < 3; k++) {
        // the same noise samples; only float rounding of (v − g) + g differs: 1e-12 m/s² is ~1e3 ulp at 9.8
        for (let i = 0; i < sum.timeS.length; i += 37) expect(Math.abs(sum.accMps2[k][i] - total.accMps2[k][i])).toBeLessThan(1e-12);
        // 300 samples with σ = 0.01 m/s²: 5σ of the mean is 2.9e-3 m/s²
        expect(Math.abs(mean(sum.accMps2[k]) - TRUTH_ACC[k])).toBeLessThan((5 * ACC_SIGMA) / Math.sqrt(300));
      }
      expect(sum.meta.accSignFlipped).toBe(platform === 'ios'); // CoreMotion's sign flipped, no g scaling (m/s²)
      expect(sum.meta.extra!.acc_stream).toBe('Accelerometer.csv + Gravity.csv');
      const d = describeImport(sum);
      expect(d.warnings.map((w) => w.code)).toContain('import.warnAccGravitySum');
      expect(d.warnings.find((w) => w.code === 'import.warnAccGravitySum')!.params).toEqual({ gravity: 'Gravity.csv', dropped: '0' });
      expect(Math.hypot(mean(sum.accMps2[0]), mean(sum.accMps2[1]), mean(sum.accMps2[2]))).toBeCloseTo(Math.hypot(...TRUTH_ACC), 2);
    });
  }

  it('Gravity.csv on its own clock: interpolated onto the accelerometer times, rows outside it dropped and counted', () => {
    const rec = importBytes('sl.zip', zip(sensorLoggerExport({ durationS: 3, accFiles: ['Accelerometer'], gravity: true, gravityHz: 50, gravityT0S: 0.1003 }).files));
    // accelerometer rows at 0, 10, …, 100 ms lie before Gravity.csv's first row at 100.3 ms: 11 dropped
    expect(rec.meta.extra!.warning_acc_gravity_sum).toMatch(/; 11 accelerometer samples outside Gravity\.csv dropped/);
    for (let k = 0; k < 3; k++) expect(Math.abs(mean(rec.accMps2[k]) - TRUTH_ACC[k])).toBeLessThan((5 * ACC_SIGMA) / Math.sqrt(280));
  });

  it('linear interpolation between the two Gravity.csv rows around each accelerometer time (hand-worked)', () => {
    const t0 = 1_700_000_000_000_000_000n;
    const ns = (ms: number) => (t0 + BigInt(ms) * 1_000_000n).toString();
    const acc = ['time,seconds_elapsed,z,y,x', ...[0, 10, 20, 30].map((ms) => `${ns(ms)},${ms / 1000},0,0,0.5`)].join('\n') + '\n';
    // gravity x = 1, 2, 3 at 5, 15, 25 ms; z = 9.8
    const grav = ['time,seconds_elapsed,z,y,x', ...[5, 15, 25].map((ms, i) => `${ns(ms)},${ms / 1000},9.8,0,${i + 1}`)].join('\n') + '\n';
    const gyro = ['time,seconds_elapsed,z,y,x', ...[0, 5, 10, 15, 20, 25, 30].map((ms) => `${ns(ms)},${ms / 1000},0,0,0`)].join('\n') + '\n';
    const rec = importBytes('sl.zip', zip({ 'Metadata.csv': META_ANDROID, 'Accelerometer.csv': acc, 'Gravity.csv': grav, 'Gyroscope.csv': gyro }));
    // 0 ms and 30 ms are outside Gravity.csv (5–25 ms): dropped; 10 ms → 0.5 + 1.5, 20 ms → 0.5 + 2.5
    expect(Array.from(rec.accMps2[0])).toEqual([2, 3]);
    expect(Array.from(rec.accMps2[2])).toEqual([9.8, 9.8]);
    expect(Array.from(rec.timeS)).toEqual([0, 0.01]);
  });

  it('a gravity-inclusive file wins over the sum (no warning)', () => {
    const rec = importBytes('sl.zip', zip(sensorLoggerExport({ durationS: 1, gravity: true }).files));
    expect(rec.meta.extra!.acc_stream).toBe('AccelerometerUncalibrated.csv');
    expect(rec.meta.extra!.warning_acc_gravity_sum).toBeUndefined();
  });

  it('Accelerometer.csv without Gravity.csv is refused, saying gravity is missing', () => {
    const e = problemOf(() => importBytes('sl.zip', zip(sensorLoggerExport({ durationS: 1, accFiles: ['Accelerometer'] }).files)));
    expect(e.file).toBe('sl.zip/Accelerometer.csv');
    expect(e.message).toMatch(/gravity removed and there is no Gravity\.csv/);
  });
});

describe('Sensor Logger headers with names and units; files present but not understood', () => {
  it('axis columns written as "GYROSCOPE X (rad/s)" / "x (m/s^2)" read like x, y, z', () => {
    const { files } = sensorLoggerExport({ durationS: 1 });
    const plain = importBytes('sl.zip', zip(files));
    const rename = (text: string, q: string, unit: string) =>
      text.replace('time,seconds_elapsed,z,y,x', `time,seconds_elapsed,${q} Z (${unit}),${q} Y (${unit}),${q} X (${unit})`);
    const named = importBytes('sl.zip', zip({
      ...files,
      'GyroscopeUncalibrated.csv': rename(files['GyroscopeUncalibrated.csv'], 'GYROSCOPE', 'rad/s'),
      'AccelerometerUncalibrated.csv': rename(files['AccelerometerUncalibrated.csv'], 'ACCELEROMETER', 'm/s^2'),
    }));
    expect(Array.from(named.gyroDps[0])).toEqual(Array.from(plain.gyroDps[0]));
    expect(Array.from(named.accMps2[2])).toEqual(Array.from(plain.accMps2[2]));
    expect(named.meta.extra!.gyro_columns).toBe('GYROSCOPE X (rad/s) | GYROSCOPE Y (rad/s) | GYROSCOPE Z (rad/s)');
  });

  it('a gyroscope file with unrecognised columns: the message names the file and the columns found', () => {
    const { files } = sensorLoggerExport({ durationS: 1, gyroFiles: ['GyroscopeUncalibrated'] });
    const bad = files['GyroscopeUncalibrated.csv'].replace('time,seconds_elapsed,z,y,x', 'time,seconds_elapsed,alpha,beta,gamma');
    const e = problemOf(() => importBytes('sl.zip', zip({ ...files, 'GyroscopeUncalibrated.csv': bad })));
    expect(e.file).toBe('sl.zip/GyroscopeUncalibrated.csv');
    expect(e.line).toBe(1);
    expect(e.message).toContain('found: "time", "seconds_elapsed", "alpha", "beta", "gamma"');
    expect(e.message).not.toMatch(/no gyroscope file/);
  });

  it('an accelerometer file with unrecognised columns: named the same way', () => {
    const { files } = sensorLoggerExport({ durationS: 1, accFiles: ['TotalAcceleration'] });
    const bad = files['TotalAcceleration.csv'].replace('time,seconds_elapsed,z,y,x', 'time,seconds_elapsed,u,v,w');
    const e = problemOf(() => importBytes('sl.zip', zip({ ...files, 'TotalAcceleration.csv': bad })));
    expect(e.file).toBe('sl.zip/TotalAcceleration.csv');
    expect(e.message).toContain('"u", "v", "w"');
  });
});
