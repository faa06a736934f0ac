// ifs.js — the 2D IFS lab lives in web/js/ifs/ (ifs/index.js names its modules). This path stays
// because the worksheet player embeds the lab in a step under this name.
export { mount, download } from './ifs/index.js';
