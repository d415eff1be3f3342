import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it } from 'vitest';
import { analyzeAllan, type AllanOptions } from '../../src/core/allan/analyze.ts';
import { chooseSpan } from '../../src/core/allan/span.ts';
import type { Recording } from '../../src/core/recording/recording.ts';
import { labDb } from '../../src/storage/db.ts';
import { readRecording, saveRecordingAsSession } from '../../src/storage/session-store.ts';
import type { AllanJobMessage } from '../../src/worker/allan-job.ts';
import { api } from '../../src/worker/api.ts';
import { syntheticRecording } from '../core/allan/synthetic-imu.ts';

/**
 * What api-allan.ts hands its one-shot Allan jobs (issue 18): the recording moved, not cloned
 * (a transfer list), and with two jobs (four cores or more) each one only its sensor's samples;
 * a recording on the sensors' own clocks in one job. The stand-in job runs the real analysis on
 * what it was handed, so a job missing a sample it needs gives a different result.
 */
const g = globalThis as Record<string, unknown>;

class RecordingJob {
  static made: RecordingJob[] = [];
  /** The second job's answer, which the first one waits for (so the quicker job answers last). */
  static secondDone: () => void = () => undefined;
  static second = new Promise<void>((ok) => (RecordingJob.secondDone = ok));
  onmessage: ((e: { data: AllanJobMessage }) => void) | null = null;
  onerror: ((e: { message: string }) => void) | null = null;
  handed?: { rec: Recording; options: AllanOptions; transfer: ArrayBuffer[] };
  constructor() {
    RecordingJob.made.push(this);
  }
  postMessage(m: { rec: Recording; options: AllanOptions }, transfer: ArrayBuffer[] = []) {
    // as a structured clone would: the job sees copies, never the sender's arrays
    this.handed = { ...structuredClone(m), transfer };
    const result = analyzeAllan(this.handed.rec, this.handed.options);
    // the job's own time, as allan-job.ts reports it; the main worker keeps the slower job's.
    // With two jobs the first one (the accelerometer's) is the quicker and answers last.
    const first = RecordingJob.made.indexOf(this) === 0;
    const computeS = first ? 0.25 : 0.75;
    const deliver = () => this.onmessage?.({ data: { type: 'done', result, computeS } });
    if (!first) setTimeout(() => (deliver(), RecordingJob.secondDone()), 0);
    else if (RecordingJob.made.length > 1) void RecordingJob.second.then(() => setTimeout(deliver, 0));
    else setTimeout(deliver, 0);
  }
  terminate() {}
}

afterEach(() => {
  delete g.Worker;
  delete g.navigator;
  RecordingJob.made = [];
  RecordingJob.second = new Promise<void>((ok) => (RecordingJob.secondDone = ok));
});

function withCores(n: number) {
  g.self ??= globalThis;
  g.Worker = RecordingJob;
  Object.defineProperty(globalThis, 'navigator', { value: { hardwareConcurrency: n }, configurable: true, writable: true });
}

/** 4 min at 50 Hz, phone flat; with `ownClocks`, each sensor also on a clock of its own. */
async function stored(seed: number, ownClocks = false) {
  const rec = syntheticRecording(12_000, 50, Array.from({ length: 6 }, () => ({ whiteN: 0.02 })), seed);
  for (let k = 0; k < rec.timeS.length; k++) rec.accMps2[2][k] += 9.81;
  if (ownClocks) {
    rec.native = {
      acc: { timeS: rec.timeS.map((t) => t + 0.002), values: [rec.accMps2[0].slice(), rec.accMps2[1].slice(), rec.accMps2[2].slice()] },
      gyro: { timeS: rec.timeS.map((t) => t + 0.007), values: [rec.gyroDps[0].slice(), rec.gyroDps[1].slice(), rec.gyroDps[2].slice()] },
    };
    rec.meta = { sourceFormat: 'phyphox', name: `jobs ${seed}`, extra: { native_streams: 'acc gyro' } };
  } else rec.meta = { sourceFormat: 'simulated', name: `jobs ${seed}` };
  const db = await labDb();
  const s = await saveRecordingAsSession(db, rec, { name: `jobs ${seed}`, kind: 'allan', createdEpochMs: seed });
  return { id: s.id, rec: await readRecording(db, s.id) };
}

async function runAllan(id: string, jobComputeS?: number) {
  const res = await api.allanSession(id, { taus: 'octave' }, 900 + RecordingJob.made.length, () => undefined);
  if (!res.ok) throw new Error(res.message);
  if (jobComputeS !== undefined) expect(res.value.jobComputeS).toBe(jobComputeS);
  return res.value.result;
}

describe('the Allan jobs get the recording moved, and only what they read', () => {
  it('four cores: two jobs, the accelerometer\'s samples to one, the gyro\'s to the other; the same result as one analysis', async () => {
    withCores(8);
    const { id, rec } = await stored(61);
    const result = await runAllan(id, 0.75); // the slower of the two jobs
    expect(RecordingJob.made).toHaveLength(2);
    const [accJob, gyroJob] = RecordingJob.made.map((j) => j.handed!);
    expect(accJob.options.axes).toEqual(['acc_x', 'acc_y', 'acc_z']);
    expect(accJob.rec.accMps2[2]).toEqual(rec.accMps2[2]);
    expect(accJob.rec.gyroDps.map((c) => c.length)).toEqual([0, 0, 0]);
    expect(gyroJob.rec.gyroDps[0]).toEqual(rec.gyroDps[0]);
    expect(gyroJob.rec.accMps2.map((c) => c.length)).toEqual([0, 0, 0]);
    expect(accJob.transfer).toHaveLength(4); // the time and three channels, moved
    expect(accJob.options.stillness).toBeDefined();
    // the span and its timing made in the worker (span-memo.ts), the same for both jobs
    expect(accJob.options.prepared?.span).toEqual(chooseSpan(rec));
    expect(gyroJob.options.prepared).toEqual(accJob.options.prepared);
    expect(JSON.stringify(result)).toBe(JSON.stringify(analyzeAllan(rec, { taus: 'octave' })));
  });

  it('each sensor on its own clock: one job with everything (its notes name both clocks)', async () => {
    withCores(8);
    const { id, rec } = await stored(62, true);
    const result = await runAllan(id);
    expect(RecordingJob.made).toHaveLength(1);
    const job = RecordingJob.made[0].handed!;
    expect(job.options.prepared).toBeUndefined(); // each stream has a span of its own
    expect(job.rec.native!.gyro.values[1]).toEqual(rec.native!.gyro.values[1]);
    expect(job.rec.accMps2[0]).toEqual(rec.accMps2[0]);
    expect(JSON.stringify(result)).toBe(JSON.stringify(analyzeAllan(rec, { taus: 'octave' })));
    expect(result.clocks?.gyro?.sample_rate_hz).toBeCloseTo(50, 6);
  });

  it('two cores: one job, the whole recording moved', async () => {
    withCores(2);
    const { id, rec } = await stored(63);
    const result = await runAllan(id, 0.25);
    expect(RecordingJob.made).toHaveLength(1);
    const job = RecordingJob.made[0].handed!;
    expect(job.transfer).toHaveLength(7);
    expect(job.rec.gyroDps[2]).toEqual(rec.gyroDps[2]);
    expect(JSON.stringify(result)).toBe(JSON.stringify(analyzeAllan(rec, { taus: 'octave' })));
  });
});
