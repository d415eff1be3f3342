/**
 * What kind of motion API the browser has. All browsers on iOS are WebKit and (per WebKit
 * source, docs/platform.md) deliver accelerationIncludingGravity with the inverse of the spec
 * sign; the session keeps the flag and the live screen's face-up check confirms it.
 */
export interface PlatformInfo {
  isIos: boolean;
  engine: 'webkit' | 'blink' | 'gecko' | 'unknown';
  browser: string;
  device: string;
}

export function detectPlatform(userAgent: string, maxTouchPoints: number): PlatformInfo {
  const ua = userAgent;
  const isIos = /iPhone|iPad|iPod/.test(ua) || (/Macintosh/.test(ua) && maxTouchPoints > 1);
  const engine = isIos || (/AppleWebKit/.test(ua) && !/Chrome|Chromium/.test(ua))
    ? 'webkit'
    : /Firefox\//.test(ua)
      ? 'gecko'
      : /Chrome|Chromium/.test(ua)
        ? 'blink'
        : 'unknown';
  const browser =
    /CriOS\/([\d.]+)/.exec(ua)?.[0] ??
    /FxiOS\/([\d.]+)/.exec(ua)?.[0] ??
    /Firefox\/([\d.]+)/.exec(ua)?.[0] ??
    /(?:Chrome|Chromium)\/([\d.]+)/.exec(ua)?.[0] ??
    (/Version\/([\d.]+).*Safari/.exec(ua) ? `Safari/${/Version\/([\d.]+)/.exec(ua)![1]}` : 'unknown browser');
  return { isIos, engine, browser, device: deviceName(ua, isIos) };
}

/** "Android 14 Pixel 7", "iPhone", … from the first parenthesised part of the user agent. */
function deviceName(ua: string, isIos: boolean): string {
  const parts = (/\(([^)]*)\)/.exec(ua)?.[1] ?? '').split(';').map((p) => p.trim());
  const android = parts.findIndex((p) => p.startsWith('Android'));
  if (android >= 0) return [parts[android], parts[android + 1]].filter((p) => p && p !== 'K').join(' ');
  if (isIos) return parts.find((p) => /iPhone|iPad|iPod/.test(p)) ?? 'iPad (desktop mode)';
  return parts[0] || 'unknown device';
}
