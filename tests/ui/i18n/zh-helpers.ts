import { setLanguage } from '../../../src/ui/i18n/i18n.ts';

/**
 * Shared by the tests that check core sentences said in Chinese (tests/core/<area>/*zh*.test.ts,
 * tests/ui/<area>/core-text-zh.test.ts).
 */

/** An English sentence fragment: a 4+-letter word followed by more words. */
export const ENGLISH_RUN = /[A-Za-z]{4,}(\s+[A-Za-z]{2,}){1,}/;

/** Runs `fn` with the UI in Simplified Chinese, then back to English. */
export function inChinese<T>(fn: () => T): T {
  setLanguage('zh-CN');
  try {
    return fn();
  } finally {
    setLanguage('en');
  }
}

export { problemOf } from '../../core/problem-of.ts';
