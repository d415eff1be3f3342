import { afterEach, describe, expect, it } from 'vitest';
import { SessionCsvParser, type SessionCsvParserOptions } from '../../../src/core/csv/session-csv-parse.ts';
import { disableRowScannerForTests, loadChunk, scanRows } from '../../../src/core/csv/row-scanner.ts';
import { createRng } from '../../../src/core/random/seeded.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';
import { isDataError } from '../../../src/core/errors.ts';

/**
 * Issue 18: the WebAssembly row scanner (row-scanner.wat) reads the plain rows of the app's CSV.
 * A parse with it must give what the parse without it gives (the JS byte path, itself checked
 * against Number() in session-csv.test.ts): every value to the bit (−0 included), the steps,
 * gaps, meta, warnings, and every refusal with its line and field.
 */
const HEADER = 'time_s,acc_x_mps2,acc_y_mps2,acc_z_mps2,gyro_x_dps,gyro_y_dps,gyro_z_dps';

/** Cells in every form a writer may produce; most plain (the scanner's), some it leaves to JS. */
function cell(rng: ReturnType<typeof createRng>, odd: number): string {
  const x = (rng.uniform() - 0.5) * 10 ** Math.floor(rng.uniform() * 8 - 4);
  const k = rng.uniform() < odd ? Math.floor(rng.uniform() * 9) : 9;
  if (k === 0) return x.toExponential(Math.floor(rng.uniform() * 8));
  if (k === 1) return x.toPrecision(17); // beyond 2^53 as a mantissa: the JS path (Number)
  if (k === 2) return '-0';
  if (k === 3) return String(Math.round(x * 1000));
  if (k === 4) return x.toFixed(Math.floor(rng.uniform() * 12));
  if (k === 5) return '0.' + '0'.repeat(21) + '5'; // frac 22: the last the fast path takes
  if (k === 6) return '0.' + '0'.repeat(22) + '5'; // frac 23: not
  if (k === 7) return '9007199254740993'; // 2^53 + 1
  if (k === 8) return '1.'; // digits, point, no fraction
  // what the app writes; with odd = 0 never an exponent (String() writes 1e-7 for tiny values)
  return odd === 0 ? Math.fround(x).toFixed(9) : String(Math.fround(x));
}

/** `odd`: the share of cells not in the plain form (a row with one goes to the JS path). */
function csv(rows: number, seed: number, o: { step?: boolean; crlf?: boolean; labels?: readonly string[]; odd?: number } = {}): string {
  const rng = createRng(seed);
  const nl = o.crlf ? '\r\n' : '\n';
  const lines = ['# format: inertial-lab-csv/1', '# name: scanner', o.step ? HEADER + ',step' : HEADER];
  for (let i = 0; i < rows; i++) {
    const cells = [String(i / 100), ...Array.from({ length: 6 }, () => cell(rng, o.odd ?? 0.01))];
    if (o.step) cells.push(o.labels ? o.labels[Math.floor(i / 41) % o.labels.length] : '');
    lines.push(cells.join(','));
  }
  return lines.join(nl) + nl;
}

type Outcome = { rec: Recording } | { error: [number | undefined, string | undefined, string] };

function parse(text: string, scanner: boolean, pieces: number, opts?: SessionCsvParserOptions): Outcome {
  disableRowScannerForTests(!scanner);
  const bytes = new TextEncoder().encode(text);
  const p = new SessionCsvParser('s.csv', opts);
  try {
    const size = Math.ceil(bytes.length / pieces);
    for (let i = 0; i < bytes.length; i += size) p.pushBytes(bytes.subarray(i, i + size));
    return { rec: p.finish() };
  } catch (e) {
    if (!isDataError(e)) throw e;
    return { error: [e.line, e.field, e.message] };
  }
}

