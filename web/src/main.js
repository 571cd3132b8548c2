// The replay page of one run (docs/replay.md): reads window.ORBITANK_REPLAY (replay_data.js,
// written by the runner's report) and builds the 3D view, the player controls, the tank gauge
// and the plots. window.orbitankReplay is the page's interface for tests and scripts.
import './style.css';
import { stateAt } from './series.js';
import { ReplayScene } from './scene.js';
import { Plots } from './plots.js';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];

function el(tag, cls, parent, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}

function buildLayout(root, data) {
  root.textContent = '';
  const head = el('div', 'orbitank-head', root);
  el('h1', '', head, `${data.run.name} `).appendChild(
    el('span', data.run.status === 'PASS' ? 'pass' : 'fail', null, data.run.status));
  el('p', 'orbitank-desc', head, data.run.description);
  const view = el('div', 'orbitank-view', root);
  const gauge = el('div', 'orbitank-gauge', view);
  const bar = el('div', 'orbitank-gauge-bar', gauge);
  const fill = el('div', 'orbitank-gauge-fill', bar);
  const eps = el('div', 'orbitank-gauge-eps', bar);
  const gaugeText = el('div', 'orbitank-gauge-text', gauge, '');
  gauge.style.display = data.scene.tank.enabled ? '' : 'none';
  eps.style.bottom = `${(100 * data.scene.tank.epsilon) / data.scene.tank.max}%`;
  el('div', 'orbitank-legend', view,
    'green dashed: desired TCP path, yellow: actual trail, red arrow: external force');
  const controls = el('div', 'orbitank-controls', root);
  const play = el('button', '', controls, 'play');
  const speed = el('select', '', controls);
  for (const s of SPEEDS) {
    const o = el('option', '', speed, `${s}x`);
    o.value = String(s);
    if (s === 1) o.selected = true;
  }
  const track = el('div', 'orbitank-track', controls);
  const slider = el('input', '', track);
  slider.type = 'range';
  slider.min = '0';
  slider.max = String(data.series.t[data.series.t.length - 1]);
  slider.step = 'any';
  slider.value = '0';
  const marks = el('div', 'orbitank-marks', track);
  const clock = el('span', 'orbitank-clock', controls, '');
  const plots = el('div', 'orbitank-plots', root);
  return { view, fill, gaugeText, play, speed, slider, marks, clock, plots };
}

function markEvents(ui, data) {
  const t1 = data.series.t[data.series.t.length - 1];
  for (const e of data.events) {
    const m = el('div', 'orbitank-mark', ui.marks);
    m.style.left = `${(100 * e.t) / t1}%`;
    m.title = `${e.t.toFixed(3)} s: ${e.label}`;
    if (e.label.startsWith('stopped')) m.classList.add('stop');
    else if (e.fault) m.classList.add('fault');
  }
}

class Player {
  constructor(root, data) {
    this.data = data;
    this.t0 = data.series.t[0];
    this.t1 = data.series.t[data.series.t.length - 1];
    this.time = this.t0;
    this.speed = 1;
    this.playing = false;
    this.frames = 0;
    this.ui = buildLayout(root, data);
    markEvents(this.ui, data);
    this.view = new ReplayScene(this.ui.view, data);
    this.plots = new Plots(this.ui.plots, data, (t) => this.seek(t));
    this.wire();
    this.view.resize();
    this.seek(this.t0);
    this.view.frame();
    this.view.render();
  }

  wire() {
    const ui = this.ui;
    ui.play.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    ui.speed.addEventListener('change', () => (this.speed = Number(ui.speed.value)));
    ui.slider.addEventListener('input', () => this.seek(Number(ui.slider.value)));
    window.addEventListener('resize', () => {
      this.view.resize();
      this.view.render();
    });
    window.addEventListener('keydown', (e) => {
      if (e.code === 'Space') {
        e.preventDefault();
        ui.play.click();
      }
    });
  }

