import { describe, expect, it } from 'vitest';
import { deviceMotionToSample, faceUpSignCheck, genericSensorToSample } from '../../src/sensors/devicemotion-adapter.ts';
import { detectPlatform } from '../../src/sensors/platform.ts';
import { SampleChunker } from '../../src/sensors/chunker.ts';

const ev = (x: number | null, z: number, alpha: number, beta: number, gamma: number, timeStamp = 5) => ({
  timeStamp,
  accelerationIncludingGravity: { x, y: 0.5, z },
  rotationRate: { alpha, beta, gamma },
});

describe('DeviceMotion adapter', () => {
  it('maps alpha/beta/gamma to rates about x/y/z in deg/s, unchanged', () => {
    // docs/platform.md: virtual gyro (0.01, 0.0001, −1) rad/s → alpha 0.6, beta 0, gamma −57.3
    const s = deviceMotionToSample(ev(0.1, 9.8, 0.6, 0, -57.3), 1)!;
    expect(s.gyro).toEqual([0.6, 0, -57.3]);
    expect(s.acc).toEqual([0.1, 0.5, 9.8]);
    expect(s.tMs).toBe(5);
  });

  it("flips iOS's inverted acceleration sign to the spec sign, not the gyro", () => {
    const s = deviceMotionToSample(ev(0.1, -9.8, 1, 2, 3), -1)!;
    expect(s.acc).toEqual([-0.1, -0.5, 9.8]);
    expect(s.gyro).toEqual([1, 2, 3]);
  });

  it('drops events without data (desktop Chrome fires one with nulls)', () => {
    expect(deviceMotionToSample(ev(null, 9.8, 0, 0, 0), 1)).toBeNull();
    expect(deviceMotionToSample({ timeStamp: 1, accelerationIncludingGravity: null, rotationRate: null }, 1)).toBeNull();
  });

  it('converts Generic Sensor gyro rad/s to deg/s', () => {
    const s = genericSensorToSample(10, { x: 0, y: 0, z: 9.8 }, { x: Math.PI, y: 0, z: -Math.PI / 2 })!;
    expect(s.gyro[0]).toBeCloseTo(180, 12);
    expect(s.gyro[2]).toBeCloseTo(-90, 12);
  });

  it('face-up check tells the needed sign, or null when not flat', () => {
    expect(faceUpSignCheck([0.1, 0.2, 9.8])).toBe(1);
    expect(faceUpSignCheck([0.1, 0.2, -9.8])).toBe(-1);
    expect(faceUpSignCheck([6, 0, 7])).toBeNull();
  });
});

describe('platform detection', () => {
  it('recognises iOS WebKit (any browser) and Android Chrome', () => {
    const ios = detectPlatform('Mozilla/5.0 (iPhone; CPU iPhone OS 17_5 like Mac OS X) AppleWebKit/605.1.15 (KHTML, like Gecko) CriOS/126.0 Mobile/15E148 Safari/604.1', 5);
    expect(ios.isIos).toBe(true);
    expect(ios.engine).toBe('webkit');
    expect(ios.device).toBe('iPhone');
    const android = detectPlatform('Mozilla/5.0 (Linux; Android 14; Pixel 7) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/126.0.0.0 Mobile Safari/537.36', 5);
    expect(android.isIos).toBe(false);
    expect(android.engine).toBe('blink');
    expect(android.device).toBe('Android 14 Pixel 7');
    const ipadDesktop = detectPlatform('Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/17.5 Safari/605.1.15', 5);
    expect(ipadDesktop.isIos).toBe(true);
    expect(detectPlatform('Mozilla/5.0 (Android 14; Mobile; rv:126.0) Gecko/126.0 Firefox/126.0', 5).engine).toBe('gecko');
  });
});

describe('sample chunker', () => {
  const sample = (tMs: number) => ({ tMs, acc: [0, 0, 9.8] as [number, number, number], gyro: [0.1, 0, 0] as [number, number, number] });

  it('emits ~1 s batches with session-relative times and keeps memory bounded', () => {
    const c = new SampleChunker(1);
    const batches = [];
    for (let i = 0; i < 600; i++) {
      const b = c.push(sample(1000 + i * 16.667));
      if (b) batches.push(b);
    }
    expect(batches.length).toBe(9); // a batch closes once it spans >= 1 s (61 samples at 60 Hz)
    expect(batches[0].timeS[0]).toBe(0);
    expect(batches[0].timeS.length).toBe(61);
    expect(batches[1].timeS[0]).toBeCloseTo(61 * 0.016667, 9);
    expect(c.buffered).toBe(600 - 9 * 61);
    expect(c.flush()!.timeS.length).toBe(51);
    expect(c.flush()).toBeNull();
  });

  it('a continued session starts its times at the offset (the page clock restarted)', () => {
    const c = new SampleChunker(1, 30);
    c.push(sample(5)); // a fresh page: its clock starts near 0
    c.push(sample(21.667));
    const b = c.flush()!;
    expect(b.timeS[0]).toBe(30);
    expect(b.timeS[1]).toBeCloseTo(30.016667, 9);
    expect(c.sessionTimeS(1005)).toBeCloseTo(31, 12);
  });

  it('drops non-increasing timestamps instead of storing them', () => {
    const c = new SampleChunker(1);
    c.push(sample(10));
    c.push(sample(10));
    c.push(sample(9));
    expect(c.duplicates).toBe(2);
    expect(c.buffered).toBe(1);
  });
});
