/**
 * Spine benchmark (issue 2): recorder → store ingest of a simulated 8-hour 60 Hz stream in
 * Debian's Chromium with real IndexedDB (not fake-indexeddb), the JS heap growth during it, the
 * bytes stored per sample; and CSV import speed in MB/s (the core parser, in Node).
 * Targets: ingest ≥ 100× real time, heap growth < 20 MB, ≤ 32 bytes per sample.
 */
import { createServer } from 'node:http';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { build } from 'esbuild';
import { chromium } from 'playwright-core';
import { SessionCsvParser } from '../src/core/csv/session-csv-parse.ts';
import { formatSessionCsv } from '../src/core/csv/session-csv-format.ts';
import { createRng } from '../src/core/random/seeded.ts';
import type { Recording } from '../src/core/recording/recording.ts';
import { timeIt, type Reporter } from './reporter.ts';
import { buildApp, precacheTotal, serve, sessionOpenBench } from './browser/app-open.ts';

const HOURS = 8;
const RATE_HZ = 60;

export default async function ingestBench(r: Reporter): Promise<void> {
  // BENCH_ONLY=app: only issue 18's rows on the built app (the session plot, the precache)
  if (process.env.BENCH_ONLY !== 'app') {
    await browserIngest(r);
    await csvImport(r);
  }
  await appRows(r);
}

/** Issue 18: an 8-h session's plot opened in the built app (Pixel 7 profile), and the precache. */
async function appRows(r: Reporter): Promise<void> {
  if (process.env.BENCH_APP_BUILT !== '1') buildApp(); // set it to reuse .cache/bench/app-dist
  const { bytes, files } = precacheTotal();
  r.report({ name: 'service-worker precache (workbox manifest after vite build)', value: bytes / 1024, unit: 'KiB', target: { op: '<=', value: 2400 }, note: `${files} files` });
  const { server, url } = await serve();
  try {
    const f = await sessionOpenBench(url);
    const note = 'navigation → both plots drawn, median of 3 fresh pages; Pixel 7 profile, Debian chromium; shared 2-core VM';
    r.report({ name: 'open an 8-h 100 Hz session\'s plot (pyramid stored)', value: f.openS, unit: 's', target: { op: '<=', value: 0.5 }, note });
    r.report({ name: 'open an 8-h session\'s plot at 4× CPU throttle', value: f.openThrottledS, unit: 's', target: { op: '<=', value: 0.5 }, note });
    r.report({ name: 'open an 8-h session from a link (new document) at 4× CPU throttle', value: f.directThrottledS, unit: 's', note: 'navigation start → both plots drawn, median of 3; HTML, main chunk, route, Plotly and the database on the way' });
    r.report({ name: 'first open of an 8-h session without a pyramid (built and saved then)', value: f.firstOpenS, unit: 's', note: 'a recorder\'s session; imports and examples store theirs when saved' });
    r.report({
      name: 'Allan test of the 8-h session in the app: Run → result on the page',
      value: f.allan.medianS,
      unit: 's',
      note: `median of 3 runs (${f.allan.runsS.map((x) => x.toFixed(2)).join(', ')} s), each a new job worker: its start and chunk, the recording moved to it, the octave analysis, the result back; Pixel 7 profile, 1×, one job (2 logical CPUs)`,
    });
    r.report({
      name: 'Allan of the 8-h session: compute in the app\'s job worker (Chromium)',
      value: f.allan.medianComputeS,
      unit: 's',
      target: { op: '<=', value: 0.5 },
      note: `the same runs (${f.allan.computeS.map((x) => x.toFixed(2)).join(', ')} s): the job's receipt of the recording to its result, as it reports it (jobComputeS)`,
    });
  } finally {
    server.close();
  }
}

