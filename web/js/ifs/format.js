// format.js — the one place where the 2D IFS lab turns numbers into text (every module of web/js/ifs/
// imports these; none formats on its own), so the lab can switch to the page's shared formatter in
// one place (fmtNum is display.js's formatValue).
//   fmtInt(n)   a whole count with thousands separators: 1,000,000
//   fmtNum(x)   a map coefficient as the editor shows it: 6 significant digits, shortest spelling
//   fmtTenths(x)  a slider's value in tenths: 2.2, 1.0
//   fmtBytes(n) a size for people: 13.0 MB (13,631,488 bytes); MB = 2^20 bytes
//   fmtSeconds(s)  elapsed time: 2.4 s
//   esc(s)      text safe inside HTML markup and attribute values
import { formatValue } from '../display.js';

export const fmtInt = (n) => Math.round(n).toLocaleString('en-US');
export const fmtNum = (x) => formatValue(x, 6);   // the page's one formatter (display.js)
export const fmtTenths = (x) => x.toFixed(1);
export const fmtBytes = (n) => `${n >= 1 << 20 ? `${(n / (1 << 20)).toFixed(1)} MB` : `${(n / 1024).toFixed(1)} KB`} (${fmtInt(n)} bytes)`;
export const fmtSeconds = (s) => `${s.toFixed(1)} s`;
export const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
