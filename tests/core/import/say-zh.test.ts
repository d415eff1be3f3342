import { strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { describeImport, detectFormat, importBytes } from '../../../src/core/import/import.ts';
import { storedWarning } from '../../../src/core/import/describe.ts';
import { IMPORT_TEXTS } from '../../../src/core/import/texts.ts';
import { sayProblem, sayText } from '../../../src/ui/i18n/core-text.ts';
import { phyphoxExport, phyphoxZip, sensorLoggerZip, zip } from './fixtures.ts';
import { ENGLISH_RUN, inChinese, problemOf } from '../../ui/i18n/zh-helpers.ts';

const NAME = 'Simple experiment 2024-03-01 10-20-30.zip';

/** The Chinese sentence with the names it quotes from the data (file, column, ids) taken out. */
const withoutNames = (s: string, names: string[]) => names.reduce((acc, n) => acc.split(n).join(''), s);

describe('importer problems and notes in Chinese', () => {
  it('a bad cell names file, line and field, in Chinese', () => {
    const csv = '"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)","Acceleration z (m/s^2)"\n0,0,0,9.8\n0.01,0,abc,9.8\n';
    const p = problemOf(() => importBytes('Raw Data.csv', strToU8(csv)));
    expect(p.text?.code).toBe('import.notANumber');
    expect(p.line).toBe(3);
    expect(p.field).toBe('Acceleration y (m/s^2)');
    const zh = inChinese(() => sayProblem(p));
    expect(zh).toBe('Raw Data.csv，第 3 行，字段 Acceleration y (m/s^2)：“abc” 不是数字');
    expect(sayProblem(p)).toBe('Raw Data.csv, line 3, field Acceleration y (m/s^2): "abc" is not a number');
  });

  it('refusals of gravity-free and single-sensor exports, and an unknown file', () => {
    const linear = problemOf(() => importBytes(NAME, zip(phyphoxExport({ files: ['linacc', 'gyro'] }).files)));
    const onlyAcc = problemOf(() => importBytes(NAME, phyphoxZip({ files: ['acc'] })));
    const gravityFree = problemOf(() => importBytes('sl.zip', sensorLoggerZip({ accFiles: ['Accelerometer'] })));
    const unknown = problemOf(() => importBytes('notes.txt', strToU8('hello world\n')));
    expect(linear.text?.code).toBe('import.linearAcceleration');
    expect(onlyAcc.text?.code).toBe('import.onlyAccelerometer');
    expect(gravityFree.text?.code).toBe('import.slGravityRemoved');
    expect(unknown.text?.code).toBe('import.unrecognisedFirstLine');
    for (const p of [linear, onlyAcc, gravityFree, unknown]) {
      const zh = inChinese(() => sayProblem(p));
      expect(zh).toMatch(/[\u4e00-\u9fff]{6,}/);
      expect(withoutNames(zh, [p.file ?? '', 'hello world', 'Inertial Lab CSV', 'Sensor Logger'])).not.toMatch(ENGLISH_RUN);
    }
    expect(inChinese(() => sayProblem(unknown))).toBe(
      'notes.txt：无法识别的文件（第一行为 “hello world”）；应为 Inertial Lab CSV（表头 time_s,acc_x_mps2,…）、phyphox 导出文件（ZIP、CSV 或解压后的文件夹）或 Sensor Logger 导出文件（ZIP 或解压后的文件夹）',
    );
  });

  it('the import screen: conventions and warnings said in Chinese, English unchanged', () => {
    const d = describeImport(importBytes(NAME, phyphoxZip({ platform: 'ios' })));
    const sl = describeImport(importBytes('sl.zip', sensorLoggerZip({ platform: 'ios' })));
    const zh = inChinese(() => [...d.warnings, d.conventions.merge, d.conventions.accUnitConversion, sl.conventions.accUnitConversion, sl.conventions.gyroUnitConversion].map(sayText));
    expect(zh[0]).toMatch(/^iOS 上的 phyphox 记录的是 CoreMotion 经过零偏校正的角速度/);
    expect(zh[1]).toMatch(/^陀螺数据线性插值到加速度计的时间戳上/);
    expect(zh.slice(2)).toEqual(['无（m/s²）', 'g × 9.80665 → m/s²', 'rad/s × 180/π → °/s']);
    for (const s of zh) expect(s).not.toMatch(ENGLISH_RUN);
  });

  it('a stored English warning comes back as its catalogue sentence with its parameters', () => {
    const english = IMPORT_TEXTS('warnAccMagnitude', { g: '1.002' }).text;
    const w = storedWarning('warning_acc_magnitude', english);
    expect(w.code).toBe('import.warnAccMagnitude');
    expect(w.params).toEqual({ g: '1.002' });
    expect(w.text).toBe(english);
    expect(inChinese(() => sayText(w))).toBe('平均加速度模值为 1.002 m/s²，而不是约 9.8：请检查单位（g 还是 m/s²）以及数据是否包含重力');
    const old = storedWarning('warning_acc_magnitude', 'some older wording');
    expect(old.code).toBe('import.stored');
    expect(inChinese(() => sayText(old))).toBe('some older wording'); // data kept as it is
  });

  it('detectFormat of one Sensor Logger CSV says to import the whole ZIP', () => {
    const r = detectFormat('Accelerometer.csv', strToU8('time,seconds_elapsed,z,y,x\n'));
    expect(r.format === 'unknown' && inChinese(() => sayText(r.text))).toBe(
      '这是 Sensor Logger 导出中的单个 CSV：请导入整个 ZIP 或文件夹（需要 Metadata.csv 以及加速度计和陀螺仪两个文件）',
    );
  });
});
