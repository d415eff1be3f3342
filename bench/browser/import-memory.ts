/**
 * Issue 18's import row on the built app: an 8-h 100 Hz app CSV (~370 MB, written once into
 * .cache/bench/) chosen in the import panel and saved, in the Pixel 7 profile. Memory: the
 * resident set of every process of the browser (the tab's renderer and the workers it runs in it),
 * summed from /proc every 200 ms, peak minus the figure just before the file is chosen; and the
 * page's JSHeapUsedSize (CDP Performance.getMetrics; the main thread only, not the workers).
 * The profile is a real one on disk (a persistent context in a temporary directory): Playwright's
 * default context is off the record, where Chromium keeps IndexedDB in the browser process's
 * memory, so the saved session itself (≈ 83 MB of chunks → +140 MB anonymous RSS of the browser
 * process, measured) counted as import memory; a phone writes it to disk.
 */
import { createWriteStream, existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { once } from 'node:events';
import { chromium, devices } from 'playwright-core';
import { formatSessionCsv } from '../../src/core/csv/session-csv-format.ts';
import type { Recording } from '../../src/core/recording/recording.ts';

export const IMPORT_CSV = join('.cache', 'bench', 'import-8h-100hz.csv');

/** The CSV in 10-min pieces (never 370 MB in Node's memory either). */
export async function ensureImportCsv(hours = 8, rateHz = 100): Promise<string> {
  if (existsSync(IMPORT_CSV)) return IMPORT_CSV;
  const n = Math.round(hours * 3600 * rateHz);
  const timeS = Float64Array.from({ length: n }, (_, i) => i / rateHz);
  // full-precision doubles, as a phone's export writes them (the 370 MB for 8 h @ 100 Hz)
  const col = (f: (i: number) => number) => Float64Array.from({ length: n }, (_, i) => f(i));
  const rec: Recording = {
    timeS,
    accMps2: [col((i) => 0.01 * Math.sin(i / 977)), col((i) => 0.013 * (((i * 31) % 97) / 97 - 0.5)), col((i) => 9.8 + 0.02 * (((i * 7919) % 101) / 101 - 0.5))],
    gyroDps: [col((i) => 0.1 * (((i * 13) % 89) / 89 - 0.5)), col((i) => 0.05 * Math.cos(i / 333)), col((i) => 0.1 * Math.cos(i / 1999))],
    steps: [], gaps: [], meta: { sourceFormat: 'recorded', name: 'bench 8 h' },
  };
  const out = createWriteStream(IMPORT_CSV);
  for (const piece of formatSessionCsv(rec, true)) if (!out.write(piece)) await once(out, 'drain');
  out.end();
  await once(out, 'finish');
  return IMPORT_CSV;
}

/** Resident bytes of `pid` and (with `descendants`) every process below it (Linux /proc). */
function treeRssBytes(pid: number, descendants = true): number {
  const children = new Map<number, number[]>();
  const rss = new Map<number, number>();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      const ppid = Number(f[1]);
      rss.set(Number(d), Number(f[21]) * 4096);
      children.set(ppid, [...(children.get(ppid) ?? []), Number(d)]);
    } catch {
      /* the process ended meanwhile */
    }
  }
  let total = 0;
  const todo = [pid];
  while (todo.length) {
    const p = todo.pop()!;
    total += rss.get(p) ?? 0;
    if (descendants) todo.push(...(children.get(p) ?? []));
  }
  return total;
}

export interface ImportMemoryFigures {
  fileMb: number;
  seconds: number;
  browserPeakGrowthMb: number;
  /** The peak while the file is read and described, before Save. */
  parsePeakGrowthMb: number;
  pageHeapPeakGrowthMb: number;
}

export async function importMemoryBench(url: string): Promise<ImportMemoryFigures> {
  const file = await ensureImportCsv();
  const profileDir = mkdtempSync(join(tmpdir(), 'import-memory-'));
  const context = await chromium.launchPersistentContext(profileDir, {
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking'],
    ...devices['Pixel 7'],
    serviceWorkers: 'block',
  });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    const cdp = await context.newCDPSession(page);
    await cdp.send('Performance.enable');
    await page.goto(`${url}#/sessions`);
    await page.waitForSelector('[data-testid="import-file"]', { state: 'attached' });
    // the browser's processes are this Node process's descendants (Node's own memory left out)
    const browserRss = () => treeRssBytes(process.pid) - treeRssBytes(process.pid, false);
    const heapNow = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'JSHeapUsedSize')?.value ?? 0;
    await cdp.send('HeapProfiler.collectGarbage');
    const rss0 = browserRss();
    const heap0 = await heapNow();
    let rssPeak = rss0;
    let heapPeak = heap0;
    let parsePeak = rss0;
    const sampler = setInterval(() => {
      rssPeak = Math.max(rssPeak, browserRss());
      void heapNow().then((h) => (heapPeak = Math.max(heapPeak, h))).catch(() => undefined);
    }, 200);
    const t0 = Date.now();
    try {
      await page.locator('[data-testid="import-file"]').setInputFiles(file); // a file on disk: not in the page's memory
      await page.waitForSelector('[data-testid="import-detected"], [data-testid="import-error"]', { timeout: 600_000 });
      if (await page.locator('[data-testid="import-error"]').count()) throw new Error(`import refused: ${await page.locator('[data-testid="import-error"]').innerText()}`);
      parsePeak = rssPeak; // what reading the file took; the rest is the save
      await page.locator('[data-testid="import-save"]').click();
      await page.waitForSelector('[data-testid="import-done"], [data-testid="import-error"]', { timeout: 600_000 });
    } finally {
      clearInterval(sampler);
    }
    return {
      fileMb: statSync(file).size / 1e6,
      seconds: (Date.now() - t0) / 1000,
      browserPeakGrowthMb: (rssPeak - rss0) / 2 ** 20,
      parsePeakGrowthMb: (parsePeak - rss0) / 2 ** 20,
      pageHeapPeakGrowthMb: (heapPeak - heap0) / 2 ** 20,
    };
  } finally {
    await context.close();
    rmSync(profileDir, { recursive: true, force: true });
  }
}
