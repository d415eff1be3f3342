import { describe, expect, it } from 'vitest';
import { eulerFromDcm } from '../../../src/core/attitude/euler.ts';
import { PAPER_CONDITIONS, PAPER_TABLE6 } from '../../../src/core/paper/niu2015.ts';
import { exampleSessions, exampleTitle, PAPER_TURN_S } from '../../../src/core/sim/examples.ts';
import { planScenario, SIX_POSITION_POSES, TURN_LABELS } from '../../../src/core/sim/scenarios.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import { simulateScenarioChunked } from '../../../src/core/sim/simulate-chunks.ts';
import { sayText } from '../../../src/ui/i18n/core-text.ts';
import { inChinese } from '../../ui/i18n/zh-helpers.ts';

const paper = () => exampleSessions().filter((e) => e.group === 'paper');
const byId = (id: string) => exampleSessions().find((e) => e.id === id)!;
const radToDeg = (r: number) => (r * 180) / Math.PI;

describe('the paper’s experiments as example sessions', () => {
  it('four of them, generated on demand, beside the four short ones (kept, generated at first start)', () => {
    const all = exampleSessions();
    expect(all.filter((e) => e.group === 'short').map((e) => e.id)).toEqual(['example-allan-2h', 'example-calibration', 'example-leveling', 'example-drift']);
    expect(all.filter((e) => e.group === 'short').every((e) => !e.onDemand)).toBe(true);
    expect(paper().map((e) => e.id)).toEqual(['paper-allan-8h', 'paper-calibration', 'paper-leveling', 'paper-drift']);
    expect(paper().every((e) => e.onDemand)).toBe(true);
    expect(new Set(all.map((e) => e.id)).size).toBe(all.length);
  });

  it('the paper’s conditions: iphone4-paper, the Wuhan lab’s latitude, 100 Hz on a clean sensor clock (no browser late events)', () => {
    for (const e of paper()) {
      expect(e.options).toMatchObject({ preset: 'iphone4-paper', rateHz: 100, latDeg: PAPER_CONDITIONS.latDeg });
      expect(e.options.late).toBeUndefined();
      expect(e.options.jitterStdS ?? 0).toBe(0);
      // and they say so
      expect(e.description.text).toMatch(/no browser late frames/);
    }
    // the short ones keep the browser's late frames at 60 Hz
    expect(byId('example-allan-2h').options).toMatchObject({ rateHz: 60 });
    expect(byId('example-allan-2h').options.late).toBeDefined();
  });

  it('8 h static: 2.88 M samples, face up', () => {
    const e = byId('paper-allan-8h');
    expect(e.scenario).toBe('static');
    expect(e.durationS).toBe(8 * 3600);
    expect(e.approxSamples).toBe(2_880_000);
    expect(e.options.pose).toBe('z_up');
  });

  it('six positions of 7 min each, then 2π ccw and cw about x, y, z', () => {
    const e = byId('paper-calibration');
    const plan = planScenario(e.scenario, e.options);
    expect(plan.steps.map((s) => s.label)).toEqual([...SIX_POSITION_POSES, ...TURN_LABELS]);
    for (const s of plan.steps.slice(0, 6)) expect(s.endS - s.startS).toBeCloseTo(7 * 60 - 0.2, 9); // minus the settle insets
    // each turn step holds one full turn; the timeline turns by 2π about the up axis
    for (const s of plan.steps.slice(6)) expect(s.endS - s.startS).toBeCloseTo(PAPER_TURN_S + 2 * 3 - 0.2, 9);
    const c = new Float64Array(9);
    const w = new Float64Array(3);
    const ccw = plan.steps[6];
    let angle = 0;
    const dt = 0.01;
    for (let t = ccw.startS; t < ccw.endS; t += dt) {
      plan.timeline.evaluate(t, c, w);
      angle += w[0] * dt; // x up: the turn is about body x
    }
    expect(Math.abs(radToDeg(angle))).toBeCloseTo(360, 0);
  });

  it('leveling: Table 6’s reference angles, roll 10.0254 / 20.0254 / 30.0254° at pitch −0.3826°, 4 min each', () => {
    const e = byId('paper-leveling');
    const plan = planScenario(e.scenario, e.options);
    expect(plan.steps.map((s) => s.label)).toEqual(['pos1', 'pos2', 'pos3']);
    const c = new Float64Array(9);
    const w = new Float64Array(3);
    plan.steps.forEach((s, i) => {
      expect(s.endS - s.startS).toBeCloseTo(4 * 60 - 0.2, 9);
      plan.timeline.evaluate((s.startS + s.endS) / 2, c, w);
      const m = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]] as [[number, number, number], [number, number, number], [number, number, number]];
      const eul = eulerFromDcm(m);
      expect(radToDeg(eul.rollRad)).toBeCloseTo(PAPER_TABLE6[i].rollReferenceDeg, 9);
      expect(radToDeg(eul.pitchRad)).toBeCloseTo(-0.3826, 9);
    });
  });

  it('drift: 2 min static on a level platform', () => {
    const e = byId('paper-drift');
    const plan = planScenario(e.scenario, e.options);
    expect(plan.durationS).toBe(120);
    expect(plan.steps.map((s) => s.label)).toEqual(['drift']);
    const c = new Float64Array(9);
    plan.timeline.evaluate(60, c, new Float64Array(3));
    expect(c[8]).toBeCloseTo(1, 12); // body z up
  });

  it('a seed reproduces the session, and the chunked generator gives the same samples as the batch one', () => {
    const e = byId('paper-drift');
    const a = simulateScenario(e.scenario, e.options);
    const b = e.generate();
    expect(b.recording.accMps2[2]).toEqual(a.recording.accMps2[2]);
    const sim = e.chunked();
    const t: number[] = [];
    const gz: number[] = [];
    for (let p = sim.next(100); p; p = sim.next(100)) {
      expect(p.n).toBeLessThanOrEqual(100);
      for (let i = 0; i < p.n; i++) {
        t.push(p.buffers.timeS[i]);
        gz.push(p.buffers.gyro[2][i]);
      }
    }
    expect(t.length).toBe(12_000);
    expect(Float64Array.from(t)).toEqual(a.recording.timeS);
    expect(Float64Array.from(gz)).toEqual(a.recording.gyroDps[2]);
    expect(sim.truth).toEqual(a.truth);
    expect(sim.head.steps).toEqual(a.recording.steps);
    // a browser-timed short example (late events) streams the same too
    const s = byId('example-drift');
    const sb = simulateScenario(s.scenario, s.options);
    const sc = simulateScenarioChunked(s.scenario, s.options);
    let n = 0;
    for (let p = sc.next(60); p; p = sc.next(60)) {
      for (let i = 0; i < p.n; i++) expect(p.buffers.acc[0][i]).toBe(sb.recording.accMps2[0][n + i]);
      n += p.n;
    }
    expect(n).toBe(sb.recording.timeS.length);
  });

  it('titles and descriptions in both languages; the progress phrase finds its title', () => {
    for (const e of paper()) {
      expect(exampleTitle(e.title.text)).toEqual(e.title);
      for (const ct of [e.title, e.description]) expect(inChinese(() => sayText(ct))).toMatch(/[\u4e00-\u9fff]/);
    }
  });
});

