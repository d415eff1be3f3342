import type { Column, Recording, SensorStream, Vec3Columns } from '../core/recording/recording.ts';

/**
 * A copy of a recording in buffers of its own, and the list of those buffers, so that a job
 * worker gets it by transfer instead of a structured clone. The clone serializes every sample
 * here and copies them again there; this is one copy here and a move: 8 h at 100 Hz, ~70 ms
 * instead of ~145 ms, and no serialized third copy in between (Node 20 on the 2-core VM,
 * issue 18). The worker's cached recording stays whole for the next analysis. An array shared
 * by two fields (a stream whose values are the merged columns) stays shared in the copy, and so
 * is moved once.
 */
export function movableRecording(rec: Recording): { rec: Recording; transfer: ArrayBuffer[] } {
  const copies = new Map<Column | Float64Array, Column | Float64Array>();
  const own = <A extends Column | Float64Array>(a: A): A => {
    let c = copies.get(a);
    if (!c) copies.set(a, (c = a.slice()));
    return c as A;
  };
  const vec3 = (v: Vec3Columns): Vec3Columns => [own(v[0]), own(v[1]), own(v[2])];
  const stream = (s: SensorStream): SensorStream => ({ ...s, timeS: own(s.timeS), values: vec3(s.values) });
  const copy: Recording = {
    ...rec,
    timeS: own(rec.timeS),
    accMps2: vec3(rec.accMps2),
    gyroDps: vec3(rec.gyroDps),
    ...(rec.native ? { native: { acc: stream(rec.native.acc), gyro: stream(rec.native.gyro) } } : {}),
  };
  return { rec: copy, transfer: [...copies.values()].map((c) => c.buffer as ArrayBuffer) };
}
