// Bundles the replay page (src/main.js and its npm dependencies) into one script and one style
// sheet for file:// use: node build.mjs OUTDIR
import { build } from 'esbuild';

const outdir = process.argv[2] || 'dist';
await build({
  entryPoints: { orbitank_replay: 'src/main.js' },
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['chrome100', 'firefox100', 'safari15'],
  outdir,
  legalComments: 'eof',
  logLevel: 'warning',
});
