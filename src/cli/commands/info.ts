import { rejectUnknownFlags, UsageError } from '../args.ts';
import type { CliCommand } from '../command.ts';
import { loadRecording } from '../load-recording.ts';
import { summarizeRecording, type RecordingSummary } from '../../core/recording/summary.ts';

export const infoCommand: CliCommand = {
  name: 'info',
  usage: 'info FILE [--json]',
  summary: 'samples, duration, rate, gaps, quantization, channel means and steps of a recording',
  async run(args) {
    rejectUnknownFlags(args, []);
    const file = args.positionals[0];
    if (!file) throw new UsageError('info needs a FILE');
    return summarizeRecording(await loadRecording(file));
  },
  text(result) {
    const r = result as RecordingSummary;
    const lines = [
      `format        ${r.source_format}`,
      `samples       ${r.samples}`,
      `duration      ${r.duration_s.toFixed(3)} s`,
      `rate          ${r.sample_rate_hz.toFixed(2)} Hz (jitter ${r.jitter_ms.toFixed(2)} ms)`,
      `late frames   ${r.late_frames.missed} late or dropped (${(100 * r.late_frames.fraction_of_time).toFixed(2)} % of the time, bridged for the analyses), ${r.late_frames.doubled} doubled`,
      ...Object.entries(r.own_clocks ?? {}).map(([sensor, c]) => `${(sensor + ' clock').padEnd(14)}${c.samples} samples at ${c.sample_rate_hz.toFixed(2)} Hz on its own timestamps`),
      `gaps          ${r.gaps.length ? r.gaps.map((g) => `${g.start_s.toFixed(2)}–${g.end_s.toFixed(2)} s (${g.reason})`).join(', ') : 'none'}`,
      'channel       mean          quantization step',
      ...Object.keys(r.mean).map(
        (k) => `${k.padEnd(13)} ${r.mean[k].toPrecision(6).padEnd(13)} ${r.quantization[k].step ?? 'none (full precision)'}`,
      ),
      `steps         ${r.steps.length ? r.steps.map((s) => `${s.label} (${s.samples})`).join(', ') : 'none'}`,
    ];
    return lines.join('\n');
  },
};
