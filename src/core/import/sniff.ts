import { splitQuoted, sniffSeparator } from './delimited.ts';
import type { ImportFormat } from './assemble.ts';
import type { CoreText } from '../text.ts';
import { IMPORT_TEXTS as T } from './texts.ts';
import { printable } from '../printable.ts';
import { strFromU8 } from 'fflate';

export type { ImportFormat } from './assemble.ts';

/** What the importer accepts, in English (the CoreText is `T('expectedFormats')`). */
export const EXPECTED_FORMATS = T('expectedFormats').text;

export type SniffResult =
  | { format: ImportFormat; unknown?: undefined }
  | { format: 'unknown'; text: CoreText };

/**
 * What kind of file this is, from its name and first bytes (≥ a few hundred are enough).
 * For a ZIP the first entry's name decides when it can (`meta/…` → phyphox, `Metadata.csv` →
 * Sensor Logger), else the archive name (phyphox: `<experiment> yyyy-MM-dd HH-mm-ss.zip`); the
 * importer reads every entry anyway and the contents have the final word.
 */
export function detectFormat(fileName: string, headBytes: Uint8Array): SniffResult {
  const h = headBytes;
  if (h.length >= 4 && h[0] === 0x50 && h[1] === 0x4b && (h[2] === 3 || h[2] === 5) && (h[3] === 4 || h[3] === 6)) {
    return { format: zipFlavour(fileName, h) };
  }
  if (h.length === 0) return { format: 'unknown', text: T('fileEmptyExpected', { expected: T('expectedFormats') }) };
  const text = utf8(h.subarray(0, 4096)).replace(/^\uFEFF|^\xEF\xBB\xBF/, '');
  const lines = text.split(/\r?\n/);
  const first = lines.find((l) => l.trim() !== '' && !l.startsWith('#'));
  if (/^#\s*format:\s*inertial-lab-csv/m.test(text) || (first !== undefined && /^"?time_s"?\s*,/.test(first))) {
    return { format: 'inertial-lab-csv' };
  }
  if (first !== undefined) {
    const cells = splitQuoted(first, sniffSeparator(first)).map((c) => c.toLowerCase());
    if (cells.some((c) => /^time\s*\(s\)$/.test(c))) return { format: 'phyphox-csv' };
    if (cells.includes('seconds_elapsed')) {
      return { format: 'unknown', text: T('sensorLoggerSingleCsv') };
    }
  }
  const shown = printable(first ?? '');
  const expected = T('expectedFormats');
  return { format: 'unknown', text: shown ? T('unrecognisedFirstLine', { line: shown, expected }) : T('unrecognised', { expected }) };
}

function zipFlavour(fileName: string, h: Uint8Array): ImportFormat {
  if (h.length >= 30 && h[2] === 3) {
    const nameLen = h[26] | (h[27] << 8);
    const entry = latin1(h.subarray(30, Math.min(h.length, 30 + nameLen)));
    if (/^([^/]*\/)?meta\//i.test(entry)) return 'phyphox-zip';
    if (/(^|\/)metadata\.csv$/i.test(entry)) return 'sensor-logger-zip';
    if (/(^|\/)(totalacceleration|accelerometeruncalibrated|gyroscopeuncalibrated|gravity|orientation)\.csv$/i.test(entry)) {
      return 'sensor-logger-zip';
    }
  }
  return / \d{4}-\d{2}-\d{2} \d{2}-\d{2}-\d{2}\.zip$/i.test(fileName) ? 'phyphox-zip' : 'sensor-logger-zip';
}

/** UTF-8 (the exports' encoding) when it decodes, else Latin-1 (one character per byte). */
function utf8(b: Uint8Array): string {
  try {
    return strFromU8(b);
  } catch {
    return latin1(b);
  }
}

function latin1(b: Uint8Array): string {
  let s = '';
  for (let i = 0; i < b.length; i++) s += String.fromCharCode(b[i]);
  return s;
}
