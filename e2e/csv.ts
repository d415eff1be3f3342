import { expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { sessionCsvText } from '../src/core/csv/session-csv-format.ts';

/**
 * The one CSV reader of the e2e specs: RFC 4180 fields (quotes, doubled quotes, commas inside
 * quotes), `# key: value` metadata lines apart from the table, and the header row. Cells stay
 * text; `numbers()` reads them as numbers (empty → NaN) for the numeric exports.
 */
export interface CsvFile {
  /** `# key: value` lines, in order (a repeated key keeps its last value). */
  meta: Record<string, string>;
  header: string[];
  /** Every table row as text cells, header excluded. */
  cells: string[][];
  /** Every table row keyed by the header. */
  rows: Record<string, string>[];
}

export function splitCsvLine(line: string): string[] {
  const out: string[] = [];
  let cur = '';
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const ch = line[i];
    if (quoted) {
      if (ch === '"' && line[i + 1] === '"') {
        cur += '"';
        i++;
      } else if (ch === '"') quoted = false;
      else cur += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ',') {
      out.push(cur);
      cur = '';
    } else cur += ch;
  }
  out.push(cur);
  return out;
}

export function readCsv(text: string): CsvFile {
  const lines = text.replace(/\r\n/g, '\n').trim().split('\n');
  const meta: Record<string, string> = {};
  for (const l of lines.filter((x) => x.startsWith('# '))) {
    const i = l.indexOf(': ');
    if (i > 2) meta[l.slice(2, i)] = l.slice(i + 2);
  }
  const body = lines.filter((l) => !l.startsWith('#') && l !== '').map(splitCsvLine);
  const header = body[0] ?? [];
  const cells = body.slice(1);
  return { meta, header, cells, rows: cells.map((r) => Object.fromEntries(r.map((v, i) => [header[i], v]))) };
}

/** The rows with every cell read as a number (empty → NaN). */
export function numbers(f: CsvFile): Record<string, number>[] {
  return f.rows.map((r) => Object.fromEntries(Object.entries(r).map(([k, v]) => [k, v === '' ? NaN : Number(v)])));
}

/** Click a download button and read the CSV it saves (its name must end in .csv). */
export async function downloadCsv(page: Page, testid: string): Promise<CsvFile> {
  const [d] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-testid="${testid}"]`).click()]);
  expect(d.suggestedFilename()).toMatch(/\.csv$/);
  return readCsv(readFileSync((await d.path())!, 'utf8'));
}

/**
 * An app CSV of a phone lying flat and still (+g on z, nothing else) for `n` samples at 60 Hz,
 * named `name`: the smallest session a spec can import to have one.
 */
export function flatPhoneCsv(n: number, name: string): string {
  return sessionCsvText({
    timeS: Float64Array.from({ length: n }, (_, i) => i / 60),
    accMps2: [new Float64Array(n), new Float64Array(n), new Float64Array(n).fill(9.8)],
    gyroDps: [new Float64Array(n), new Float64Array(n), new Float64Array(n)],
    steps: [], gaps: [], meta: { sourceFormat: 'inertial-lab-csv', name },
  });
}
