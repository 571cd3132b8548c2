// Drives headless Chromium (puppeteer-core) over every replay page of a report:
//   node replay_pages_test.mjs REPORT_DIR CHROMIUM [SHOT_DIR]
// For each run: the page loads from file:// with no console error; at three logged times the
// joint angles and base pose the scene shows equal the run's CSV, and the TCP in the scene is
// within 1 mm of the CSV's; a screenshot of the 3D view is not blank and the robot alone covers
// a plausible share of it. Ends with "N passed, N failed".
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(path.resolve(process.env.ORBITANK_WEB_DIR || '.', 'package.json'));
const puppeteer = require('puppeteer-core');

const [reportDir, chromium, shotDir] = process.argv.slice(2);
if (shotDir) fs.mkdirSync(shotDir, { recursive: true });
const TCP_TOL = 1e-3; // [m], the bound
const ANGLE_TOL = 1e-8; // [rad] the page shows the logged value (9 significant digits)
const POS_TOL = 1e-8; // [m]
const BACKGROUND = [0x0b, 0x10, 0x20];
// ORBITANK_EXPECT_FALLBACK=1: the report's robot has no visual geometry (capsules expected).
const EXPECT_FALLBACK = process.env.ORBITANK_EXPECT_FALLBACK === '1';
// Set for a run logged at the full rate (`--full-log`): the check between two replay samples
// has CSV rows there and must run (the default 100 Hz log has none between samples).
const EXPECT_INTERPOLATION = process.env.ORBITANK_EXPECT_INTERPOLATION === '1';

function findPages(dir) {
  const out = [];
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) out.push(...findPages(p));
    else if (e.name === 'replay.html') out.push(p);
  }
  return out.sort();
}

/** The run's CSV: header names and rows of numbers. */
function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  const col = (name) => {
    const i = header.indexOf(name);
    if (i < 0) throw new Error(`${file}: no column ${name}`);
    return i;
  };
  return { header, rows, col };
}

function rowAt(csv, t) {
  const it = csv.col('t');
  let best = null;
  for (const r of csv.rows) if (!best || Math.abs(r[it] - t) < Math.abs(best[it] - t)) best = r;
  if (Math.abs(best[it] - t) > 1e-9) throw new Error(`no CSV row at t = ${t}`);
  return best;
}

