import { createFolderImporter, createImporter, describeImport, folderEntryPath, type ImportDescription, type Importer } from '../core/import/import.ts';
import { withEntryPaths, type ImportRequest } from './import-request.ts';

export { withEntryPaths, type ImportRequest };
import type { Recording } from '../core/recording/recording.ts';
import { summarizeRecording, type RecordingSummary } from '../core/recording/summary.ts';

/** A file read and described, not stored (the user's "Save" stores it). */
export interface ParsedImport {
  rec: Recording;
  description: ImportDescription;
  summary: RecordingSummary;
}

const SLICE_BYTES = 1 << 20;

/**
 * Import step 1: read the file(s) in 1 MiB slices through core's importers, with progress in
 * [0, 0.95], then describe and summarise the recording. `between` is awaited after each slice
 * (the in-thread path checks for a cancel there). Runs in import-job.ts, a worker of its own.
 */
export async function readImport(req: ImportRequest, onProgress: (fraction: number) => void, between: () => Promise<void>): Promise<ParsedImport> {
  const rec = req.folder === undefined ? await readFile(req.files[0], onProgress, between) : await readFolder(withEntryPaths(req), req.folder, onProgress, between);
  narrowChannels(rec);
  // described from the Float32 values that will be stored: the import screen, the stored
  // session's screen, its report and its export then say the same run to the digit
  return { rec, description: describeImport(rec), summary: summarizeRecording(rec) };
}

/**
 * The six channels as Float32: storage keeps Float32 (chunks.ts packChunk rounds the same way),
 * and the parsed file waits for Save in the worker's memory, 8 h at 100 Hz 161 → 92 MB (issue
 * 18). The app CSV is parsed straight into Float32 (nothing to do here); phyphox and Sensor
 * Logger merge into doubles, narrowed one column at a time, so each double column can go before
 * the next is narrowed.
 */
function narrowChannels(rec: Recording): void {
  const f32 = (c: Recording['accMps2'][number]) => (c instanceof Float32Array ? c : Float32Array.from(c));
  for (let k = 0; k < 3; k++) rec.accMps2[k] = f32(rec.accMps2[k]);
  for (let k = 0; k < 3; k++) rec.gyroDps[k] = f32(rec.gyroDps[k]);
}

async function readFolder(req: ImportRequest, name: string, onProgress: (f: number) => void, between: () => Promise<void>): Promise<Recording> {
  const { files, paths } = req;
  const importer = createFolderImporter(name);
  const total = files.reduce((n, f) => n + f.size, 0) || 1;
  let done = 0;
  for (const [i, file] of files.entries()) {
    const sink = importer.entry(paths?.[i] ?? folderEntryPath(file.webkitRelativePath, file.name));
    if (sink) {
      for (let at = 0; at < file.size; at += SLICE_BYTES) {
        sink.push(new Uint8Array(await file.slice(at, at + SLICE_BYTES).arrayBuffer()));
        onProgress((0.95 * (done + Math.min(file.size, at + SLICE_BYTES))) / total);
        await between();
      }
      sink.finish();
    }
    done += file.size;
  }
  return importer.finish();
}

async function readFile(file: File, onProgress: (f: number) => void, between: () => Promise<void>): Promise<Recording> {
  const importer = createImporter(file.name, { totalBytes: file.size, channels: 'float32' });
  for (let at = 0; at < file.size; at += SLICE_BYTES) {
    // after the first slice the format is known; the app's CSV parser copies what it keeps
    const reader = at > 0 && importer.format === 'inertial-lab-csv' ? byobReader(file.slice(at)) : null;
    if (reader) {
      await readReusing(reader, importer, at, file.size, onProgress, between);
      break;
    }
    importer.push(new Uint8Array(await file.slice(at, at + SLICE_BYTES).arrayBuffer()));
    onProgress((0.95 * Math.min(file.size, at + SLICE_BYTES)) / file.size);
    await between();
  }
  return importer.finish();
}

function byobReader(blob: Blob): ReadableStreamBYOBReader | null {
  try {
    return blob.stream().getReader({ mode: 'byob' });
  } catch {
    return null; // not a byte stream here: slices as before
  }
}

/**
 * The rest of the file read into one 1 MiB buffer, reused for every read (a BYOB reader hands
 * the same memory back): an 8-h CSV was 366 one-use 1 MiB slices for the collector (issue 18).
 * Progress and `between` once per MiB, as with slices.
 */
async function readReusing(reader: ReadableStreamBYOBReader, importer: Importer, at: number, size: number, onProgress: (f: number) => void, between: () => Promise<void>): Promise<void> {
  let buf = new ArrayBuffer(SLICE_BYTES);
  let sinceYield = 0;
  try {
    for (;;) {
      const { value, done } = await reader.read(new Uint8Array(buf));
      if (!value) break;
      buf = value.buffer; // the same memory, moved to a new ArrayBuffer object by the read
      if (value.length) importer.push(value);
      if (done) break;
      at += value.length;
      sinceYield += value.length;
      if (sinceYield >= SLICE_BYTES) {
        sinceYield = 0;
        onProgress((0.95 * at) / size);
        await between();
      }
    }
  } finally {
    reader.releaseLock();
  }
}

/** The buffers of a recording's columns, each once (for postMessage's transfer list). */
export function recordingBuffers(rec: Recording): ArrayBuffer[] {
  const cols = [rec.timeS, ...rec.accMps2, ...rec.gyroDps];
  if (rec.native) cols.push(rec.native.acc.timeS, ...rec.native.acc.values, rec.native.gyro.timeS, ...rec.native.gyro.values);
  const out = new Set<ArrayBuffer>();
  for (const c of cols) if (c.buffer instanceof ArrayBuffer) out.add(c.buffer);
  return [...out];
}
