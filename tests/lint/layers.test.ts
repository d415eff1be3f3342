import { ESLint } from 'eslint';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

/**
 * The layer rule is real (issue 16): a probe import across a layer boundary fails lint, from
 * any depth, and allowed imports pass. Linted as text at a path inside src/ (no file written).
 */
const root = join(__dirname, '../..');
const eslint = new ESLint({ cwd: root });

async function layerErrors(file: string, source: string): Promise<string[]> {
  const [r] = await eslint.lintText(`import { x } from '${source}';\nexport const y = x;\n`, { filePath: join(root, file) });
  return r.messages.filter((m) => m.ruleId === 'layers/allowed-imports').map((m) => m.message);
}

describe('layers (core <- sensors, storage, worker <- ui <- main.ts; cli -> core)', () => {
  it.each([
    ['src/core/probe.ts', '../ui/shell.ts', 'core', 'ui'],
    ['src/core/allan/probe.ts', '../../ui/i18n/i18n.ts', 'core', 'ui'],
    ['src/core/allan/probe.ts', '../../storage/db.ts', 'core', 'storage'],
    ['src/core/probe.ts', '../worker/api.ts', 'core', 'worker'],
    ['src/sensors/probe.ts', '../storage/db.ts', 'sensors', 'storage'],
    ['src/storage/probe.ts', '../worker/api.ts', 'storage', 'worker'],
    ['src/worker/probe.ts', '../ui/shell.ts', 'worker', 'ui'],
    ['src/cli/commands/probe.ts', '../../ui/shell.ts', 'cli', 'ui'],
    ['src/ui/screens/probe.ts', '../../cli/main.ts', 'ui', 'cli'],
  ])('%s importing %s fails', async (file, source, from, to) => {
    expect(await layerErrors(file, source)).toEqual([expect.stringContaining(`src/${from} may not import from src/${to}`)]);
  }, 30_000);

  it.each([
    ['src/ui/screens/probe.ts', '../../core/recording/timing.ts'],
    ['src/ui/screens/probe.ts', '../../worker/api.ts'],
    ['src/worker/probe.ts', '../storage/db.ts'],
    ['src/core/allan/probe.ts', '../recording/timing.ts'],
    ['src/cli/commands/probe.ts', '../../core/allan/analyze.ts'],
    ['src/main.ts', './ui/shell.ts'],
  ])('%s importing %s passes', async (file, source) => {
    expect(await layerErrors(file, source)).toEqual([]);
  }, 30_000);
});
