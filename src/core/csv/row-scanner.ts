import { POW10 } from './fast-number.ts';
import { ROW_SCANNER_WASM } from './row-scanner-wasm.ts';
import { instantiateCoreWasm } from '../wasm-module.ts';

/**
 * The app CSV's plain data rows read in WebAssembly (row-scanner.wat): the same values, to the
 * bit, as session-csv-parse.ts's byte path, ~2× its speed (issue 18). The parser hands each
 * input chunk over once (`load`) and asks for the rows from a line start (`scan`); the scan stops
 * at the first line it does not take (a label, an exponent, anything unusual), which the parser
 * reads itself. Where WebAssembly is missing or refused, `load` says so and the parser reads
 * every line itself, with the same results.
 */

interface ScannerExports {
  memory: { readonly buffer: ArrayBuffer; grow(pages: number): number };
  scanRows(src: number, start: number, end: number, hasStep: number, lastT: number, cols: number, cap: number, maxLine: number): number;
  stoppedAt(): number;
  lastTime(): number;
}

/** Rows per scan call: the seven Float64 columns of one call take 7 × 8 × 65 536 B = 3.7 MB. */
export const SCAN_CAP = 1 << 16;
const SRC = 256; // after POW10 (23 doubles)

let scanner: ScannerExports | null | undefined;

function instance(): ScannerExports | null {
  if (scanner !== undefined) return scanner;
  scanner = instantiateCoreWasm<ScannerExports>(ROW_SCANNER_WASM);
  if (scanner) new Float64Array(scanner.memory.buffer, 0, POW10.length).set(POW10);
  return scanner;
}

/** For tests: behave as an engine without WebAssembly (true), or load it again (false). */
export function disableRowScannerForTests(disabled: boolean): void {
  scanner = disabled ? null : undefined;
  loadedBytes = -1;
}

let loadedBytes = -1;
let colsAt = 0;

/** What one scan read: `rows` rows in `columns` (views, valid until the next scan), up to byte `next`. */
export interface ScannedRows {
  rows: number;
  columns: Float64Array[];
  next: number;
  lastT: number;
}

/**
 * Copies `chunk` into the scanner (once per chunk; later scans read it there). False when
 * WebAssembly is not available: the caller then reads the lines itself.
 */
export function loadChunk(chunk: Uint8Array): boolean {
  const s = instance();
  if (!s) return false;
  colsAt = Math.ceil((SRC + chunk.length) / 8) * 8;
  const need = colsAt + 7 * SCAN_CAP * 8;
  if (need >= 2 ** 31) return false; // i32 offsets
  const have = s.memory.buffer.byteLength;
  if (need > have) s.memory.grow(Math.ceil((need - have) / 65536));
  new Uint8Array(s.memory.buffer, SRC, chunk.length).set(chunk);
  loadedBytes = chunk.length;
  return true;
}

/**
 * The plain rows of the loaded chunk from byte `start` (a line start), at most 65 536 at a time:
 * call again from `next` while `rows` is 65 536. `lastT` is the time of the row before (each
 * row's time must be greater); `hasStep`: the header has the step column; `maxLine`: the longest
 * line the parser accepts.
 */
export function scanRows(start: number, hasStep: boolean, lastT: number, maxLine: number): ScannedRows {
  const s = instance();
  if (!s || loadedBytes < 0) throw new Error('scanRows: no chunk loaded');
  const rows = s.scanRows(SRC, start, loadedBytes, hasStep ? 1 : 0, lastT, colsAt, SCAN_CAP, maxLine);
  const buffer = s.memory.buffer;
  const columns = Array.from({ length: 7 }, (_, c) => new Float64Array(buffer, colsAt + c * SCAN_CAP * 8, rows));
  return { rows, columns, next: s.stoppedAt(), lastT: rows ? s.lastTime() : lastT };
}
