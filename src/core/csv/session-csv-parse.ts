import { strFromU8, strToU8 } from 'fflate';
import { DataError, isDataError } from '../errors.ts';
import { MAX_EXACT, POW10 } from './fast-number.ts';
import type { Gap, GapReason, Recording, RecordingMeta, Step } from '../recording/recording.ts';
import { GrowableColumns } from './growable.ts';
import { loadChunk, SCAN_CAP, scanRows } from './row-scanner.ts';
import { CSV_HEADER, META_KEYS } from './session-csv-format.ts';
import type { CoreText } from '../text.ts';
import { CSV_TEXTS as T } from './texts.ts';
import { printable } from '../printable.ts';
import { fitsFloat32, MAX_LINE_CHARS, MAX_META_CHARS, MAX_META_LINES } from '../import/limits.ts';

const HEADER_FIELDS = CSV_HEADER.split(',');

/** Precision of the six channel columns a parse returns (time is always Float64). */
export type ChannelPrecision = 'float64' | 'float32';

export interface SessionCsvParserOptions {
  /**
   * 'float32': each cell's double rounded to float32 as it is stored in the column (storage keeps
   * Float32, chunks.ts packChunk, so the stored values are the same; 4 bytes a value instead of 8,
   * issue 18). 'float64' (default): full precision, for the CLI.
   */
  channels?: ChannelPrecision;
}
const GAP_REASONS: GapReason[] = ['hidden', 'timestamp', 'pause', 'interrupted'];

/**
 * Streaming parser for the app's CSV (see session-csv-format.ts). Feed bytes (`pushBytes`) or
 * text (`push`) in pieces of any size, then `finish`. Regular data rows are read straight from
 * the bytes (fast-number.ts); any row that is not of the plain form goes through the string
 * path, which gives the same values and names the line and field of a problem. Any bad row
 * throws a DataError; nothing is returned then, so a caller that stores only on success writes
 * nothing.
 */
export class SessionCsvParser {
  private readonly file?: string;
  /**
   * The unfinished last line, in copied pieces, joined once when its newline (or the end)
   * arrives: a line spread over many chunks used to be re-concatenated on every chunk (a 100 MB
   * line: 20 s and 3.7 GB).
   */
  private carry: Uint8Array[] = [];
  private carryBytes = 0;
  private metaLines = 0;
  private metaChars = 0;
  private lineNo = 0;
  private readonly row = new Float64Array(7);
  private labelBytes: Uint8Array | null = null;
  private header: string[] | null = null;
  private hasStep = false;
  /** time_s and the six channels, in CSV column order. */
  private readonly data: GrowableColumns;
  private readonly steps: Step[] = [];
  private readonly gaps: Gap[] = [];
  private readonly meta: RecordingMeta = { sourceFormat: 'inertial-lab-csv' };
  private lastT = -Infinity;
  private currentStep: Step | null = null;
  private expectedBytes = 0;
  /** The WebAssembly row scanner is used until it turns out to be unavailable. */
  private useScanner = true;
  private scanned = 0;
  private bytesSeen = 0;

  constructor(fileName?: string, opts: SessionCsvParserOptions = {}) {
    this.file = fileName;
    this.data = new GrowableColumns(7, 4096, opts.channels === 'float32' ? 1 : 7);
  }

  /**
   * The whole input's size in bytes, when the reader knows it: after the first piece the columns
   * are sized for the rows to come (from that piece's bytes per row), instead of doubling.
   */
  expectBytes(totalBytes: number): void {
    this.expectedBytes = totalBytes;
  }

  get linesRead(): number {
    return this.lineNo;
  }

  push(text: string): void {
    this.pushBytes(strToU8(text));
  }

