import { claimSimulatorKeys } from './claimed-keys.ts';
import { SessionCsvParser, type ChannelPrecision } from '../csv/session-csv-parse.ts';
import { DataError, isDataError } from '../errors.ts';
import type { Recording } from '../recording/recording.ts';
import type { ImportFormat } from './assemble.ts';
import { EntryParser, type ParsedEntry } from './entry.ts';
import { assemblePhyphox } from './phyphox.ts';
import { assembleSensorLogger } from './sensor-logger.ts';
import { detectFormat } from './sniff.ts';
import { IMPORT_TEXTS as T } from './texts.ts';
import { folderEntryPath, folderNameOf } from './folder-paths.ts';

export { folderEntryPath, folderNameOf };
import { inArchive, ZipReader } from './zip-reader.ts';

export { describeImport, type ImportDescription } from './describe.ts';
export { detectFormat, EXPECTED_FORMATS } from './sniff.ts';
export type { ImportFormat } from './assemble.ts';

export interface ImportOptions {
  /** Size of the whole file in bytes, when known (for progress). */
  totalBytes?: number;
  /** Called after each chunk: bytes consumed so far and the total (undefined when unknown). */
  onProgress?: (consumedBytes: number, totalBytes: number | undefined) => void;
  /**
   * The app CSV's six channels as parsed: 'float32' (the app's worker: what storage keeps, half the
   * memory; issue 18) or 'float64' (default, the CLI). The other formats return Float64 channels.
   */
  channels?: ChannelPrecision;
}

/** A streaming import of one file: feed its bytes in chunks of any size, then `finish`. */
export interface Importer {
  push(bytes: Uint8Array): void;
  /** The Recording; throws DataError (nothing returned) on any problem. */
  finish(): Recording;
  readonly consumedBytes: number;
  /** Known once enough bytes have arrived to sniff (the first chunk, usually). */
  readonly format: ImportFormat | undefined;
}

interface Sink {
  push(bytes: Uint8Array): void;
  finish(): Recording;
}

const SNIFF_BYTES = 512;

/** One file of a folder import: bytes in chunks, then `finish` (or nothing, for a skipped file). */
export interface FolderEntrySink {
  push(bytes: Uint8Array): void;
  finish(): void;
}

/** A folder import: `entry(path)` per file (any order), then `finish`. */
export interface FolderImporter {
  /**
   * A sink for the file at `path` (relative to the folder, `/`-separated, e.g. `meta/time.csv`),
   * or null when the file is not read (not a CSV, a hidden or macOS metadata file): the caller
   * then need not read its bytes.
   */
  entry(path: string): FolderEntrySink | null;
  /** The Recording; throws DataError naming the folder (and file, line, field) on any problem. */
  finish(): Recording;
}

/** Files past this many in one folder mean it is not an export folder (the CLI stops walking). */
export const MAX_FOLDER_FILES = 500;

/**
 * An unzipped export: the same CSV files that would be inside the phyphox or Sensor Logger ZIP,
 * read by the same entry parser and assembled by the same rules as the ZIP (`assembleEntries`);
 * the folder takes the archive's place in names (`MyExport/Gyroscope.csv`, line, field). The
 * CLI feeds a directory, the browser the files of a folder picker (`webkitRelativePath`, see
 * `folderEntryPath`) or several files chosen at once.
 */
export function createFolderImporter(folderName: string): FolderImporter {
  const parsers: EntryParser[] = [];
  const skipped: string[] = [];
  let failed: unknown = null;
  const guard = <R>(fn: () => R): R => {
    if (failed) throw failed;
    try {
      return fn();
    } catch (e) {
      failed = isDataError(e) ? (e.file === folderName ? e : inArchive(e as DataError, folderName)) : new DataError({ file: folderName, text: T('cannotRead', { why: e instanceof Error ? e.message : String(e) }) });
      throw failed;
    }
  };
  return {
    entry(path) {
      return guard(() => {
        if (parsers.length + skipped.length >= MAX_FOLDER_FILES) {
          throw new DataError({ file: folderName, text: T('folderTooMany', { max: MAX_FOLDER_FILES }) });
        }
        const name = path.replace(/\\/g, '/').replace(/^\/+/, '');
        if (!/\.csv$/i.test(name) || /(^|\/)(__MACOSX\/|\._|\.)/.test(name)) {
          skipped.push(name);
          return null;
        }
        const parser = new EntryParser(name);
        parsers.push(parser);
        return {
          push: (bytes) => guard(() => parser.push(bytes, false)),
          finish: () => guard(() => void parser.finish()),
        };
      });
    },
    finish() {
      return guard(() => {
        const expected = T('folderExpected');
        if (parsers.length === 0) {
          if (skipped.length === 0) throw new DataError({ file: folderName, text: T('folderEmpty', { expected }) });
          throw new DataError({ file: folderName, text: T('folderNoCsv', { names: listNames(skipped), expected }) });
        }
        const entries = parsers.map((p) => p.result);
        const rec = assembleEntries(entries, folderName, 'folder');
        if (rec) return claimSimulatorKeys(rec); // a file's truth is only its claim (claimed-keys.ts)
        throw new DataError({ file: folderName, text: T('folderNeither', { names: listNames(entries.map((e) => e.name)), expected }) });
      });
    },
  };
}

const listNames = (names: string[]) => (names.length > 8 ? [...names.slice(0, 8), '…'] : names).join(', ');

/**
 * One entry point for the CLI and the browser worker: phyphox ZIP/CSV, Sensor Logger ZIP and
 * the app's own CSV. All-or-nothing: any problem throws a DataError naming the file (`x.zip/
 * entry.csv`), line and field, after which the importer stays failed; nothing is returned.
 */
