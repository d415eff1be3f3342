/**
 * Issue 18's browser rows on the built app (vite build, no tsc): the time from navigation to an
 * 8-h session's plot being drawn (`session-plot[data-ready]`) in the Pixel 7 profile, also at 4×
 * CPU throttle (CDP Emulation.setCPUThrottlingRate); and the service worker's precache total (the
 * workbox manifest in sw.js, the files' sizes summed). Run from bench/ingest.bench.ts.
 */
import { execFileSync } from 'node:child_process';
import { createServer, type Server } from 'node:http';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { chromium, devices, type Page } from 'playwright-core';
import { allanRunInApp, type AllanInApp } from './allan-run.ts';

export const APP_DIST = join('.cache', 'bench', 'app-dist');

const MIME: Record<string, string> = {
  '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.webmanifest': 'application/manifest+json',
  '.png': 'image/png', '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.wasm': 'application/wasm',
};

export function buildApp(): void {
  execFileSync('npx', ['vite', 'build', '--logLevel', 'warn', '--outDir', APP_DIST, '--emptyOutDir'], { stdio: 'inherit' });
}

/** Sum of the workbox precache manifest's files (`{url:"…",revision:…}` entries in sw.js). */
export function precacheTotal(dist = APP_DIST): { bytes: number; files: number } {
  const sw = readFileSync(join(dist, 'sw.js'), 'utf8');
  const urls = new Set([...sw.matchAll(/url:"([^"]+)"/g)].map((m) => m[1]));
  let bytes = 0;
  for (const u of urls) bytes += statSync(join(dist, decodeURIComponent(u))).size;
  return { bytes, files: urls.size };
}

export async function serve(dist = APP_DIST): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent((req.url ?? '/').split('?')[0])).replace(/^(\.\.[/\\])+/, '');
    let file = join(dist, path);
    if (!existsSync(file) || statSync(file).isDirectory()) file = join(dist, 'index.html');
    res.writeHead(200, { 'content-type': MIME[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  return { server, url: `http://127.0.0.1:${(server.address() as { port: number }).port}/` };
}

/** An 8-h 100 Hz session written straight into the app's database, as a recorder leaves it (no pyramid). */
export async function storeLongSession(page: Page, hours: number, rateHz: number): Promise<string> {
  return page.evaluate(async ([hours, rateHz]) => {
    const id = 'bench-8h';
    const db: IDBDatabase = await new Promise((ok, no) => {
      const r = indexedDB.open('inertial-lab');
      r.onsuccess = () => ok(r.result);
      r.onerror = () => no(r.error);
    });
    const perChunk = rateHz;
    const chunks = Math.round(hours * 3600);
    const done = (tx: IDBTransaction) => new Promise<void>((ok, no) => { tx.oncomplete = () => ok(); tx.onerror = () => no(tx.error); });
    for (let s = 0; s < chunks; s += 600) {
      const tx = db.transaction('chunks', 'readwrite');
      for (let seq = s; seq < Math.min(chunks, s + 600); seq++) {
        const dtS = Float32Array.from({ length: perChunk }, (_, i) => i / rateHz);
        const values = new Float32Array(6 * perChunk);
        for (let i = 0; i < perChunk; i++) {
          const k = seq * perChunk + i;
          values[i] = 0.01 * Math.sin(k / 977);
          values[2 * perChunk + i] = 9.8 + 0.02 * (((k * 7919) % 101) / 101 - 0.5);
          values[5 * perChunk + i] = 0.1 * Math.cos(k / 1999);
        }
        tx.objectStore('chunks').put({ sessionId: id, seq, t0S: seq, dtS, values });
      }
      await done(tx);
    }
    const n = chunks * perChunk;
    const tx = db.transaction('sessions', 'readwrite');
    tx.objectStore('sessions').put({
      id, name: '8 h bench', kind: 'allan', status: 'complete', createdEpochMs: Date.now(), updatedEpochMs: Date.now(),
      meta: { sourceFormat: 'recorded' }, steps: [], gaps: [], sampleCount: n, firstTimeS: 0, lastTimeS: chunks - 1 + (perChunk - 1) / rateHz,
      chunkCount: chunks, bytes: n * 28, sampleRateHz: rateHz,
    });
    await done(tx);
    db.close();
    return id;
  }, [hours, rateHz] as const);
}

/** Where an open's time went: ms after the navigation at which each step ended (the app's user-timing marks). */
export type OpenSteps = Record<string, number>;

/**
 * Navigation to the session screen → both plots drawn, timed in the page (no polling from
 * outside), with the steps the session screen marks (session-detail.ts, channel-plot.ts).
 */
export async function openPlot(page: Page, id: string): Promise<{ s: number; steps: OpenSteps }> {
  return page.evaluate(async (id) => {
    const t0 = performance.now();
    const ready = new Promise<void>((ok) => {
      const check = () => {
        if (document.querySelector('[data-testid="session-plot"][data-ready="true"]')) {
          obs.disconnect();
          ok();
        }
      };
      const obs = new MutationObserver(check);
      obs.observe(document.body, { subtree: true, childList: true, attributes: true, attributeFilter: ['data-ready'] });
    });
    location.hash = `#/session/${id}`;
    await ready;
    const s = (performance.now() - t0) / 1000;
    const steps: Record<string, number> = {};
    for (const m of performance.getEntriesByType('mark')) if (m.startTime >= t0 && m.name.startsWith('session-open:')) steps[m.name.slice(13)] = Math.round(m.startTime - t0);
    for (const m of performance.getEntriesByType('measure')) {
      if (m.startTime < t0 || !m.name.startsWith('newPlot ')) continue;
      steps[`${m.name.slice(8)} from`] = Math.round(m.startTime - t0);
      steps[`${m.name.slice(8)} drawn`] = Math.round(m.startTime + m.duration - t0);
    }
    return { s, steps };
  }, id);
}

/** Seconds from a new document's navigation start (performance.timeOrigin) to the session plot drawn. */
export async function directOpen(page: Page, href: string): Promise<number> {
  await page.goto(href, { waitUntil: 'commit' });
  const handle = await page.waitForFunction(() => {
    const el = document.querySelector('[data-testid="session-plot"][data-ready="true"]');
    return el ? performance.now() / 1000 : 0;
  }, null, { polling: 'raf', timeout: 60_000 });
  return (await handle.jsonValue()) as number;
}

export interface OpenFigures {
  firstOpenS: number;
  openS: number;
  openThrottledS: number;
  /** A link straight to the session opened in a new document, at 4×: navigation start → both plots drawn. */
  directThrottledS: number;
  /** The steps of the median open, at 1× and at 4×. */
  steps: OpenSteps;
  throttledSteps: OpenSteps;
  /** The Allan test of the same session: Run → the job's result on the page (allan-run.ts). */
  allan: AllanInApp;
}

/**
 * `installed`: the service worker allowed and its precache filled before the timed opens, so the
 * chunks come from Cache Storage as on a student's phone once the app is installed (Chromium
 * also keeps V8's compiled code for scripts a service worker cached at install).
 */
export async function sessionOpenBench(url: string, hours = 8, rateHz = 100, { installed = false } = {}): Promise<OpenFigures> {
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking'],
  });
  try {
    const context = await browser.newContext({ ...devices['Pixel 7'], serviceWorkers: installed ? 'allow' : 'block' });
    // tsx (esbuild keepNames) wraps named functions in __name(); the evaluated code needs it in the page
    await context.addInitScript('globalThis.__name = (f) => f;');
    const page = await context.newPage();
    await page.goto(`${url}#/sessions`);
    await page.waitForSelector('[data-testid="tab-sessions"], nav');
    const id = await storeLongSession(page, hours, rateHz);
    // first open: no pyramid yet (a recorder's session), built and saved on the way
    const firstOpenS = (await openPlot(page, id)).s;
    // the worker installed and active (its install event filled the precache), the page controlled by it
    if (installed) await page.evaluate(() => navigator.serviceWorker.ready.then(() => undefined));
    // a fresh document each time (no chunk, Plotly or screen loaded yet): the stored level only; median of 3
    // (the VM is shared: single runs swing by 2× and more)
    const cdp = await context.newCDPSession(page);
    const opens = async (rate: number) => {
      const runs: { s: number; steps: OpenSteps }[] = [];
      for (let i = 0; i < 3; i++) {
        // about:blank first: a goto that changes only the hash is a same-document navigation, which
        // kept the last open's Plotly, chunks and screen loaded (the "fresh" pages were warm)
        await page.goto('about:blank');
        await page.goto(`${url}#/sessions`);
        await page.waitForSelector('nav');
        // the list as the student sees it before a tap: its rows drawn, the session screen and
        // Plotly loaded while idle (sessions.ts prefetchSessionScreen); directOpen times a link
        await page.waitForSelector('[data-testid="session-row"]');
        await page.waitForFunction(() => performance.getEntriesByName('sessions:prefetched').length > 0);
        if (installed && !(await page.evaluate(() => !!navigator.serviceWorker.controller))) throw new Error('bench: the page is not controlled by the service worker');
        await cdp.send('Emulation.setCPUThrottlingRate', { rate });
        runs.push(await openPlot(page, id));
        await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
      }
      return runs.sort((a, b) => a.s - b.s)[1];
    };
    const one = await opens(1);
    const four = await opens(4);
    console.log(`session open, ms after the navigation (median run): 1× ${JSON.stringify(one.steps)}; 4× ${JSON.stringify(four.steps)}`);
    // a link straight to the session (a new document: HTML, main chunk, route, Plotly, database), at 4×
    const direct: number[] = [];
    for (let i = 0; i < 3; i++) {
      await page.goto('about:blank');
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
      direct.push(await directOpen(page, `${url}#/session/${id}`));
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
    }
    const directThrottledS = direct.sort((a, b) => a - b)[1];
    const allan = await allanRunInApp(page, url, id);
    return { firstOpenS, openS: one.s, openThrottledS: four.s, directThrottledS, steps: one.steps, throttledSteps: four.steps, allan };
  } finally {
    await browser.close();
  }
}