  pushBytes(chunk: Uint8Array): void {
    const b = chunk;
    let start = 0;
    this.bytesSeen += chunk.length;
    if (this.carryBytes) {
      const nl = chunk.indexOf(10);
      this.checkLength(this.carryBytes + (nl < 0 ? chunk.length : nl));
      if (nl < 0) {
        this.carry.push(copyBytes(chunk, 0, chunk.length));
        this.carryBytes += chunk.length;
        return;
      }
      this.carry.push(chunk.subarray(0, nl));
      const line = this.takeCarry();
      this.lineBytes(line, 0, line.length);
      start = nl + 1;
    }
    let loaded: boolean | null = null; // the chunk handed to the row scanner (once, when first needed)
    let skip = 0;
    for (;;) {
      if (this.header && skip === 0 && this.useScanner) {
        loaded ??= loadChunk(b);
        if (!loaded) this.useScanner = false;
        else if (this.scannedRows(start)) start = this.scanned;
        else skip = 64; // a stretch the scanner does not take (labels): the next lines in JS
      } else if (skip > 0) skip--;
      const nl = b.indexOf(10, start);
      if (nl < 0) break;
      this.checkLength(nl - start);
      this.lineBytes(b, start, nl);
      start = nl + 1;
    }
    if (start < b.length) {
      this.checkLength(b.length - start);
      this.carry.push(copyBytes(b, start, b.length));
      this.carryBytes = b.length - start;
    }
    if (this.expectedBytes && this.data.length > 0 && this.bytesSeen < this.expectedBytes) {
      // 2 % over the estimate: rows of one recording have nearly the same length
      this.data.reserve(Math.ceil((this.data.length * this.expectedBytes * 1.02) / this.bytesSeen) + 16);
      this.expectedBytes = 0; // once
    }
  }

  finish(): Recording {
    const last = this.takeCarry(); // the last line, when no newline ends the file
    if (last.length) this.lastLine(last);
    if (!this.header) this.fail(T('noHeader', { expected: CSV_HEADER }));
    if (this.data.length === 0) this.fail(T('noDataRows'), undefined, this.lineNo);
    this.closeStep();
    const cols = this.data.toArrays();
    return {
      timeS: cols[0] as Float64Array, // column 0 is always Float64 (GrowableColumns' float32From >= 1)
      accMps2: [cols[1], cols[2], cols[3]],
      gyroDps: [cols[4], cols[5], cols[6]],
      steps: this.steps,
      gaps: this.gaps,
      meta: this.meta,
    };
  }

  /**
   * The plain rows from byte `start` of the loaded chunk through the WebAssembly scanner
   * (row-scanner.ts), appended as the byte path would append them; false when it took none.
   * `this.scanned` is then the first byte it did not take.
   */
  private scannedRows(start: number): boolean {
    let taken = 0;
    let at = start;
    for (;;) {
      const r = scanRows(at, this.hasStep, this.lastT, MAX_LINE_CHARS);
      if (r.rows === 0) break;
      // an empty step cell ends a step in progress, as fastDataLine's stepCell('') does
      if (this.currentStep) this.closeStep();
      this.labelBytes = null;
      this.data.appendRows(r.columns, r.rows);
      this.lineNo += r.rows;
      this.lastT = r.lastT;
      taken += r.rows;
      at = r.next;
      if (r.rows < SCAN_CAP) break;
    }
    this.scanned = at;
    return taken > 0;
  }

  /** The carried pieces as one line (emptied). */
  private takeCarry(): Uint8Array {
    const parts = this.carry;
    this.carry = [];
    this.carryBytes = 0;
    if (parts.length === 1) return parts[0];
    const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
    let o = 0;
    for (const p of parts) {
      out.set(p, o);
      o += p.length;
    }
    return out;
  }

  /** A line (the next one) longer than the import limit is refused before it is held. */
  private checkLength(bytes: number): void {
    if (bytes > MAX_LINE_CHARS) this.fail(T('lineTooLong', { max: MAX_LINE_CHARS }), undefined, this.lineNo + 1);
  }

  /**
   * The file's last line with no newline after it. After data rows, one that is not a complete
   * row (the file ends inside it: an export cut off) is dropped with a warning in meta.extra and
   * the rows before it are kept; only this line may be incomplete, any other bad row is an error.
   */
  private lastLine(b: Uint8Array): void {
    const rows = this.data.length;
    if (!this.header || rows === 0) return this.lineBytes(b, 0, b.length);
    try {
      this.lineBytes(b, 0, b.length);
    } catch (e) {
      if (!isDataError(e) || this.data.length !== rows) throw e;
      const text = T('truncatedLastLine', { file: this.file ?? 'the file', line: this.lineNo });
      this.setExtra('warning_truncated_last_line', text.text); // English, like the importers' warnings
    }
  }

  /** One line b[s, e) without its '\n'. Data rows try the byte path first. */
  private lineBytes(b: Uint8Array, s: number, e: number): void {
    if (e > s && b[e - 1] === 13) e--;
    if (this.header && e > s && b[s] !== 35 && this.fastDataLine(b, s, e)) {
      this.lineNo++;
      return;
    }
    this.line(strFromU8(b.subarray(s, e)));
  }