async function browserIngest(r: Reporter): Promise<void> {
  const dir = join('.cache', 'bench', 'ingest');
  mkdirSync(dir, { recursive: true });
  await build({ entryPoints: ['bench/browser/ingest-page.ts'], bundle: true, format: 'esm', outfile: join(dir, 'page.js'), logLevel: 'error' });
  writeFileSync(join(dir, 'index.html'), '<!doctype html><script type="module" src="page.js"></script>');
  const files: Record<string, [string, string]> = {
    '/': ['index.html', 'text/html'],
    '/page.js': ['page.js', 'text/javascript'],
  };
  const { readFileSync } = await import('node:fs');
  const server = createServer((req, res) => {
    const f = files[req.url ?? '/'];
    if (!f) return void res.writeHead(404).end();
    res.writeHead(200, { 'content-type': f[1] }).end(readFileSync(join(dir, f[0])));
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const port = (server.address() as { port: number }).port;
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--enable-precise-memory-info'],
  });
  try {
    const page = await browser.newPage();
    await page.goto(`http://127.0.0.1:${port}/`);
    await page.waitForFunction(() => typeof window.runIngest === 'function');
    const cdp = await page.context().newCDPSession(page);
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    const before = await heap();
    let peak = before;
    const sampler = setInterval(() => void cdp.send('Runtime.getHeapUsage').then((u) => (peak = Math.max(peak, u.usedSize))).catch(() => undefined), 500);
    const res = await page.evaluate(([h, hz]) => window.runIngest(h, hz), [HOURS, RATE_HZ] as const);
    clearInterval(sampler);
    const after = await heap();
    r.report({ name: `ingest ${HOURS} h @ ${RATE_HZ} Hz → IndexedDB (Chromium)`, value: res.realTimeFactor, unit: '× real time', target: { op: '>=', value: 100 }, note: `${res.samples} samples in ${res.seconds.toFixed(1)} s` });
    r.report({ name: 'JS heap growth after the recording (after GC)', value: (after - before) / 2 ** 20, unit: 'MB', target: { op: '<=', value: 20 } });
    r.report({ name: 'JS heap peak above start during the recording', value: (peak - before) / 2 ** 20, unit: 'MB', note: 'sampled every 0.5 s, garbage included' });
    r.report({ name: 'bytes stored per sample (chunk payload + overhead estimate)', value: res.estimatedBytesPerSample, unit: 'B', target: { op: '<=', value: 32 } });
    r.report({ name: `open the ${HOURS} h session: read all chunks + min/max envelope for the plot`, value: res.openSeconds, unit: 's', note: 'what the worker does before the first plot' });
    r.report({ name: 'bytes per sample by navigator.storage.estimate()', value: res.storageUsageBytesPerSample, unit: 'B', note: 'includes LevelDB overhead, may lag compaction' });
  } finally {
    await browser.close();
    server.close();
  }
}

async function csvImport(r: Reporter): Promise<void> {
  const n = 360_000; // 1 h at 100 Hz
  const rng = createRng(3);
  const col = (mean: number, sd: number) => Float64Array.from({ length: n }, () => mean + sd * rng.normal());
  const rec: Recording = {
    timeS: Float64Array.from({ length: n }, (_, i) => i / 100),
    accMps2: [col(0, 0.02), col(0, 0.02), col(9.8, 0.02)],
    gyroDps: [col(0, 0.1), col(0, 0.1), col(0, 0.1)],
    steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
  };
  const text = [...formatSessionCsv(rec)].join('');
  const mb = Buffer.byteLength(text) / 1e6;
  const sec = await timeIt(() => {
    const p = new SessionCsvParser('bench.csv');
    for (let i = 0; i < text.length; i += 1 << 20) p.push(text.slice(i, i + (1 << 20)));
    p.finish();
  }, 3);
  r.report({ name: 'CSV import (core parser, 1 h @ 100 Hz, full precision)', value: mb / sec, unit: 'MB/s', note: `${mb.toFixed(1)} MB in ${sec.toFixed(2)} s` });
}
