/**
 * One analyzeAllan of the bench's 8-hour record in this (fresh) process, as the app's one-shot
 * Allan worker runs it: nothing optimized yet. Run by allan.bench.ts; prints {"wallS", "cpuS"}.
 * With a path argument: what the app's worker hands its job with the record, v8-serialized (the
 * structured clone that postMessage makes): the stillness report the Allan screen's still-span
 * picker computed (worker/stillness-memo.ts) and the span and timing of the span proposal
 * (worker/span-memo.ts).
 */
import { readFileSync } from 'node:fs';
import { deserialize } from 'node:v8';
import { analyzeAllan } from '../src/core/allan/analyze.ts';
import type { PreparedSpan } from '../src/core/allan/span.ts';
import type { StillnessReport } from '../src/core/stillness/detect.ts';
import { staticRecord } from './allan.bench.ts';

const rec = staticRecord(8, 100, 1);
const reportPath = process.argv[2];
const c0 = process.cpuUsage();
const t0 = process.hrtime.bigint();
const handed = reportPath ? (deserialize(readFileSync(reportPath)) as { stillness: StillnessReport; prepared: PreparedSpan }) : undefined;
analyzeAllan(rec, { taus: 'octave', stillness: handed?.stillness, prepared: handed?.prepared });
const wallS = Number(process.hrtime.bigint() - t0) / 1e9;
const c = process.cpuUsage(c0);
console.log(JSON.stringify({ wallS, cpuS: (c.user + c.system) / 1e6 }));
