import type { Column, Recording, SensorStream, Vec3Columns } from '../core/recording/recording.ts';

type Sensor = 'acc' | 'gyro';

/**
 * A copy of a recording in buffers of its own, and the list of those buffers, so that a job
 * worker gets it by transfer instead of a structured clone. The clone serializes every sample
 * here and copies them again there; this is one copy here and a move: 8 h at 100 Hz, ~70 ms
 * instead of ~145 ms, and no serialized third copy in between (Node 20 on the 2-core VM,
 * issue 18). The worker's cached recording stays whole for the next analysis. An array shared
 * by two fields (a stream whose values are the merged columns) stays shared in the copy, and so
 * is moved once.
 *
 * With `sensors`, only those sensors' samples are copied and the others' columns (and own-clock
 * stream) are empty: for an Allan job of one sensor's axes, which reads nothing else when it is
 * handed the session's stillness report (core/allan/analyze.ts). On a phone (two jobs, one per
 * sensor) that is 57 MB per job for 8 h at 100 Hz instead of 92 MB.
 */
export function movableRecording(rec: Recording, sensors: readonly Sensor[] = ['acc', 'gyro']): { rec: Recording; transfer: ArrayBuffer[] } {
  const copies = new Map<Column | Float64Array, Column | Float64Array>();
  const own = <A extends Column | Float64Array>(a: A): A => {
    let c = copies.get(a);
    if (!c) copies.set(a, (c = a.slice()));
    return c as A;
  };
  const vec3 = (v: Vec3Columns): Vec3Columns => [own(v[0]), own(v[1]), own(v[2])];
  const none = (): Vec3Columns => [new Float32Array(0), new Float32Array(0), new Float32Array(0)];
  const columns = (sensor: Sensor, v: Vec3Columns) => (sensors.includes(sensor) ? vec3(v) : none());
  const stream = (sensor: Sensor, s: SensorStream): SensorStream =>
    sensors.includes(sensor) ? { ...s, timeS: own(s.timeS), values: vec3(s.values) } : { ...s, timeS: new Float64Array(0), values: none() };
  const copy: Recording = {
    ...rec,
    timeS: own(rec.timeS),
    accMps2: columns('acc', rec.accMps2),
    gyroDps: columns('gyro', rec.gyroDps),
    ...(rec.native ? { native: { acc: stream('acc', rec.native.acc), gyro: stream('gyro', rec.native.gyro) } } : {}),
  };
  return { rec: copy, transfer: [...copies.values()].map((c) => c.buffer as ArrayBuffer) };
}
