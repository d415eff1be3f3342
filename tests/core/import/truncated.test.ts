import { strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { parseSessionCsv } from '../../../src/core/csv/session-csv-parse.ts';
import { sessionCsvText } from '../../../src/core/csv/session-csv-format.ts';
import { CSV_TEXTS } from '../../../src/core/csv/texts.ts';
import { DataError } from '../../../src/core/errors.ts';
import { createFolderImporter, describeImport, importBytes } from '../../../src/core/import/import.ts';
import { IMPORT_TEXTS } from '../../../src/core/import/texts.ts';
import { phyphoxExport, sampleSeries, sensorLoggerExport, TRUTH_ACC, zip } from './fixtures.ts';
import { problemOf } from '../problem-of.ts';


/** The text cut `chars` characters into its last row (no newline after it). */
function cutLastRow(text: string, chars: number): { text: string; lines: number } {
  const body = text.endsWith('\n') ? text.slice(0, -1) : text;
  const lastStart = body.lastIndexOf('\n') + 1;
  return { text: body.slice(0, lastStart + chars), lines: body.split('\n').length };
}

const NAME = 'Simple experiment 2024-03-01 10-20-30.zip';

describe('a phyphox / Sensor Logger CSV whose last line is cut off', () => {
  it('ZIP: the complete rows are imported and a warning names the file and the line', () => {
    const { files } = phyphoxExport({ durationS: 2 });
    const { text, lines } = cutLastRow(files['Accelerometer.csv'], 25); // inside the second number
    const rec = importBytes(NAME, zip({ ...files, 'Accelerometer.csv': text }));
    expect(rec.meta.extra!.acc_samples_source).toBe('199'); // 200 rows, the last one dropped
    expect(rec.meta.extra!.warning_truncated_last_line).toBe(
      `the last line of ${NAME}/Accelerometer.csv (line ${lines}) is incomplete, as when an export is cut off: it was dropped and the complete rows before it were kept`,
    );
    const w = describeImport(rec).warnings.find((x) => x.code === 'import.warnTruncatedLastLine')!;
    expect(w.params).toEqual({ file: `${NAME}/Accelerometer.csv`, line: String(lines) });
  });

  it('a bare phyphox CSV, cut just before the last field (too few fields)', () => {
    const acc = sampleSeries(0, 100, 1, () => TRUTH_ACC, 0.01, 3);
    const gyro = sampleSeries(0, 100, 1, () => [0, 0, 0], 0.001, 4);
    // one custom-experiment file with both sensors
    const header = '"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)","Acceleration z (m/s^2)","Gyroscope x (rad/s)","Gyroscope y (rad/s)","Gyroscope z (rad/s)"';
    const rows = acc.timeS.map((t, i) => [t, ...acc.xyz[i], ...gyro.xyz[i]].map((v) => v.toExponential(9)).join(','));
    const cut = [header, ...rows].join('\n');
    const text = cut.slice(0, cut.lastIndexOf(',')); // the last row lacks its last field
    const rec = importBytes('Raw Data.csv', strToU8(text));
    expect(rec.timeS.length).toBe(99);
    expect(rec.meta.extra!.warning_truncated_last_line).toMatch(/^the last line of Raw Data\.csv \(line 101\) is incomplete/);
  });

  it('Sensor Logger folder: a cut time cell (a time that goes back) is dropped too', () => {
    const { files } = sensorLoggerExport({ durationS: 1 });
    const { text, lines } = cutLastRow(files['GyroscopeUncalibrated.csv'], 12); // 12 of 19 digits of the epoch ns
    const imp = createFolderImporter('2024-01-01_10-00-00');
    for (const [k, v] of Object.entries({ ...files, 'GyroscopeUncalibrated.csv': text })) {
      const sink = imp.entry(k);
      sink?.push(strToU8(v));
      sink?.finish();
    }
    const rec = imp.finish();
    expect(rec.meta.extra!.gyro_samples_source).toBe('199');
    expect(rec.meta.extra!.warning_truncated_last_line).toContain(`2024-01-01_10-00-00/GyroscopeUncalibrated.csv (line ${lines})`);
  });

  it('a complete last line without a newline (phyphox iOS) is kept, with no warning', () => {
    const rec = importBytes(NAME, zip(phyphoxExport({ durationS: 1, platform: 'ios' }).files));
    expect(rec.meta.extra!.acc_samples_source).toBe('100');
    expect(rec.meta.extra!.warning_truncated_last_line).toBeUndefined();
  });

  it('only the LAST line may be incomplete: a bad row in the middle, or a bad last line ended by a newline, is an error with line and field', () => {
    const { files } = phyphoxExport({ durationS: 1 });
    const lines = files['Accelerometer.csv'].split('\n');
    const mid = [...lines];
    mid[50] = mid[50].slice(0, 20);
    const e = problemOf(() => importBytes(NAME, zip({ ...files, 'Accelerometer.csv': mid.join('\n') })));
    expect([e.file, e.line]).toEqual([`${NAME}/Accelerometer.csv`, 51]);
    expect(e.message).toMatch(/expected 5 fields like the header, found 2/);
    const terminated = cutLastRow(files['Accelerometer.csv'], 25).text + '\n';
    expect(() => importBytes(NAME, zip({ ...files, 'Accelerometer.csv': terminated }))).toThrow(DataError);
  });
});

describe('the app\'s session CSV whose last line is cut off', () => {
  const rec = {
    timeS: Float64Array.from({ length: 50 }, (_, i) => i / 10),
    accMps2: [new Float64Array(50), new Float64Array(50), new Float64Array(50).fill(9.8)] as [Float64Array, Float64Array, Float64Array],
    gyroDps: [new Float64Array(50), new Float64Array(50), new Float64Array(50)] as [Float64Array, Float64Array, Float64Array],
    steps: [],
    gaps: [],
    meta: { sourceFormat: 'inertial-lab-csv' as const },
  };
  const full = sessionCsvText(rec);

  it('keeps the complete rows and says what was dropped (same sentence as the importers, so it is translated)', () => {
    const { text, lines } = cutLastRow(full, 6);
    const back = parseSessionCsv(text, 'session.csv');
    expect(back.timeS.length).toBe(49);
    expect(back.meta.extra!.warning_truncated_last_line).toBe(
      `the last line of session.csv (line ${lines}) is incomplete, as when an export is cut off: it was dropped and the complete rows before it were kept`,
    );
    expect(CSV_TEXTS.en.truncatedLastLine).toBe(IMPORT_TEXTS.en.warnTruncatedLastLine);
    const w = describeImport(importBytes('session.csv', strToU8(text))).warnings;
    expect(w.map((x) => x.code)).toEqual(['import.warnTruncatedLastLine']);
  });

  it('a bad row in the middle stays an error naming the line and field', () => {
    const lines = full.split('\n');
    const at = lines.findIndex((l) => l.startsWith('time_s')) + 10;
    lines[at] = lines[at].replace(/,9\.8,/, ',x,');
    const e = problemOf(() => parseSessionCsv(lines.join('\n'), 'session.csv'));
    expect([e.line, e.field]).toEqual([at + 1, 'acc_z_mps2']);
  });

  it('a file with only a header and a cut first row is still "no data rows"', () => {
    const header = full.slice(0, full.indexOf('\n', full.indexOf('time_s')) + 1);
    expect(() => parseSessionCsv(header + '0,0,', 'session.csv')).toThrow(DataError);
  });
});