  /**
   * A plain data row read from bytes; false (nothing consumed) when it needs the string path.
   * The number scan of fast-number.ts is written out here: this loop runs ~10 M times for an
   * 8-hour record and a call per cell cost a third of the parse time.
   */
  private fastDataLine(b: Uint8Array, s: number, e: number): boolean {
    const row = this.row;
    let p = s;
    for (let c = 0; c < 7; c++) {
      const neg = b[p] === 45;
      if (neg) p++;
      const d0 = p;
      let mant = 0;
      let ch = b[p];
      // No `p < e` in these loops: b[e] is the line's '\r' or '\n', or past the end of a copied
      // line (undefined), never a digit or '.', so the scan stops at e by itself.
      while (ch >= 48 && ch <= 57) {
        mant = mant * 10 + (ch - 48);
        ch = b[++p];
      }
      if (p === d0) return false;
      let frac = 0;
      if (ch === 46) {
        ch = b[++p];
        while (ch >= 48 && ch <= 57) {
          mant = mant * 10 + (ch - 48);
          frac++;
          ch = b[++p];
        }
      }
      if (mant <= MAX_EXACT && frac <= 22) row[c] = (neg ? -mant : mant) / POW10[frac]; // exact: see fast-number.ts
      else {
        // 16–17 significant digits (full-precision doubles): this cell alone through Number()
        while (p < e && b[p] !== 44) p++;
        const v = Number(asciiCell(b, neg ? d0 - 1 : d0, p));
        if (!fitsFloat32(v)) return false; // NaN, ±Infinity, beyond float32: the string path says which
        row[c] = v;
        ch = p < e ? b[p] : -1;
      }
      if (c < 6) {
        if (p >= e || ch !== 44) return false;
        p++;
      }
    }
    let labelStart = -1;
    if (p < e) {
      if (b[p] !== 44 || !this.hasStep) return false;
      labelStart = p + 1;
      for (let i = labelStart; i < e; i++) {
        const ch = b[i];
        if (ch === 44 || ch === 34 || ch === 32 || ch === 9 || ch > 126) return false; // quotes, spaces, unicode: string path
      }
    }
    const t = row[0];
    if (!(t > this.lastT)) return false; // the string path reports it with the line number
    this.lastT = t;
    const i = this.data.nextRow();
    const cols = this.data.cols;
    for (let c = 0; c < 7; c++) cols[c][i] = row[c];
    if (labelStart < 0 || labelStart === e) {
      if (this.currentStep) this.stepCell('', t);
    } else if (this.currentStep && this.labelBytes && sameBytes(this.labelBytes, b, labelStart, e)) this.currentStep.endS = t;
    else {
      const bytes = copyBytes(b, labelStart, e);
      this.stepCell(strFromU8(bytes), t);
      this.labelBytes = bytes;
    }
    return true;
  }

  private line(raw: string): void {
    this.lineNo++;
    let s = raw.endsWith('\r') ? raw.slice(0, -1) : raw;
    if (this.lineNo === 1 && s.charCodeAt(0) === 0xfeff) s = s.slice(1);
    if (s.length === 0) return;
    if (s.charCodeAt(0) === 35 /* # */) {
      if (!this.header) this.metaLine(s);
      return;
    }
    if (!this.header) {
      this.headerLine(s);
      return;
    }
    this.dataLine(s);
  }

  private headerLine(s: string): void {
    const fields = s.split(',').map((f) => f.trim().replace(/^"(.*)"$/, '$1'));
    const core = HEADER_FIELDS.slice(0, 7);
    const ok =
      (fields.length === 7 || (fields.length === 8 && fields[7] === 'step')) &&
      core.every((f, i) => fields[i] === f);
    if (!ok) {
      this.fail(T('badHeader', { found: printable(s, 120), expected: CSV_HEADER }));
    }
    this.header = fields;
    this.hasStep = fields.length === 8;
  }

