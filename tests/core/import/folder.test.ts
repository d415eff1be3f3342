import { strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { createFolderImporter, describeImport, folderEntryPath, folderNameOf, importBytes } from '../../../src/core/import/import.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';
import { phyphoxExport, sensorLoggerExport, zip } from './fixtures.ts';
import { problemOf } from '../problem-of.ts';

/** Feed files to a folder import in small chunks, as the CLI and the worker do. */
function importFolder(name: string, files: Record<string, string | Uint8Array>, chunk = 333): Recording {
  const imp = createFolderImporter(name);
  for (const [path, content] of Object.entries(files)) {
    const sink = imp.entry(path);
    if (!sink) continue;
    const bytes = typeof content === 'string' ? strToU8(content) : content;
    for (let i = 0; i < bytes.length; i += chunk) sink.push(bytes.subarray(i, i + chunk));
    sink.finish();
  }
  return imp.finish();
}


const same = (a: Recording, b: Recording) => {
  expect(Array.from(a.timeS)).toEqual(Array.from(b.timeS));
  for (let k = 0; k < 3; k++) {
    expect(Array.from(a.accMps2[k])).toEqual(Array.from(b.accMps2[k]));
    expect(Array.from(a.gyroDps[k])).toEqual(Array.from(b.gyroDps[k]));
  }
  expect(a.gaps).toEqual(b.gaps);
};

describe('an unzipped export (folder) reads exactly like its ZIP', () => {
  it('phyphox (with meta/time.csv, a pause and meta/device.csv)', () => {
    const { files } = phyphoxExport({ durationS: 3, pause: { atS: 1, lostS: 0.5 }, platform: 'ios' });
    const fromZip = importBytes('Simple experiment 2024-03-01 10-20-30.zip', zip(files));
    const fromFolder = importFolder('Simple experiment 2024-03-01 10-20-30', files);
    same(fromFolder, fromZip);
    expect(fromFolder.meta.extra!.import_format).toBe('phyphox-folder');
    expect(fromFolder.meta.extra!.pauses).toBe('1');
    expect(fromFolder.meta.device).toBe(fromZip.meta.device);
    expect(describeImport(fromFolder).format).toBe('phyphox-folder');
  });

  it('Sensor Logger, whatever order the files come in', () => {
    const { files } = sensorLoggerExport({ durationS: 2, platform: 'android' });
    const fromZip = importBytes('sl.zip', zip(files));
    const reversed = Object.fromEntries(Object.entries(files).reverse());
    const fromFolder = importFolder('2024-01-01_10-00-00', reversed);
    same(fromFolder, fromZip);
    expect(fromFolder.meta.extra!.import_format).toBe('sensor-logger-folder');
    expect(fromFolder.meta.extra!.start_epoch_ns).toBe(fromZip.meta.extra!.start_epoch_ns);
  });

  it('skips hidden and macOS metadata files and non-CSV files', () => {
    const { files } = phyphoxExport({ durationS: 1 });
    const rec = importFolder('export', { ...files, '.DS_Store': 'x', '._Accelerometer.csv': 'junk', '__MACOSX/Gyroscope.csv': 'junk', 'notes.txt': 'x' });
    expect(rec.timeS.length).toBe(100);
  });
});

describe('a folder that is not an export', () => {
  it('empty, no CSV, or CSVs of neither app: one DataError naming the folder and what was expected', () => {
    const empty = problemOf(() => importFolder('Empty', {}));
    expect(empty.file).toBe('Empty');
    expect(empty.message).toMatch(/^the folder is empty; the CSV files of an unzipped export: phyphox \(e\.g\. Accelerometer\.csv/);
    const noCsv = problemOf(() => importFolder('Pics', { 'a.png': 'x', 'b.txt': 'y' }));
    expect(noCsv.message).toMatch(/no CSV files \(found: a\.png, b\.txt\)/);
    const neither = problemOf(() => importFolder('Stuff', { 'prices.csv': 'item,price\nbread,2\n' }));
    expect(neither.file).toBe('Stuff');
    expect(neither.message).toMatch(/neither a phyphox nor a Sensor Logger export \(CSV files: prices\.csv\)/);
  });

  it('a problem inside names the folder, the file, the line and the field', () => {
    const { files } = phyphoxExport({ durationS: 1 });
    const lines = files['Accelerometer.csv'].split('\n');
    lines[5] = lines[5].replace(/^([^,]+),([^,]+)/, '$1,abc');
    const e = problemOf(() => importFolder('MyExport', { ...files, 'Accelerometer.csv': lines.join('\n') }));
    expect(e.file).toBe('MyExport/Accelerometer.csv');
    expect(e.line).toBe(6);
    expect(e.field).toBe('Acceleration x (m/s^2)');
  });
});

describe('browser folder picker paths', () => {
  it('webkitRelativePath without the picked folder gives the ZIP entry names', () => {
    expect(folderEntryPath('MyExport/meta/time.csv', 'time.csv')).toBe('meta/time.csv');
    expect(folderEntryPath('MyExport/Gyroscope.csv', 'Gyroscope.csv')).toBe('Gyroscope.csv');
    expect(folderEntryPath('', 'Gyroscope.csv')).toBe('Gyroscope.csv'); // several files chosen at once
    expect(folderNameOf('MyExport/meta/time.csv')).toBe('MyExport');
    expect(folderNameOf('')).toBeUndefined();
  });
});
