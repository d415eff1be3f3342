import { describe, expect, it } from 'vitest';
import { CSV_HEADER } from '../../../src/core/csv/session-csv-format.ts';
import { parseSessionCsv, SessionCsvParser } from '../../../src/core/csv/session-csv-parse.ts';
import { importBytes, createImporter } from '../../../src/core/import/import.ts';
import { createRng } from '../../../src/core/random/seeded.ts';

/**
 * Issue 18: the app's worker parses the six channels straight into Float32 columns (what storage
 * keeps), time in Float64. Each cell must be the double of its text rounded once to float32
 * (Math.fround(Number(cell))), exactly what Float32Array.from of the Float64 parse gave before,
 * on the byte fast path, the Number() path for 17-digit cells and the string path alike.
 */
function csvRows(n: number, seed: number): { text: string; cells: string[][] } {
  const rng = createRng(seed);
  const cells: string[][] = [];
  for (let i = 0; i < n; i++) {
    const row = [String(i / 100 + 0.0000001 * i)];
    // 17-digit doubles (Number() path), short decimals (exact fast path), a signed zero-ish one
    row.push(String(rng.normal() * 0.01), String(rng.normal() * 0.013), String(9.8 + rng.normal() * 0.02));
    row.push((rng.normal() * 0.1).toFixed(3), String(-Math.abs(rng.normal()) * 1e-7), String(rng.normal() * 123.456));
    cells.push(row);
  }
  const lines = cells.map((r, i) => (i % 97 === 5 ? r.join(', ') : r.join(','))); // spaces: the string path
  return { text: `${CSV_HEADER.replace(',step', '')}\n${lines.join('\n')}\n`, cells };
}

describe('SessionCsvParser channels: float32', () => {
  it('fills Float32 channels with each cell rounded once to float32, time as Float64 at full precision', () => {
    const { text, cells } = csvRows(3000, 11);
    const rec = parseSessionCsv(text, 'a.csv', { channels: 'float32' });
    expect(rec.timeS).toBeInstanceOf(Float64Array);
    for (const c of [...rec.accMps2, ...rec.gyroDps]) expect(c).toBeInstanceOf(Float32Array);
    const cols = [rec.timeS, ...rec.accMps2, ...rec.gyroDps];
    let differsFromDouble = 0;
    for (let i = 0; i < cells.length; i++) {
      expect(rec.timeS[i]).toBe(Number(cells[i][0]));
      for (let c = 1; c < 7; c++) {
        const cell = cells[i][c].trim();
        expect(cols[c][i]).toBe(Math.fround(Number(cell)));
        if (cols[c][i] !== Number(cell)) differsFromDouble++;
      }
    }
    // the rounding is real (most 17-digit cells are not float32 values), so the checks above can fail
    expect(differsFromDouble).toBeGreaterThan(3000 * 4);
  });

  it('gives the same values as Float32Array.from of the default Float64 parse (what storage kept before)', () => {
    const { text } = csvRows(2000, 12);
    const f64 = parseSessionCsv(text);
    const f32 = parseSessionCsv(text, undefined, { channels: 'float32' });
    expect(f64.accMps2[0]).toBeInstanceOf(Float64Array); // the CLI's default stays full precision
    for (let k = 0; k < 3; k++) {
      expect(Array.from(f32.accMps2[k])).toEqual(Array.from(Float32Array.from(f64.accMps2[k])));
      expect(Array.from(f32.gyroDps[k])).toEqual(Array.from(Float32Array.from(f64.gyroDps[k])));
    }
    expect(Array.from(f32.timeS)).toEqual(Array.from(f64.timeS));
  });

  it('rows of short decimals (the WebAssembly row scanner takes them, appended as Float64 columns) are rounded to float32 the same way', () => {
    const rng = createRng(15);
    const cells: string[][] = [];
    for (let i = 0; i < 5000; i++) {
      cells.push([(i / 100).toFixed(2), ...Array.from({ length: 6 }, (_, c) => (c === 2 ? 9.8 : 0) + rng.normal() * 0.1).map((v) => v.toFixed(6))]);
    }
    const text = `${CSV_HEADER.replace(',step', '')}\n${cells.map((r) => r.join(',')).join('\n')}\n`;
    const rec = parseSessionCsv(text, 'd.csv', { channels: 'float32' });
    const cols = [rec.timeS, ...rec.accMps2, ...rec.gyroDps];
    let rounded = 0;
    for (let i = 0; i < cells.length; i++) {
      expect(rec.timeS[i]).toBe(Number(cells[i][0]));
      for (let c = 1; c < 7; c++) {
        expect(cols[c][i]).toBe(Math.fround(Number(cells[i][c])));
        if (cols[c][i] !== Number(cells[i][c])) rounded++;
      }
    }
    expect(rounded).toBeGreaterThan(5000 * 5); // six-decimal cells are rarely float32 values: the rounding is there to see
  });

  it('keeps Float32 across the columns growing (pieces of any size, doublings)', () => {
    const { text, cells } = csvRows(9000, 13); // > 2 × the initial 4096 rows: two doublings
    const p = new SessionCsvParser('b.csv', { channels: 'float32' });
    const bytes = new TextEncoder().encode(text);
    for (let i = 0; i < bytes.length; i += 777) p.pushBytes(bytes.subarray(i, i + 777));
    const rec = p.finish();
    expect(rec.timeS.length).toBe(9000);
    expect(rec.gyroDps[2]).toBeInstanceOf(Float32Array);
    expect(rec.gyroDps[2][8999]).toBe(Math.fround(Number(cells[8999][6])));
    expect(rec.accMps2[0][0]).toBe(Math.fround(Number(cells[0][1])));
  });

  it('an importer told the file size sizes its columns from the first piece (no doubling to 2^k rows)', () => {
    const { text } = csvRows(20000, 14);
    const bytes = new TextEncoder().encode(text);
    const rec = importBytes('c.csv', bytes);
    const n = rec.timeS.length;
    expect(n).toBe(20000);
    // reserved for the estimated rows (+2 %, +16): the columns come back as views of that buffer.
    // Doubling instead ends at 32 768 rows (61 % full), and the result is a right-sized copy.
    expect(rec.timeS.buffer.byteLength).toBeGreaterThan(n * 8);
    expect(rec.timeS.buffer.byteLength).toBeLessThanOrEqual(Math.ceil(n * 1.1) * 8); // the estimate's margin, with the rows' lengths varying by a few bytes
    // and with channels: 'float32' the channels are 4 bytes a value
    const imp = createImporter('c.csv', { totalBytes: bytes.length, channels: 'float32' });
    for (let i = 0; i < bytes.length; i += 1 << 16) imp.push(bytes.subarray(i, i + (1 << 16)));
    const r32 = imp.finish();
    expect(r32.accMps2[2]).toBeInstanceOf(Float32Array);
    expect(r32.accMps2[2].buffer.byteLength).toBeLessThanOrEqual(Math.ceil(n * 1.1) * 4);
    expect(Array.from(r32.accMps2[2])).toEqual(Array.from(Float32Array.from(rec.accMps2[2])));
  });
});