  private metaLine(s: string): void {
    const m = /^#\s*([A-Za-z0-9_.-]+)\s*:\s?(.*)$/.exec(s);
    if (!m) return; // a plain comment
    const [, key, value] = m;
    if (key === 'format') return;
    if (key !== 'gap') {
      // limits first (issue 17: 50 000 key lines took minutes); `# gap:` lines are data
      this.metaChars += s.length;
      if (++this.metaLines > MAX_META_LINES) this.fail(T('metaTooMany', { max: MAX_META_LINES }));
      if (this.metaChars > MAX_META_CHARS) this.fail(T('metaTooLarge', { max: MAX_META_CHARS }));
    }
    if (key === 'gap') {
      const [a, b, reason] = value.trim().split(/\s+/);
      const startS = Number(a);
      const endS = Number(b);
      if (!Number.isFinite(startS) || !Number.isFinite(endS) || endS < startS) {
        this.fail(T('badGap', { value }), 'gap');
      }
      const r = (GAP_REASONS as string[]).includes(reason) ? (reason as GapReason) : 'timestamp';
      this.gaps.push({ startS, endS, reason: r });
      return;
    }
    if (key.startsWith('x-')) {
      this.setExtra(key.slice(2), value);
      return;
    }
    const field = Object.hasOwn(META_KEYS, key) ? (META_KEYS as Record<string, keyof RecordingMeta>)[key] : undefined;
    if (!field) {
      this.setExtra(key, value);
      return;
    }
    const target = this.meta as unknown as Record<string, unknown>;
    if (field === 'startEpochMs') {
      const v = Number(value);
      if (Number.isFinite(v)) target[field] = v;
    } else if (field === 'accSignFlipped') {
      target[field] = value.trim() === 'true';
    } else if (field === 'sourceFormat') {
      // keep: a re-imported file says where it originally came from
      target[field] = value.trim();
    } else {
      target[field] = value;
    }
  }

  /**
   * meta.extra[key] = value, in place (re-spreading the object for every line was quadratic);
   * defined as an own property so that a key such as `__proto__` is kept as data.
   */
  private setExtra(key: string, value: string): void {
    Object.defineProperty((this.meta.extra ??= {}), key, { value, enumerable: true, writable: true, configurable: true });
  }

  private dataLine(s: string): void {
    const f = s.split(',');
    const want = this.hasStep ? 8 : 7;
    if (f.length !== want && !(this.hasStep && f.length === 7)) {
      this.fail(T('fieldCount', { want, columns: this.header!.join(', '), found: f.length }));
    }
    const t = this.num(f[0], 'time_s');
    if (!(t > this.lastT)) {
      this.fail(T('timeNotIncreasing', { t: f[0], last: String(this.lastT) }), 'time_s');
    }
    this.lastT = t;
    const values = [t];
    for (let c = 0; c < 6; c++) values.push(this.num(f[c + 1], HEADER_FIELDS[c + 1]));
    const i = this.data.nextRow();
    for (let c = 0; c < 7; c++) this.data.cols[c][i] = values[c];
    this.stepCell(this.hasStep && f.length === 8 ? f[7].trim() : '', t);
  }

  private stepCell(label: string, t: number): void {
    const cur = this.currentStep;
    if (cur && cur.label === label) {
      cur.endS = t;
      return;
    }
    this.closeStep();
    this.labelBytes = null;
    if (label) this.currentStep = { label: label.replace(/^"(.*)"$/, '$1'), startS: t, endS: t };
  }

  private closeStep(): void {
    if (this.currentStep) this.steps.push(this.currentStep);
    this.currentStep = null;
  }

  private num(cell: string | undefined, field: string): number {
    if (cell === undefined || cell.trim() === '') this.fail(T('valueMissing'), field);
    const v = Number(cell);
    if (Number.isNaN(v)) {
      this.fail(/^\s*[-+]?nan\s*$/i.test(cell) ? T('nanValue') : T('notANumber', { cell: printable(cell, 40) }), field);
    }
    if (!Number.isFinite(v)) this.fail(T('notFinite', { cell: printable(cell, 40) }), field);
    if (!fitsFloat32(v)) this.fail(T('beyondFloat32', { cell: printable(cell, 40) }), field);
    return v;
  }

  private fail(text: CoreText, field?: string, line: number = this.lineNo): never {
    throw new DataError({ text, file: this.file, line: line || undefined, field });
  }
}

/** Parse a whole CSV text (convenience for small inputs and tests). */
export function parseSessionCsv(text: string, fileName?: string, opts?: SessionCsvParserOptions): Recording {
  const p = new SessionCsvParser(fileName, opts);
  p.push(text);
  return p.finish();
}

function sameBytes(a: Uint8Array, b: Uint8Array, s: number, e: number): boolean {
  if (a.length !== e - s) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[s + i]) return false;
  return true;
}

/**
 * A real copy: callers may pass a Node Buffer, whose slice() is a view, and reuse it for the
 * next read.
 */
function copyBytes(b: Uint8Array, s: number, e: number): Uint8Array {
  const out = new Uint8Array(e - s);
  out.set(b.subarray(s, e));
  return out;
}

/** A short ASCII cell as a string (numbers only; anything else fails Number() and the row falls back). */
function asciiCell(b: Uint8Array, s: number, e: number): string {
  let out = '';
  for (let i = s; i < e; i++) out += String.fromCharCode(b[i]);
  return out;
}