describe('the chunked simulator shares the session setup of the batch one', () => {
  it('with a switch-on bias and the preset\'s own rate, the same samples, truth and head', async () => {
    const { getPreset } = await import('../../../src/core/sim/presets.ts');
    const preset = getPreset('iphone4-paper')!;
    preset.accel.switchOnBiasMgal = [500, 500, 500];
    preset.gyro.switchOnBiasDph = [20, 20, 20];
    const o = { preset, seed: 3, durationS: 20 }; // no rateHz: the preset's 100 Hz
    const a = simulateScenario('drift', o);
    const sim = simulateScenarioChunked('drift', o);
    const ax: number[] = [];
    for (let p = sim.next(500); p; p = sim.next(500)) for (let i = 0; i < p.n; i++) ax.push(p.buffers.acc[0][i]);
    expect(ax.length).toBe(2000); // 20 s at the preset's 100 Hz
    expect(Float64Array.from(ax)).toEqual(a.recording.accMps2[0]);
    expect(sim.truth).toEqual(a.truth);
    expect(a.truth.accel.bias[0]).not.toBeCloseTo(paperBiasX(), 6); // the switch-on draw moved it
    expect(sim.head).toEqual({ steps: a.recording.steps, gaps: a.recording.gaps, meta: a.recording.meta });
  });
});

/** Table 4's b_x, 2061 mGal, in m/s². */
const paperBiasX = () => 2061e-5;
