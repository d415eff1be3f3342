import { isDataError, type DataError } from '../../src/core/errors.ts';

/** The DataError `fn` throws (fails the test when it throws something else or nothing). */
export function problemOf(fn: () => unknown): DataError {
  try {
    fn();
  } catch (e) {
    if (isDataError(e)) return e as DataError;
    throw e;
  }
  throw new Error('expected a DataError');
}
