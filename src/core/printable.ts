/**
 * Text from a file or a command line, as a message may show it: on one line, without the characters that a terminal
 * or a dialog would obey instead of showing (line breaks, escapes that recolour a terminal or retitle its window,
 * C1 controls, the marks that reverse the direction of text), and bounded, so that a name of 100 MB makes a message of
 * a line. Each such character is written as its escape (\n, \t, \x1b, \u202e); text beyond `max` characters is cut
 * with "…", never inside an escape or between the halves of a pair.
 */
export function printable(text: string, max = 500): string {
  let out = '';
  // Where the text may be cut with room for the "…": after the last whole character or escape that leaves it.
  let cut = 0;
  for (const character of text) {
    const shown = UNSHOWN.test(character) ? escape(character) : character;
    if (out.length + shown.length > max) return `${out.slice(0, cut)}…`;
    out += shown;
    if (out.length <= max - 1) cut = out.length;
  }
  return out;
}

/** C0 and C1 controls, DEL, and the bidirectional embeddings, overrides and isolates. */
// eslint-disable-next-line no-control-regex
const UNSHOWN = /[\u0000-\u001f\u007f-\u009f\u202a-\u202e\u2066-\u2069]/u;

const NAMED: Record<string, string> = { '\n': '\\n', '\r': '\\r', '\t': '\\t' };

function escape(character: string): string {
  const code = character.codePointAt(0)!;
  return NAMED[character] ?? (code < 0x100 ? `\\x${code.toString(16).padStart(2, '0')}` : `\\u${code.toString(16).padStart(4, '0')}`);
}
