// Load time and frame rate of a replay page in headless Chromium (docs/benchmarks.md):
//   ORBITANK_WEB_DIR=web node benchmarks/replay/replay_page_benchmark.mjs PAGE.html [CHROMIUM]
// load: navigation start to the page's ready (data parsed, scene built, first frame drawn),
// median of 5 fresh tabs; fps: frames the player drew per second while playing at 1x for 5 s;
// frame cost: mean time of one seek + render, drawn to the end (CPU; SwiftShader GL headless).
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(path.resolve(process.env.ORBITANK_WEB_DIR || 'web', 'package.json'));
const puppeteer = require('puppeteer-core');
const [page, chromium = '/usr/bin/chromium'] = process.argv.slice(2);

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    ...(process.env.CHROMIUM_FLAGS || '').split(' ').filter(Boolean)],
});
const loads = [];
let fps = 0;
let frameMs = 0;
let size = '';
let ratio = 1;
let software = false;
for (let k = 0; k < 5; ++k) {
  const tab = await browser.newPage();
  await tab.setViewport({ width: 1280, height: 900 });
  await tab.goto(`file://${path.resolve(page)}`, { waitUntil: 'load' });
  await tab.waitForFunction('window.orbitankReplay && window.orbitankReplay.ready');
  loads.push(await tab.evaluate(() => window.orbitankReplay.readyMs));
  if (k === 4) {
    size = await tab.evaluate(() => {
      const c = document.querySelector('.orbitank-view canvas');
      return `${c.width}x${c.height}, ${window.orbitankReplay.times.length} samples`;
    });
    const f0 = await tab.evaluate(() => {
      window.orbitankReplay.seek(0);
      window.orbitankReplay.play();
      return [window.orbitankReplay.frames(), performance.now()];
    });
    await new Promise((r) => setTimeout(r, 5000));
    const f1 = await tab.evaluate(() => [window.orbitankReplay.frames(), performance.now()]);
    fps = ((f1[0] - f0[0]) * 1000) / (f1[1] - f0[1]);
    ratio = await tab.evaluate(() => window.orbitankReplay.pixelRatio());
    software = await tab.evaluate(() => window.orbitankReplay.softwareGl);
    frameMs = await tab.evaluate(() => window.orbitankReplay.renderMs(100));
  }
  await tab.close();
}
await browser.close();
loads.sort((a, b) => a - b);
console.log(`page ${page} (${size})`);
console.log(`load to ready [ms]: median ${loads[2].toFixed(0)}, min ${loads[0].toFixed(0)}, ` +
  `max ${loads[4].toFixed(0)}`);
console.log(`playback: ${fps.toFixed(1)} frames/s (pixel ratio then ${ratio.toFixed(2)}, ` +
  `software GL ${software}); one frame (seek + render + read back) ${frameMs.toFixed(1)} ms`);