  seek(t, playing = false) {
    this.time = Math.min(this.t1, Math.max(this.t0, t));
    const s = stateAt(this.data.series, this.time);
    this.view.show(s);
    this.view.render();
    this.plots.setTime(this.time);
    // While playing, the text and the slider follow at 10 Hz (each update repaints the page).
    const now = performance.now();
    if (playing && now - (this.uiAt ?? 0) < 100) return s;
    this.uiAt = now;
    const ui = this.ui;
    ui.slider.value = String(this.time);
    ui.clock.textContent = `${this.time.toFixed(3)} / ${this.t1.toFixed(3)} s`;
    const tank = this.data.scene.tank;
    if (tank.enabled && Number.isFinite(s.tank_T)) {
      ui.fill.style.height = `${Math.max(0, Math.min(100, (100 * s.tank_T) / tank.max))}%`;
      ui.fill.classList.toggle('low', s.tank_T <= tank.epsilon + 1e-9);
      ui.gaugeText.textContent = `tank ${s.tank_T.toFixed(3)} J`;
    }
    return s;
  }

  play() {
    if (this.time >= this.t1) this.seek(this.t0);
    this.playing = true;
    this.ui.play.textContent = 'pause';
    this.last = performance.now();
    let mean = 1000 / 60;
    let count = 0;
    const step = (now) => {
      if (!this.playing) return;
      const dt = (now - this.last) / 1000;
      this.last = now;
      this.seek(this.time + dt * this.speed, true);
      ++this.frames;
      mean += (1000 * dt - mean) / 10;
      if (++count % 30 === 0) this.view.adapt(mean);
      if (this.time >= this.t1) this.pause();
      else requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }

  pause() {
    this.playing = false;
    this.ui.play.textContent = 'play';
    this.view.sharpen();
    this.seek(this.time);
  }

  /**
   * Mean time [ms] of one replay frame (seek + render, drawn to the end: a pixel is read back)
   * over n frames spread over the run.
   */
  timeRender(n) {
    this.pause();
    const gl = this.view.renderer.getContext();
    const px = new Uint8Array(4);
    const t0 = performance.now();
    for (let k = 0; k < n; ++k) {
      this.seek(this.t0 + ((this.t1 - this.t0) * k) / n);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    }
    return (performance.now() - t0) / n;
  }

  /** What the scene shows at t: joint angles, base pose and TCP position read back from it. */
  state(t) {
    this.pause();
    this.seek(t);
    const r = this.view.robot;
    const tcp = this.view.tcpPosition();
    return {
      t: this.time,
      q: r.joints.map((j) => j.jointValue[0]),
      base_p: r.base.position.toArray(),
      base_quat: r.base.quaternion.toArray(),
      tcp: tcp.toArray(),
      fallback_links: r.fallbackLinks.slice(),
      target_p: this.view.target ? this.view.target.position.toArray() : null,
      target_quat: this.view.target ? this.view.target.quaternion.toArray() : null,
    };
  }
}

function start() {
  const root = document.getElementById('orbitank-replay');
  const data = window.ORBITANK_REPLAY;
  if (!root) return;
  if (!data) {
    root.textContent = 'No replay data (replay_data.js) next to this page.';
    return;
  }
  const player = new Player(root, data);
  window.orbitankReplay = {
    ready: true,
    readyMs: performance.now(), // since navigation start
    renderMs: (n) => player.timeRender(n),
    duration: player.t1,
    times: data.series.t,
    state: (t) => player.state(t),
    seek: (t) => player.seek(t) && player.time,
    play: () => player.play(),
    pause: () => player.pause(),
    setSpeed: (s) => (player.speed = s),
    robotOnly: (on) => {
      player.view.robotOnly(on);
      player.seek(player.time);
    },
    frames: () => player.frames,
    pixelRatio: () => player.view.pixelRatio,
    softwareGl: player.view.software,
    playing: () => player.playing,
  };
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
