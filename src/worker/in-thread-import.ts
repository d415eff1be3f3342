/**
 * Import step 1 run in the main worker itself, where nested workers are missing (Vitest;
 * Safari 15.0–15.4): import-runner.ts loads this with import() on that path only, so the
 * readers (~35 kB) are not in the main worker's bundle beside the job worker's copy
 * (import-job.ts), and its chunk (in-thread-*.js) is left out of the precache (vite.config.ts).
 */
export { readImport } from './import-read.ts';
