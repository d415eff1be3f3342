/**
 * Text from a user's file shown inside a message (a first line, a header, a cell): kept readable.
 * A tab becomes the two characters `\t` (so "a\tb" does not read as "a b" or "a?b"), a carriage
 * return `\r`, any other control character `\u00XX`; letters of any script (µ, °, 中) stay as
 * they are. Longer text is cut to `maxChars` with "…".
 */
export function printable(text: string, maxChars = 80): string {
  const cut = text.length > maxChars ? text.slice(0, maxChars) + '…' : text;
  // eslint-disable-next-line no-control-regex
  return cut.replace(/[\u0000-\u001f\u007f-\u009f\ufffd]/g, (c) => {
    if (c === '\t') return '\\t';
    if (c === '\r') return '\\r';
    if (c === '\n') return '\\n';
    if (c === '\ufffd') return '?'; // bytes that were not UTF-8
    return `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`;
  });
}
