// format.js — the one place where the 2D IFS lab turns numbers into text (every module of web/js/ifs/
// imports these; none formats on its own), so the lab can switch to the page's shared formatter in
// one place (fmtNum is display.js's formatValue).
//   fmtInt(n)   a whole count with thousands separators: 1,000,000
//   fmtNum(x)   a map coefficient as the editor shows it: 6 significant digits, shortest spelling
//   esc(s)      text safe inside HTML markup and attribute values
import { formatValue } from '../display.js';

export const fmtInt = (n) => Math.round(n).toLocaleString('en-US');
export const fmtNum = (x) => formatValue(x, 6);   // the page's one formatter (display.js)
export const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