function expectSame(text: string, pieces: number, opts?: SessionCsvParserOptions): Outcome {
  const js = parse(text, false, pieces, opts);
  const wasm = parse(text, true, pieces, opts);
  if ('error' in js) {
    expect(wasm).toEqual(js);
    return js;
  }
  if (!('rec' in wasm)) throw new Error(`the scanner refused what JS read: ${JSON.stringify(wasm)}`);
  const cols = (r: Recording) => [r.timeS, ...r.accMps2, ...r.gyroDps];
  const [a, b] = [cols(wasm.rec), cols(js.rec)];
  for (let c = 0; c < 7; c++) {
    expect(a[c].length).toBe(b[c].length);
    expect(a[c].constructor).toBe(b[c].constructor);
    for (let i = 0; i < a[c].length; i++) if (!Object.is(a[c][i], b[c][i])) expect([c, i, a[c][i]]).toEqual([c, i, b[c][i]]);
  }
  expect(wasm.rec.steps).toEqual(js.rec.steps);
  expect(wasm.rec.gaps).toEqual(js.rec.gaps);
  expect(wasm.rec.meta).toEqual(js.rec.meta);
  return js;
}

afterEach(() => disableRowScannerForTests(false));

describe('the WebAssembly row scanner', () => {
  it('loads on this Node, and reads plain rows itself (not everything through JS)', () => {
    const bytes = new TextEncoder().encode('0,1,2,3,4,5,6\n0.01,-0,1.5,9.81,0.25,-7,8.\n0.02,1e3,0,0,0,0,0\n');
    expect(loadChunk(bytes)).toBe(true);
    const r = scanRows(0, false, -Infinity, 1 << 20);
    expect(r.rows).toBe(2); // the third row has an exponent: left to JS
    expect(r.next).toBe(bytes.indexOf(10, 14) + 1);
    expect(Array.from(r.columns, (c) => c[1])).toEqual([0.01, -0, 1.5, 9.81, 0.25, -7, 8]);
    expect(Object.is(r.columns[1][1], -0)).toBe(true);
    expect(r.lastT).toBe(0.01);
  });

  for (const [name, opts] of [
    ['no step column', {}],
    ['empty step cells', { step: true }],
    ['labelled stretches (the JS path) between plain ones', { step: true, labels: ['', 'z_up', '', '', 'x_down'] }],
    ['CRLF lines', { step: true, crlf: true, labels: ['', 'q'] }],
  ] as const) {
    it(`${name}: the same recording as without it, in one piece and cut anywhere`, () => {
      for (const odd of [0.01, 0.3]) {
        const text = csv(3000, name.length, { ...opts, odd });
        for (const pieces of [1, 7, 311]) expectSame(text, pieces);
        expectSame(text, 5, { channels: 'float32' });
      }
    });
  }

  it('the same refusals, with the same line and field: time not increasing, an empty cell, NaN, a stray step cell', () => {
    const lines = csv(500, 3, { odd: 0 }).trimEnd().split('\n'); // all plain: the scanner meets the bad row
    const bad = (i: number, row: string) => [...lines.slice(0, i), row, ...lines.slice(i + 1)].join('\n') + '\n';
    const at = lines.length - 100;
    const cases = [
      bad(at, lines[at].replace(/^[^,]*/, '0')), // time back to 0
      bad(at, lines[at].replace(/^[^,]*/, lines[at - 1].split(',')[0])), // time repeated
      bad(at, lines[at].replace(/,[^,]*,/, ',,')), // an empty acc_x
      bad(at, lines[at].replace(/,[^,]*$/, ',NaN')), // NaN gyro_z
      bad(at, lines[at] + ','), // a step cell with no step column
      bad(at, lines[at] + ',1'), // an eighth number
    ];
    for (const text of cases) {
      const out = expectSame(text, 3);
      expect('error' in out && out.error[0]).toBe(at + 1);
    }
  });

  it('a plain row longer than the line limit (1 Mi characters of leading zeros) is refused as without it', () => {
    const lines = csv(50, 6, { odd: 0 }).trimEnd().split('\n');
    lines[30] = lines[30].replace(',', ',' + '0'.repeat(1 << 20)); // acc_x = 000…0x.xxx, still ≤ 2^53
    const out = expectSame(lines.join('\n') + '\n', 1); // one piece: the row is whole in the scanner's input
    expect('error' in out && out.error[0]).toBe(31);
  });

  it('a file cut off inside its last row: the same rows kept and the same warning', () => {
    const full = csv(800, 4, { odd: 0 });
    const lastRow = full.lastIndexOf('\n', full.length - 2) + 1;
    const text = full.slice(0, lastRow) + full.slice(lastRow).split(',').slice(0, 4).join(','); // four cells of seven, no newline
    const out = expectSame(text, 4);
    expect('rec' in out && out.rec.meta.extra?.warning_truncated_last_line).toMatch(/line/);
  });
});
