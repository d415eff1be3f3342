import { MessageChannel } from 'node:worker_threads';
import { describe, expect, it } from 'vitest';
import type { Recording } from '../../src/core/recording/recording.ts';
import { movableRecording } from '../../src/worker/movable-recording.ts';

/**
 * The Allan job's recording is moved, not cloned (movable-recording.ts, issue 18): a copy in
 * buffers of its own, every one of them in the transfer list once, the worker's cached recording
 * untouched by the move.
 */
function importedRecording(): Recording {
  const n = 40;
  const big = new Float32Array(3 * n).map((_, i) => i * 0.5);
  const acc = [big.subarray(0, n), big.subarray(n, 2 * n), big.subarray(2 * n)] as [Float32Array, Float32Array, Float32Array];
  const gyro = [0, 1, 2].map((c) => Float64Array.from({ length: n }, (_, i) => c + i / 7)) as [Float64Array, Float64Array, Float64Array];
  const timeS = Float64Array.from({ length: n }, (_, i) => i / 50);
  return {
    timeS, accMps2: acc, gyroDps: gyro,
    steps: [{ label: 'pos1', startS: 0.1, endS: 0.5 }], gaps: [{ startS: 0.2, endS: 0.3, reason: 'pause' } as Recording['gaps'][number]],
    meta: { sourceFormat: 'phyphox', name: 'x' },
    // the acc stream shares the merged columns' arrays (as a merged import may)
    native: { acc: { timeS, values: acc }, gyro: { timeS: timeS.map((t) => t + 0.001), values: [gyro[0].slice(), gyro[1].slice(), gyro[2].slice()] } },
  };
}

const arraysOf = (r: Recording) => [r.timeS, ...r.accMps2, ...r.gyroDps, r.native!.acc.timeS, ...r.native!.acc.values, r.native!.gyro.timeS, ...r.native!.gyro.values];

describe('movableRecording', () => {
  it('the same recording in buffers of its own; shared arrays stay shared; each buffer listed once', () => {
    const rec = importedRecording();
    const { rec: copy, transfer } = movableRecording(rec);
    expect(copy).toEqual(rec);
    const originals = new Set(arraysOf(rec).map((a) => a.buffer));
    for (const a of arraysOf(copy)) expect(originals.has(a.buffer)).toBe(false);
    expect(copy.native!.acc.values[1]).toBe(copy.accMps2[1]);
    expect(copy.native!.acc.timeS).toBe(copy.timeS);
    const used = new Set(arraysOf(copy).map((a) => a.buffer));
    expect(new Set(transfer)).toEqual(used);
    expect(transfer.length).toBe(used.size); // no buffer twice (postMessage throws on a repeat)
    expect(copy.accMps2[0].buffer.byteLength).toBe(40 * 4); // a view copies only its own samples
  });

  it('a real move: the receiver gets every sample, the copy is detached, the original intact', async () => {
    const rec = importedRecording();
    const before = structuredClone(rec);
    const { rec: copy, transfer } = movableRecording(rec);
    const { port1, port2 } = new MessageChannel();
    const got = await new Promise<Recording>((resolve) => {
      port2.once('message', resolve);
      port1.postMessage(copy, transfer);
    });
    port1.close();
    expect(got).toEqual(before);
    expect(copy.timeS.length).toBe(0);
    expect(copy.gyroDps[2].length).toBe(0);
    expect(rec).toEqual(before);
  });

  it('a recording without own-clock streams has none in the copy', () => {
    const rec = { ...importedRecording(), native: undefined };
    delete rec.native;
    const { rec: copy, transfer } = movableRecording(rec);
    expect(copy.native).toBeUndefined();
    expect(transfer).toHaveLength(7); // the time and six channels (acc's three views of one buffer: three copies)
  });
});
