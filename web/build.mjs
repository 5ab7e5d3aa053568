// Bundles the editor page into OUT_DIR (default web/dist): editor.js with CodeMirror inlined
// (no CDN at run time), index.html and style.css copied. Run by the CMake build (cli/).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import * as esbuild from 'esbuild';

const here = path.dirname(fileURLToPath(import.meta.url));
const out = path.resolve(process.argv[2] || path.join(here, 'dist'));
fs.mkdirSync(out, { recursive: true });
await esbuild.build({
  entryPoints: [path.join(here, 'src', 'editor.js')],
  bundle: true, minify: true, format: 'esm', target: 'es2020',
  outfile: path.join(out, 'editor.js.tmp'), logLevel: 'warning',
});
fs.renameSync(path.join(out, 'editor.js.tmp'), path.join(out, 'editor.js'));
for (const file of ['style.css', 'index.html']) fs.copyFileSync(path.join(here, 'src', file), path.join(out, file));
