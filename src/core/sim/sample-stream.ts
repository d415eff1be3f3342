import { createRng } from '../random/seeded.ts';
import { EventClock, type BrowserTiming } from './browser-timing.ts';
import { createSensorErrors, type ImuErrorModel, type SensorErrorGenerator } from './error-model.ts';
import { trueImuInto, type EarthSite } from './motion.ts';
import type { Timeline } from './timeline.ts';

/**
 * The one sample pipeline shared by the batch scenarios and the virtual phone:
 *   timer event → sensor sample index → attitude & rate from the timeline → true f, ω on the
 *   rotating Earth → error model (M, b, noise, quantization) → held value with a jittered stamp.
 * Independent seeded streams for accelerometer, gyro and timing, so switching jitter on does not
 * change the sensor noise.
 */
export interface SampleBuffers {
  timeS: Float64Array;
  acc: [Float64Array, Float64Array, Float64Array];
  gyro: [Float64Array, Float64Array, Float64Array];
}

export function allocBuffers(n: number): SampleBuffers {
  const f = () => new Float64Array(n);
  return { timeS: f(), acc: [f(), f(), f()], gyro: [f(), f(), f()] };
}

/** Derived sub-seeds (golden-ratio steps, as splitmix does). */
export function subSeed(seed: number, k: number): number {
  return (Math.imul(k + 1, 0x9e3779b9) ^ (seed >>> 0)) >>> 0;
}

export class SampleStream {
  private readonly clock: EventClock;
  private readonly accErr: SensorErrorGenerator;
  private readonly gyroErr: SensorErrorGenerator;
  private readonly c = new Float64Array(9);
  private readonly rate = new Float64Array(3);
  private readonly truth = new Float64Array(6);
  private readonly a = new Float64Array(3);
  private readonly g = new Float64Array(3);
  private lastSensor = -1;
  private readonly sensorHz: number;

  constructor(
    readonly timeline: Timeline,
    readonly site: EarthSite,
    readonly model: ImuErrorModel,
    readonly timing: BrowserTiming,
    seed: number,
  ) {
    this.clock = new EventClock(timing, createRng(subSeed(seed, 2)));
    const sensorDt = 1 / (timing.sensorRateHz ?? timing.eventRateHz);
    this.sensorHz = timing.sensorRateHz ?? timing.eventRateHz;
    this.accErr = createSensorErrors(model.accel, sensorDt, createRng(subSeed(seed, 0)), model.flickerBand);
    this.gyroErr = createSensorErrors(model.gyro, sensorDt, createRng(subSeed(seed, 1)), model.flickerBand);
  }

  /** Nominal time of the next event (gaps not yet skipped), s. */
  get nextNominalS(): number {
    return this.clock.peekNominalS();
  }

  /**
   * Write up to `count` events into `out` from index `offset`, stopping before an event whose
   * nominal time is at or after `untilS`; returns how many were written.
   */
  fill(out: SampleBuffers, offset: number, count: number, untilS = Infinity): number {
    const { timeS, acc, gyro } = out;
    const clock = this.clock;
    let k = offset;
    for (; k < offset + count; k++) {
      if (clock.peekNominalS() >= untilS) break;
      clock.advance();
      // Every sensor sample is generated, also those no event carries (a late event, a sensor
      // faster than the events): the sensor's own sequence does not depend on the delivery.
      while (this.lastSensor < clock.sensorIndex) this.sensorSample(++this.lastSensor / this.sensorHz);
      timeS[k] = clock.timestampS;
      acc[0][k] = this.a[0];
      acc[1][k] = this.a[1];
      acc[2][k] = this.a[2];
      gyro[0][k] = this.g[0];
      gyro[1][k] = this.g[1];
      gyro[2][k] = this.g[2];
    }
    return k - offset;
  }

  private sensorSample(tS: number): void {
    const tr = this.truth;
    this.timeline.evaluate(tS, this.c, this.rate);
    trueImuInto(this.c, this.rate, this.site, tr);
    this.accErr.apply(tS, tr[0], tr[1], tr[2], this.a);
    this.gyroErr.apply(tS, tr[3], tr[4], tr[5], this.g);
  }
}