export function createImporter(fileName: string, opts: ImportOptions = {}): Importer {
  let head: Uint8Array[] = [];
  let headLen = 0;
  let sink: Sink | null = null;
  let format: ImportFormat | undefined;
  let consumed = 0;
  let failed: unknown = null;
  const guard = <T>(fn: () => T): T => {
    if (failed) throw failed;
    try {
      return fn();
    } catch (e) {
      failed = isDataError(e) ? e : new DataError({ file: fileName, text: T('cannotRead', { why: e instanceof Error ? e.message : String(e) }) });
      throw failed;
    }
  };
  const start = () => {
    const bytes = concat(head, headLen);
    head = [];
    const sniffed = detectFormat(fileName, bytes);
    if (sniffed.format === 'unknown') throw new DataError({ file: fileName, text: sniffed.text });
    format = sniffed.format;
    sink = createSink(format, fileName, opts);
    sink.push(bytes);
  };
  return {
    get consumedBytes() {
      return consumed;
    },
    get format() {
      return format;
    },
    push(bytes) {
      guard(() => {
        consumed += bytes.length;
        if (sink) sink.push(bytes);
        else {
          head.push(bytes.slice()); // the caller may reuse its buffer
          headLen += bytes.length;
          if (headLen >= SNIFF_BYTES) start();
        }
        opts.onProgress?.(consumed, opts.totalBytes);
      });
    },
    finish() {
      return guard(() => {
        if (!sink) start();
        return claimSimulatorKeys(sink!.finish()); // a file's truth is only its claim (claimed-keys.ts)
      });
    },
  };
}

/** Import a whole file held in memory (tests, small files). */
export function importBytes(fileName: string, bytes: Uint8Array, chunkBytes = 1 << 16): Recording {
  const imp = createImporter(fileName, { totalBytes: bytes.length });
  for (let i = 0; i < bytes.length; i += chunkBytes) imp.push(bytes.subarray(i, i + chunkBytes));
  return imp.finish();
}

function createSink(format: ImportFormat, fileName: string, opts: ImportOptions): Sink {
  if (format === 'inertial-lab-csv') return sessionCsvSink(fileName, opts);
  if (format === 'phyphox-csv') {
    const p = new EntryParser(fileName);
    return {
      push: (b) => p.push(b),
      finish: () => {
        const entry = p.finish();
        return noteDroppedLines(assemblePhyphox([entry], fileName, false), [entry], fileName, false);
      },
    };
  }
  const zip = new ZipReader(fileName);
  return { push: (b) => zip.push(b), finish: () => assembleZip(zip.finish().entries, fileName) };
}

function sessionCsvSink(fileName: string, opts: ImportOptions): Sink {
  const parser = new SessionCsvParser(fileName, { channels: opts.channels });
  // columns sized from the first piece's bytes per row: doubling to 2^22 rows held the old and
  // the new columns at once (8 h at 100 Hz: +350 MB at the last doubling; issue 18)
  if (opts.totalBytes) parser.expectBytes(opts.totalBytes);
  return { push: (b) => parser.pushBytes(b), finish: () => parser.finish() };
}

/** The contents decide: Sensor Logger (Metadata.csv / `seconds_elapsed` files) or phyphox. */
function assembleZip(entries: ParsedEntry[], fileName: string): Recording {
  const rec = assembleEntries(entries, fileName, 'zip');
  if (rec) return rec;
  const names = entries.map((e) => e.name).slice(0, 8).join(', ');
  throw new DataError({ file: fileName, text: T('zipNeither', { names: names || T('none'), expected: T('expectedFormats') }) });
}

/**
 * The CSV entries of one export (a ZIP's or a folder's) → the Recording, or undefined when they
 * are neither a Sensor Logger nor a phyphox export. Problems name `container/entry.csv`.
 */
export function assembleEntries(entries: ParsedEntry[], container: string, kind: 'zip' | 'folder'): Recording | undefined {
  const isSensorLogger = entries.some(
    (e) => e.kind === 'sensor-logger' || /(^|\/)metadata\.csv$/i.test(e.name),
  );
  let rec: Recording | undefined;
  try {
    if (isSensorLogger) rec = assembleSensorLogger(entries, container);
    else if (entries.some((e) => e.kind === 'phyphox' || /(^|\/)meta\//i.test(e.name))) {
      rec = assemblePhyphox(entries, container, true);
    }
  } catch (e) {
    throw isDataError(e) && !e.file?.startsWith(container) ? inArchive(e as DataError, container) : e;
  }
  if (!rec) return undefined;
  if (kind === 'folder') {
    const extra = rec.meta.extra!;
    // same rules as the ZIP; the provenance says where the files came from
    extra.import_format = isSensorLogger ? 'sensor-logger-folder' : 'phyphox-folder';
  }
  return noteDroppedLines(rec, entries, container, true);
}

/**
 * Files whose last line was cut off (entry.ts dropped it): a warning per file in meta.extra,
 * English like the other warnings (describeImport reads them back into their code).
 */
function noteDroppedLines(rec: Recording, entries: ParsedEntry[], container: string, inContainer: boolean): Recording {
  const extra = (rec.meta.extra ??= {});
  let n = 0;
  for (const e of entries) {
    if (!e.droppedLastLine) continue;
    const file = inContainer ? `${container}/${e.name}` : container;
    const key = n === 0 ? 'warning_truncated_last_line' : `warning_truncated_last_line_${n + 1}`;
    extra[key] = T('warnTruncatedLastLine', { file, line: e.droppedLastLine.line }).text;
    n++;
  }
  return rec;
}

function concat(parts: Uint8Array[], total: number): Uint8Array {
  if (parts.length === 1) return parts[0];
  const out = new Uint8Array(total);
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}
