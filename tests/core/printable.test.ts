import { strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { printable } from '../../src/core/printable.ts';
import { importBytes } from '../../src/core/import/import.ts';
import { parseSessionCsv } from '../../src/core/csv/session-csv-parse.ts';

describe('printable (text from a file inside a message)', () => {
  it('shows a tab as \\t, keeps letters of any script, escapes other control characters, cuts long text', () => {
    expect(printable('"Time (s)"\t"X (m/s^2)"')).toBe('"Time (s)"\\t"X (m/s^2)"');
    expect(printable('µT 中文 °')).toBe('µT 中文 °');
    expect(printable('a\u0001b\rc')).toBe('a\\u0001b\\rc');
    expect(printable('x'.repeat(100), 10)).toBe('x'.repeat(10) + '…');
  });

  it('an unrecognised tab-separated file: the message shows its first line with \\t, not ?', () => {
    const e = (() => {
      try {
        importBytes('data.txt', strToU8('alpha\tbeta\tµ\n1\t2\t3\n'));
      } catch (err) {
        return err as Error;
      }
      throw new Error('no error');
    })();
    expect(e.message).toContain('first line "alpha\\tbeta\\tµ"');
    expect(e.message).not.toContain('?');
  });

  it('the session CSV header problem shows tabs readably too', () => {
    expect(() => parseSessionCsv('time_s\tacc_x_mps2\n0\t1\n', 'tabs.csv')).toThrow(/header "time_s\\tacc_x_mps2"/);
  });
});
