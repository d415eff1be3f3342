#!/usr/bin/env node
/**
 * `npm run mutants`: breaks the code on purpose, one listed mutation at a time
 * (tests/mutants.json: file, find → replace, the tests that should catch it), and checks that
 * each makes at least one of its tests fail (the same tests first pass unmutated). Runs in a throw-away copy of HEAD (git archive,
 * node_modules linked), so the working tree is never touched. Exit 1 if a mutant survives or a
 * `find` no longer matches exactly once (the list is stale).
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const root = join(import.meta.dirname, '..');
const mutants = JSON.parse(readFileSync(join(root, 'tests/mutants.json'), 'utf8'));
const only = process.argv[2];
const work = mkdtempSync(join(tmpdir(), 'mutants-'));
execFileSync('bash', ['-c', `git -C "${root}" archive HEAD | tar -x -C "${work}"`]);
symlinkSync(join(root, 'node_modules'), join(work, 'node_modules'));
let bad = 0;
const vitest = (tests) => spawnSync('npx', ['vitest', 'run', ...tests, '--reporter=dot'], { cwd: work, encoding: 'utf8' }).status === 0;
const baseline = new Map(); // a mutant counts as caught only where its tests pass unmutated
try {
  for (const [i, m] of mutants.entries()) {
    if (only && !m.file.includes(only)) continue;
    const key = m.tests.join(' ');
    if (!baseline.has(key)) baseline.set(key, vitest(m.tests));
    if (!baseline.get(key)) {
      console.log(`BASELINE #${i + 1} ${key} fails without any mutation: fix it first`);
      bad++;
      continue;
    }
    const path = join(work, m.file);
    const original = readFileSync(path, 'utf8');
    const count = original.split(m.find).length - 1;
    if (count !== 1) {
      console.log(`STALE    #${i + 1} ${m.file}: "${m.find}" found ${count} times`);
      bad++;
      continue;
    }
    writeFileSync(path, original.replace(m.find, m.replace));
    const caught = !vitest(m.tests);
    writeFileSync(path, original);
    if (!caught) bad++;
    console.log(`${caught ? 'caught  ' : 'SURVIVED'} #${i + 1} ${m.what} (${m.file}; ${m.tests.join(' ')})`);
  }
} finally {
  rmSync(work, { recursive: true, force: true });
}
console.log(bad ? `${bad} mutant(s) survived or stale` : 'every mutant caught');
process.exit(bad ? 1 : 0);
