import { strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { axisOf, mapColumns, unitOf } from '../../../src/core/import/columns.ts';
import { DelimitedReader, numberCell, sniffSeparator, splitQuoted } from '../../../src/core/import/delimited.ts';
import { mergeOntoAccTimes } from '../../../src/core/import/merge.ts';
import { readTimeTable, shiftForPauses } from '../../../src/core/import/phyphox.ts';
import { detectFormat, EXPECTED_FORMATS } from '../../../src/core/import/sniff.ts';
import { phyphoxZip, sensorLoggerZip, zip } from './fixtures.ts';

const f64 = (a: number[]) => Float64Array.from(a);

describe('numberCell', () => {
  it('reads Android scientific, decimal comma, and treats empty / NaN as missing', () => {
    expect(numberCell('1.751839330E-1', false)).toBe(0.175183933);
    expect(numberCell('1,751839330E-1', true)).toBe(0.175183933);
    expect(numberCell('-2.5e+3', false)).toBe(-2500);
    expect(numberCell('"3.5"', false)).toBe(3.5);
    expect(numberCell('', false)).toBeNaN();
    expect(numberCell('  ', false)).toBeNaN();
    expect(numberCell('NaN', false)).toBeNaN();
    expect(numberCell('abc', false)).toBeNull();
    expect(numberCell('Infinity', false)).toBeNull();
    expect(numberCell('1,5', false)).toBeNull(); // a comma is not a decimal mark in a comma-separated file
  });
});

describe('separator and quotes', () => {
  it('sniffs tab, semicolon and comma from the header', () => {
    expect(sniffSeparator('"Time (s)"\t"X (m/s^2)"')).toBe('\t');
    expect(sniffSeparator('"Time (s)";"X (m/s^2)"')).toBe(';');
    expect(sniffSeparator('"Time (s)","X (m/s^2)"')).toBe(',');
    expect(sniffSeparator('"a;b","c"')).toBe(','); // inside quotes does not count
    expect(splitQuoted('"deviceModel","iPhone14,2"', ',')).toEqual(['deviceModel', 'iPhone14,2']);
    expect(splitQuoted('"a ""q"" b";x', ';')).toEqual(['a "q" b', 'x']);
  });

  it('decodes UTF-8 split across chunks and lines across pushes, BOM and CRLF', () => {
    const rows: string[][] = [];
    let header: string[] = [];
    const r = new DelimitedReader({ header: (c) => (header = c), row: (c) => rows.push(c) });
    const bytes = strToU8('\uFEFF"Time (s)";"B (µT)"\r\n1;2\r\n\r\n3;4');
    for (let i = 0; i < bytes.length; i++) r.push(bytes.subarray(i, i + 1));
    r.push(new Uint8Array(0), true);
    expect(header).toEqual(['Time (s)', 'B (µT)']);
    expect(rows).toEqual([['1', '2'], ['3', '4']]);
  });
});

describe('columns by axis letter + unit', () => {
  it('Android, iOS and gyro headers', () => {
    expect(unitOf('Acceleration x (m/s^2)')).toBe('m/s^2');
    expect(unitOf('X (m/s²)')).toBe('m/s^2');
    expect(axisOf('Acceleration x (m/s^2)')).toBe('x');
    expect(axisOf('Z (rad/s)')).toBe('z');
    expect(axisOf('Absolute acceleration (m/s^2)')).toBeUndefined();
    const a = mapColumns(['Time (s)', 'Acceleration z (m/s^2)', 'Acceleration x (m/s^2)', 'Acceleration y (m/s^2)', 'Absolute acceleration (m/s^2)'], 'Accelerometer.csv')!;
    expect(a.timeIndex).toBe(0);
    expect(a.groups).toHaveLength(1);
    expect(a.groups[0].kind).toBe('acc');
    expect(a.groups[0].index).toEqual([2, 3, 1]);
    const g = mapColumns(['Time (s)', 'X (rad/s)', 'Y (rad/s)', 'Z (rad/s)'], 'Gyroscope.csv')!;
    expect(g.groups[0].kind).toBe('gyro');
    expect(g.iosStyle).toBe(true);
  });

  it('spots gravity-free acceleration by header or by file name', () => {
    expect(mapColumns(['Time (s)', 'Linear Acceleration x (m/s^2)', 'Linear Acceleration y (m/s^2)', 'Linear Acceleration z (m/s^2)'], 'Raw Data.csv')!.groups[0].kind).toBe('linacc');
    expect(mapColumns(['Time (s)', 'X (m/s^2)', 'Y (m/s^2)', 'Z (m/s^2)'], 'Linear Accelerometer.csv')!.groups[0].kind).toBe('linacc');
    expect(mapColumns(['t', 'X (m/s^2)'], 'a.csv')).toBeUndefined();
  });
});

describe('mergeOntoAccTimes', () => {
  it('hand-worked: interpolation, no extrapolation, scales, gaps not bridged', () => {
    const acc = { time: f64([0, 1, 1.5, 2, 3, 7.5, 9, 10]), x: f64([1, 2, 3, 4, 5, 6, 7, 8]), y: f64(Array(8).fill(0)), z: f64(Array(8).fill(-1)) };
    const gyro = { time: f64([0.5, 1.5, 2.5, 3.5, 7, 8, 9]), x: f64([0, 10, 20, 30, 40, 50, 60]), y: f64(Array(7).fill(1)), z: f64(Array(7).fill(2)) };
    const m = mergeOntoAccTimes(acc, gyro, { accScale: -2, gyroScale: 10 });
    // median gyro dt = 1 s → bridge ≤ max(0.25 s, 3 dt) = 3 s; t = 0 and t = 10 lie outside the gyro span [0.5, 9]
    expect(Array.from(m.time)).toEqual([1, 1.5, 2, 3, 7.5, 9]);
    expect(Array.from(m.gyro[0])).toEqual([50, 100, 150, 250, 450, 600]);
    expect(Array.from(m.acc[0])).toEqual([-4, -6, -8, -10, -12, -14]);
    expect(Array.from(m.acc[2])).toEqual([2, 2, 2, 2, 2, 2]);
    expect([m.droppedBefore, m.droppedAfter, m.droppedInGyroGaps]).toEqual([1, 1, 0]);
    const withGap = mergeOntoAccTimes({ ...acc, time: f64([0, 1, 1.5, 2, 3, 5, 9, 10]) }, gyro, { accScale: 1, gyroScale: 1 });
    expect(withGap.droppedInGyroGaps).toBe(1); // t = 5 lies in the 3.5 → 7 gyro gap
  });

  it('edge cases: empty and one-sample gyro', () => {
    const acc = { time: f64([0, 1]), x: f64([1, 2]), y: f64([0, 0]), z: f64([0, 0]) };
    expect(mergeOntoAccTimes(acc, { time: f64([]), x: f64([]), y: f64([]), z: f64([]) }, { accScale: 1, gyroScale: 1 }).time.length).toBe(0);
    const one = mergeOntoAccTimes(acc, { time: f64([1]), x: f64([5]), y: f64([0]), z: f64([0]) }, { accScale: 1, gyroScale: 1 });
    expect(Array.from(one.gyro[0])).toEqual([5]);
  });
});

describe('phyphox pauses', () => {
  it('lost wall time = system-time span − experiment-time span; later samples shift', () => {
    const rows = [['event', 'experiment time', 'system time'], ['START', '0', '1000'], ['PAUSE', '2', '1002'], ['START', '2', '1010'], ['PAUSE', '5', '1013']];
    const { pauses, startEpochMs } = readTimeTable(rows, false);
    expect(startEpochMs).toBe(1_000_000);
    expect(pauses).toHaveLength(1);
    expect([pauses[0].startS, pauses[0].endS, pauses[0].lostS]).toEqual([2, 10, 8]);
    expect(Array.from(shiftForPauses(f64([1, 2, 2.5, 4]), pauses))).toEqual([1, 2, 10.5, 12]);
  });
});

describe('detectFormat', () => {
  it('recognises each kind and names what was expected otherwise', () => {
    expect(detectFormat('Simple experiment 2024-03-01 10-20-30.zip', phyphoxZip({ durationS: 1 })).format).toBe('phyphox-zip');
    expect(detectFormat('x.zip', zip({ 'meta/device.csv': 'a' })).format).toBe('phyphox-zip');
    expect(detectFormat('export.zip', sensorLoggerZip({ durationS: 1 })).format).toBe('sensor-logger-zip');
    expect(detectFormat('a.csv', strToU8('"Time (s)";"X (m/s^2)"\n')).format).toBe('phyphox-csv');
    expect(detectFormat('a.csv', strToU8('# format: inertial-lab-csv/1\ntime_s,acc_x_mps2')).format).toBe('inertial-lab-csv');
    expect(detectFormat('a.csv', strToU8('time_s,acc_x_mps2,acc_y_mps2')).format).toBe('inertial-lab-csv');
    const sl = detectFormat('Accelerometer.csv', strToU8('time,seconds_elapsed,z,y,x\n'));
    expect(sl.format === 'unknown' && sl.text.code).toBe('import.sensorLoggerSingleCsv');
    expect(sl.format === 'unknown' && sl.text.text).toMatch(/whole ZIP/);
    const u = detectFormat('notes.txt', strToU8('hello world\n'));
    expect(u.format === 'unknown' && u.text.code).toBe('import.unrecognisedFirstLine');
    expect(u.format === 'unknown' && u.text.text).toBe(`unrecognised file (first line "hello world"); ${EXPECTED_FORMATS}`);
    expect(detectFormat('e.csv', new Uint8Array(0)).format).toBe('unknown');
  });
});