/** Fraction of pixels of a PNG that differ from the background (decoded in a blank page). */
async function coverage(browser, png) {
  const page = await browser.newPage();
  const b64 = png.toString('base64');
  const share = await page.evaluate(async (data, bg) => {
    const img = new Image();
    img.src = `data:image/png;base64,${data}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    let fg = 0;
    const colors = new Set();
    for (let i = 0; i < px.length; i += 4) {
      const d = Math.abs(px[i] - bg[0]) + Math.abs(px[i + 1] - bg[1]) + Math.abs(px[i + 2] - bg[2]);
      if (d > 30) ++fg;
      colors.add((px[i] >> 3) * 1024 + (px[i + 1] >> 3) * 32 + (px[i + 2] >> 3));
    }
    return { share: fg / (px.length / 4), colors: colors.size };
  }, b64, BACKGROUND);
  await page.close();
  return share;
}

function check(failures, cond, msg) {
  if (!cond) failures.push(msg);
}

function compareState(failures, csv, s, nq) {
  const row = rowAt(csv, s.t);
  for (let j = 0; j < nq; ++j) {
    const logged = row[csv.col(`q_${j + 1}`)];
    check(failures, Math.abs(s.q[j] - logged) <= ANGLE_TOL,
      `t=${s.t}: q_${j + 1} shown ${s.q[j]}, logged ${logged}`);
  }
  ['x', 'y', 'z'].forEach((a, k) => {
    const logged = row[csv.col(`base_p_${a}`)];
    check(failures, Math.abs(s.base_p[k] - logged) <= POS_TOL,
      `t=${s.t}: base_p_${a} shown ${s.base_p[k]}, logged ${logged}`);
  });
  const lq = ['x', 'y', 'z', 'w'].map((a) => row[csv.col(`base_quat_${a}`)]);
  const dot = lq.reduce((acc, v, k) => acc + v * s.base_quat[k], 0);
  const sign = dot < 0 ? -1 : 1;
  const dq = Math.max(...lq.map((v, k) => Math.abs(sign * v - s.base_quat[k])));
  check(failures, dq <= POS_TOL, `t=${s.t}: base attitude shown ${s.base_quat}, logged ${lq}`);
  if (csv.header.includes('target_p_x')) {
    // The floating target where the log has it (it moves when pushed).
    ['x', 'y', 'z'].forEach((a, k) => {
      const logged = row[csv.col(`target_p_${a}`)];
      check(failures, s.target_p && Math.abs(s.target_p[k] - logged) <= POS_TOL,
        `t=${s.t}: target_p_${a} shown ${s.target_p && s.target_p[k]}, logged ${logged}`);
    });
    const tq = ['x', 'y', 'z', 'w'].map((a) => row[csv.col(`target_quat_${a}`)]);
    const tdot = s.target_quat ? tq.reduce((acc, v, k) => acc + v * s.target_quat[k], 0) : 0;
    check(failures, Math.abs(Math.abs(tdot) - 1) <= POS_TOL,
      `t=${s.t}: target attitude shown ${s.target_quat}, logged ${tq}`);
  }
  const p = ['x', 'y', 'z'].map((a) => row[csv.col(`p_${a}`)]);
  const err = Math.hypot(...p.map((v, k) => v - s.tcp[k]));
  check(failures, err <= TCP_TOL,
    `t=${s.t}: TCP in the scene ${s.tcp} is ${err} m from the CSV ${p}`);
  return err;
}

async function testPage(browser, file, shoot) {
  const failures = [];
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  page.on('console', (m) => {
    if (m.type() === 'error') failures.push(`console error: ${m.text()}`);
  });
  page.on('pageerror', (e) => failures.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => failures.push(`request failed: ${r.url()}`));
  const t0 = Date.now();
  await page.goto(`file://${file}`, { waitUntil: 'load' });
  const ready = await page
    .waitForFunction('window.orbitankReplay && window.orbitankReplay.ready', { timeout: 20000 })
    .then(() => true, () => false);
  const loadMs = Date.now() - t0;
  if (!ready) {
    failures.push('window.orbitankReplay never became ready');
    await page.close();
    return { failures, loadMs };
  }
  const csv = readCsv(path.join(path.dirname(file), 'timeseries.csv'));
  const times = await page.evaluate(() => window.orbitankReplay.times);
  // A floating target is logged and shown where it is (compareState), not where it started.
  const hasTarget = await page.evaluate(() =>
    window.ORBITANK_REPLAY.scene.contacts.some((c) => c.kind === 'floating_target'));
  check(failures, !hasTarget || csv.header.includes('target_p_x'),
    'a floating target without its pose in the log');
  const nq = csv.header.filter((h) => /^q_\d+$/.test(h)).length;
  let worst = 0;
  for (const t of [times[0], times[Math.floor(times.length / 2)], times[times.length - 1]]) {
    const s = await page.evaluate((tt) => window.orbitankReplay.state(tt), t);
    if (EXPECT_FALLBACK) {
      // A robot without visual geometry (and a mesh that cannot load): all links as capsules.
      check(failures, s.fallback_links.length >= nq + 1, `links as capsules: ${s.fallback_links}`);
    } else {
      // The built-in robot has visual geometry for every link: none may fall back to capsules.
      check(failures, s.fallback_links.length === 0, `links as capsules: ${s.fallback_links}`);
    }
    worst = Math.max(worst, compareState(failures, csv, s, nq));
  }
  // Between two replay samples (a CSV row 2 ms after one): the interpolated TCP within 1 mm,
  // where the logged motion is one the replay's sample rate resolves: every logged TCP between
  // the two samples within 1 mm of their chord. A diverging run that vibrates faster than the
  // replay's 200 Hz is not checked here.
  const mid = Math.floor(times.length / 2);
  const between = times[mid] + 0.002;
  const it = csv.col('t');
  const tcpOf = (r) => ['x', 'y', 'z'].map((a) => r[csv.col(`p_${a}`)]);
  const resolved = (a, b) => {
    const pa = tcpOf(rowAt(csv, a)), pb = tcpOf(rowAt(csv, b));
    return csv.rows.filter((r) => r[it] > a && r[it] < b).every((r) => {
      const w = (r[it] - a) / (b - a);
      return Math.hypot(...tcpOf(r).map((v, k) => v - (pa[k] + w * (pb[k] - pa[k])))) < TCP_TOL;
    });
  };
  let betweenErr = NaN;
  if (times.length > 2 && csv.rows.some((r) => Math.abs(r[csv.col('t')] - between) < 1e-9) &&
      resolved(times[mid], times[mid + 1])) {
    const s = await page.evaluate((tt) => window.orbitankReplay.state(tt), between);
    const row = rowAt(csv, s.t);
    const p = ['x', 'y', 'z'].map((a) => row[csv.col(`p_${a}`)]);
    betweenErr = Math.hypot(...p.map((v, k) => v - s.tcp[k]));
    check(failures, betweenErr <= TCP_TOL, `t=${s.t} (interpolated): TCP ${betweenErr} m off`);
  }
  // A full-rate log must give the check its rows: skipped there, it would never run at all.
  check(failures, !EXPECT_INTERPOLATION || !Number.isNaN(betweenErr),
    `the interpolation between replay samples was not checked (no CSV row at t = ${between})`);
  // Faults and the supervisor's reactions, as the log has them, are red marks on the timeline:
  // the first row with fault_<i> = 1 and the first with supervisor_state != 0.
  const events = await page.evaluate(() => window.ORBITANK_REPLAY.events);
  const firstRow = (name, pred) =>
    csv.header.includes(name) ? csv.rows.find((r) => pred(r[csv.col(name)])) : undefined;
  const expectMarks = csv.header.filter((h) => /^fault_\d+$/.test(h))
    .map((h) => [h, firstRow(h, (v) => v === 1)])
    .concat([['supervisor_state', firstRow('supervisor_state', (v) => v !== 0)]])
    .filter(([, r]) => r !== undefined);
  // The log shows a change at its first row at or after it: within one log period (10 ms at
  // 100 Hz, 40 ms at the built-in runs' 25 Hz).
  const period = csv.rows.length > 1 ? csv.rows[1][csv.col('t')] - csv.rows[0][csv.col('t')] : 0;
  for (const [name, r] of expectMarks) {
    const t = r[csv.col('t')];
    check(failures, events.some((e) => e.fault && Math.abs(e.t - t) <= Math.max(0.0101, period + 1e-6)),
      `no fault mark at t = ${t} (${name} changes there): ${JSON.stringify(events)}`);
  }
  if (expectMarks.length > 0) {
    const red = await page.$$eval('.orbitank-mark.fault', (m) => m.length);
    check(failures, red >= 1, 'no red mark on the timeline');
  }
  const view = await page.$('.orbitank-view canvas');
  const full = await coverage(browser, await view.screenshot());
  check(failures, full.share > 0.03 && full.colors > 40,
    `screenshot looks blank: ${(100 * full.share).toFixed(1)} % drawn, ${full.colors} colours`);
  await page.evaluate(() => window.orbitankReplay.robotOnly(true));
  const robotShot = await view.screenshot();
  const robot = await coverage(browser, robotShot);
  // The framed arm with its bus covers about a quarter of the view; thin capsules much less.
  const [lo, hi] = EXPECT_FALLBACK ? [0.01, 0.6] : [0.1, 0.6];
  check(failures, robot.share > lo && robot.share < hi,
    `the robot covers ${(100 * robot.share).toFixed(1)} % of the view`);
  if (shoot) {
    await page.evaluate(() => window.orbitankReplay.robotOnly(false));
    await page.screenshot({ path: shoot });
  }
  await page.close();
  return { failures, loadMs, worst, betweenErr, robotShare: robot.share };
}

async function main() {
  const pages = findPages(reportDir);
  if (pages.length === 0) {
    console.log(`no replay.html under ${reportDir}`);
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  let passed = 0;
  let failed = 0;
  for (const file of pages) {
    const name = path.relative(reportDir, path.dirname(file));
    const shoot = shotDir ? path.join(shotDir, `${name.replaceAll('/', '_')}.png`) : null;
    const r = await testPage(browser, file, shoot);
    const info = `load ${r.loadMs} ms, TCP error ${(r.worst ?? NaN).toExponential(2)} m ` +
      `(interpolated ${(r.betweenErr ?? NaN).toExponential(2)} m), robot ` +
      `${(100 * (r.robotShare ?? NaN)).toFixed(1)} % of the view`;
    if (r.failures.length === 0) {
      ++passed;
      console.log(`PASS ${name} (${info})`);
    } else {
      ++failed;
      console.log(`FAIL ${name} (${info})\n  ${r.failures.join('\n  ')}`);
    }
  }
  await browser.close();
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed === 0 ? 0 : 1);
}

main().catch((e) => {
  console.log(`error: ${e.stack || e}`);
  console.log('0 passed, 1 failed');
  process.exit(1);
});
