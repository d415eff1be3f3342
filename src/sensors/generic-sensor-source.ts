import { genericSensorToSample } from './devicemotion-adapter.ts';
import type { MotionSample, MotionSource } from './motion-sample.ts';

/** The Generic Sensor API (Chromium only): not in TypeScript's DOM lib. */
interface SensorLike extends EventTarget {
  x?: number | null;
  y?: number | null;
  z?: number | null;
  timestamp?: number | null;
  start(): void;
  stop(): void;
}
type SensorCtor = new (opts: { frequency: number }) => SensorLike;

export function genericSensorsAvailable(): boolean {
  const g = globalThis as unknown as { Accelerometer?: SensorCtor; Gyroscope?: SensorCtor };
  return typeof g.Accelerometer === 'function' && typeof g.Gyroscope === 'function';
}

/**
 * Optional Chromium path: `sensor.timestamp` is the platform reading time (better than
 * DeviceMotion's dispatch time). A sample is emitted on each accelerometer reading with the
 * latest gyro reading. Note (docs/platform.md): `reading` fires only when the rounded value
 * changes, so a very still phone can produce irregular timing — the recorder detects gaps.
 */
export class GenericSensorSource implements MotionSource {
  readonly kind = 'generic-sensor' as const;
  readonly description = 'Generic Sensor API (Accelerometer + Gyroscope)';
  readonly accSignFlipped = false;
  private sensors: SensorLike[] = [];

  async start(onSample: (s: MotionSample) => void): Promise<void> {
    const g = globalThis as unknown as { Accelerometer: SensorCtor; Gyroscope: SensorCtor };
    const acc = new g.Accelerometer({ frequency: 60 });
    const gyro = new g.Gyroscope({ frequency: 60 });
    this.sensors = [acc, gyro];
    acc.addEventListener('reading', () => {
      const s = genericSensorToSample(acc.timestamp ?? performance.now(), acc, gyro);
      if (s) onSample(s);
    });
    const failed = new Promise<never>((_, reject) => {
      for (const s of this.sensors) {
        s.addEventListener('error', (e) => reject(new Error(String((e as unknown as { error?: Error }).error?.message ?? 'sensor error'))));
      }
    });
    for (const s of this.sensors) s.start();
    await Promise.race([failed, new Promise((r) => setTimeout(r, 300))]);
  }

  stop(): void {
    for (const s of this.sensors) s.stop();
    this.sensors = [];
  }
}
