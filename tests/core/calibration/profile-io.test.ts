import { describe, expect, it } from 'vitest';
import { parseProfile, profileParametersCsv, serializeProfile } from '../../../src/core/calibration/profile-io.ts';
import { calibrateFromRecording } from '../../../src/core/calibration/estimate.ts';
import { profileGravityMps2 } from '../../../src/core/calibration/profile.ts';
import { normalGravity } from '../../../src/core/geo/wgs84.ts';
import { degToRad } from '../../../src/core/units.ts';
import { syntheticCalibration } from './synthetic.ts';

const G = 9.80619;
const minimal = {
  format: 'inertial-lab-calibration',
  version: 1,
  accel: { bias: [0.1, 0, 0], matrix: [[1.01, 0, 0], [0, 1, 0], [0, 0, 1]] },
  gyro: { bias: [0.5, 0, 0], matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] },
  gravity: G,
};

describe('profile JSON', () => {
  it('round-trips a calibration result through serialise/parse unchanged', () => {
    const r = calibrateFromRecording(syntheticCalibration(), { gravityMps2: G });
    const back = parseProfile(serializeProfile(r), 'p.json');
    expect(back.accel).toEqual(r.accel);
    expect(back.gyro).toEqual(r.gyro);
    expect(back.accel_params).toEqual(r.accel_params);
  });

  it('writes the warnings (CoreText) as their English text, as the CLI JSON does', () => {
    const r = calibrateFromRecording(syntheticCalibration(), { gravityMps2: G }); // no latitude: one warning
    expect(r.warnings.map((w) => w.code)).toContain('calibration.latitudeUnknown');
    const back = parseProfile(serializeProfile(r), 'p.json') as { warnings?: unknown };
    expect(back.warnings).toEqual(r.warnings.map((w) => w.text));
    expect((back.warnings as string[])[0]).toMatch(/^latitude unknown: the vertical Earth rate/);
  });

  it('names the field that is wrong', () => {
    const bad = (patch: object) => () => parseProfile(JSON.stringify({ ...minimal, ...patch }), 'p.json');
    expect(bad({ accel: { bias: [0, 0, 0], matrix: [[1, 0], [0, 1]] } })).toThrow('accel.matrix must be 3×3 numbers');
    expect(bad({ gyro: { bias: [0, 0], matrix: minimal.gyro.matrix } })).toThrow('gyro.bias must be 3 numbers');
    expect(bad({ gravity: 'x' })).toThrow(/gravity must be the local gravity/);
    expect(bad({ format: 'other' })).toThrow(/format must be "inertial-lab-calibration"/);
    expect(bad({ accel: { bias: [0, 0, 0], matrix: [[0, 0, 0], [0, 1, 0], [0, 0, 1]] } })).toThrow(/close to the identity/);
    expect(() => parseProfile('{', 'p.json')).toThrow(/not valid JSON/);
    try {
      bad({ gravity: null })();
    } catch (e) {
      expect((e as { text?: { code: string } }).text?.code).toBe('calibration.gravityWrong');
      expect((e as { field?: string; file?: string }).field).toBe('gravity');
      expect((e as { file?: string }).file).toBe('p.json');
    }
  });

  it('a profile without gravity (typed in from a data sheet or the paper) is accepted; the lab gives its gravity', () => {
    const { gravity: _g, ...noGravity } = minimal;
    const p = parseProfile(JSON.stringify(noGravity), 'typed.json');
    expect(p.gravity).toBeUndefined();
    expect('gravity' in p).toBe(false); // not written back as undefined/null
    const lab = normalGravity(degToRad(30.53), 30); // Wuhan, WGS-84: 9.7934 m/s²
    expect(lab).toBeCloseTo(9.7934, 3);
    expect(profileGravityMps2(p, lab)).toBe(lab);
    expect(profileGravityMps2(minimal, lab)).toBe(G); // its own gravity wins when it has one
    expect(profileParametersCsv(p).trim().split('\n').pop()).toBe('both,gravity,,,m/s^2,');
    // a gravity that is there must still be a local gravity
    expect(() => parseProfile(JSON.stringify({ ...noGravity, gravity: 1 }), 'typed.json')).toThrow(/gravity must be the local gravity/);
  });

  it('parameter CSV: biases in both units, ppm terms and the matrices', () => {
    const csv = profileParametersCsv(parseProfile(minimal));
    const lines = csv.trim().split('\n');
    expect(lines[0]).toBe('sensor,parameter,axis,value,unit,sd');
    expect(lines).toContain('accel,bias,x,10000,mGal,');
    expect(lines).toContain('gyro,bias,x,1800,deg/h,');
    expect(lines.find((l) => l.startsWith('accel,scale_factor,x,'))!.split(',')[3]).toMatch(/^10000\.0000000000/);
    expect(lines.filter((l) => l.startsWith('gyro,non_orthogonality'))).toHaveLength(6);
    expect(lines[lines.length - 1]).toBe(`both,gravity,,${G},m/s^2,`);
  });
});
