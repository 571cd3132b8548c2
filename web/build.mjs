// Bundles the replay page (src/main.js and its npm dependencies) into one script and one style
// sheet for file:// use: node build.mjs OUTDIR
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';

const here = path.dirname(fileURLToPath(import.meta.url));
const outdir = path.resolve(process.argv[2] || path.join(here, 'dist'));
await build({
  absWorkingDir: here,
  entryPoints: { orbitank_replay: 'src/main.js' },
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['chrome100', 'firefox100', 'safari15'],
  outdir,
  legalComments: 'eof',
  logLevel: 'warning',
});
