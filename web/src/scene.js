// The 3D scene of a replay: world frame z-up, the robot on its logged base pose, the desired TCP
// path (whole run) and the actual trail (up to the replay time), the contact surfaces or target
// body, and the external force on the TCP as an arrow.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildRobot, poseRobot } from './robot.js';

export const BACKGROUND = 0x0b1020;
const FORCE_SCALE = 0.01; // [m/N] arrow length per newton
const FORCE_MIN = 0.5; // [N] no arrow below

function pathLine(series, color, dashed) {
  const n = series.t.length;
  const pos = new Float32Array(3 * n);
  for (let i = 0; i < n; ++i) for (let k = 0; k < 3; ++k) pos[3 * i + k] = series[k][i];
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  const mat = dashed
    ? new THREE.LineDashedMaterial({ color, dashSize: 0.01, gapSize: 0.008 })
    : new THREE.LineBasicMaterial({ color });
  const line = new THREE.Line(geo, mat);
  if (dashed) line.computeLineDistances();
  line.frustumCulled = false;
  return line;
}

function columns(group, t) {
  const c = group.slice();
  c.t = t;
  return c;
}

function contactObject(c) {
  const n = new THREE.Vector3(...c.normal);
  const p = new THREE.Vector3(...c.point);
  const mat = new THREE.MeshPhongMaterial({
    color: 0x4fa3a5, transparent: true, opacity: 0.45, side: THREE.DoubleSide, depthWrite: false,
  });
  if (c.kind === 'floating_target') {
    // Target sphere, moved to its logged pose by show(); its axes show it turning.
    const s = new THREE.Mesh(new THREE.SphereGeometry(c.radius, 32, 24), mat);
    s.position.copy(p).addScaledVector(n, -c.radius);
    s.name = 'floating target';
    s.add(new THREE.AxesHelper(0.8 * c.radius));
    return s;
  }
  const wall = new THREE.Mesh(new THREE.PlaneGeometry(0.8, 0.8), mat);
  wall.position.copy(p);
  wall.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
  wall.name = 'wall';
  const edge = new THREE.LineSegments(
    new THREE.EdgesGeometry(wall.geometry), new THREE.LineBasicMaterial({ color: 0x8fe3e5 }));
  wall.add(edge);
  return wall;
}

/** Box of the arm: every link that a joint moves (not the base body with its bus). */
function armBox(robot) {
  const box = new THREE.Box3();
  for (const j of robot.joints) box.expandByObject(j);
  if (box.isEmpty()) box.expandByObject(robot.base);
  return box;
}

/** True where WebGL is rasterized on the CPU (SwiftShader, llvmpipe). */
function softwareGl() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

export class ReplayScene {
  constructor(container, data) {
    this.data = data;
    this.software = softwareGl();
    // Multisampling costs a software rasterizer (headless Chromium: SwiftShader) most of its time.
    this.renderer = new THREE.WebGLRenderer({
      antialias: !this.software,
      preserveDrawingBuffer: true,
    });
    this.pixelRatio = window.devicePixelRatio || 1;
    this.renderer.setPixelRatio(this.pixelRatio);
    this.renderer.setClearColor(BACKGROUND);
    container.appendChild(this.renderer.domElement);
    this.container = container;
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.HemisphereLight(0xdde6ff, 0x202030, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(3, -4, 6);
    this.scene.add(sun);

    this.robot = buildRobot(data);
    this.scene.add(this.robot.base);
    const s = data.series;
    this.extras = new THREE.Group();
    this.scene.add(this.extras);
    this.extras.add(pathLine(columns(s.p_des, s.t), 0x66dd66, true));
    this.trail = pathLine(columns(s.p, s.t), 0xffcc33, false);
    this.extras.add(this.trail);
    for (const c of data.scene.contacts) {
      const o = contactObject(c);
      if (c.kind === 'floating_target') this.target = o;
      this.extras.add(o);
    }
    const x = new THREE.Vector3(1, 0, 0);
    this.arrow = new THREE.ArrowHelper(x, new THREE.Vector3(), 0.1, 0xff4444);
    this.arrow.visible = false;
    for (const part of [this.arrow.line, this.arrow.cone]) {
      part.material.depthTest = false; // drawn over the arm that it often points into
      part.renderOrder = 10;
    }
    this.extras.add(this.arrow);
    this.extras.add(new THREE.AxesHelper(0.3));

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
  }

  /** Camera looking at the arm from the front-left, above. */
  frame() {
    const box = armBox(this.robot);
    for (const c of this.data.scene.contacts) box.expandByPoint(new THREE.Vector3(...c.point));
    const center = box.getCenter(new THREE.Vector3());
    const radius = Math.max(0.3, box.getSize(new THREE.Vector3()).length() / 2);
    const dist = (1.15 * radius) / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const dir = new THREE.Vector3(0.5, -1.4, 0.55).normalize();
    this.camera.position.copy(center).addScaledVector(dir, dist);
    this.controls.target.copy(center);
    this.controls.update();
  }

  /**
   * Lowers the drawing resolution (down to half) while frames take longer than 1/50 s, so that a
   * slow (software) renderer still plays smoothly; `frameMs` is the mean interval of recent frames.
   */
  adapt(frameMs) {
    if (frameMs <= 20 || this.pixelRatio <= 0.5) return;
    this.pixelRatio = Math.max(0.5, this.pixelRatio * 0.8);
    this.renderer.setPixelRatio(this.pixelRatio);
    this.resize();
  }

  /** Back to the full resolution (a paused frame is drawn sharp). */
  sharpen() {
    const full = window.devicePixelRatio || 1;
    if (this.pixelRatio === full) return;
    this.pixelRatio = full;
    this.renderer.setPixelRatio(full);
    this.resize();
    this.render();
  }

  resize() {
    const w = this.container.clientWidth;
    const h = this.container.clientHeight;
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.camera.aspect = w / Math.max(1, h);
    this.camera.updateProjectionMatrix();
  }

  /** Shows the state: robot and target pose, trail up to the sample, force arrow at the TCP. */
  show(state) {
    poseRobot(this.robot, state);
    if (this.target && state.target_p) {
      this.target.position.set(...state.target_p);
      this.target.quaternion.set(...state.target_quat);
    }
    this.trail.geometry.setDrawRange(0, state.index + 1);
    const f = new THREE.Vector3(...state.F_ext);
    const mag = f.length();
    this.arrow.visible = mag > FORCE_MIN && this.extras.visible;
    if (this.arrow.visible) {
      this.arrow.position.copy(this.tcpPosition());
      this.arrow.setDirection(f.normalize());
      const len = Math.min(0.6, FORCE_SCALE * mag);
      this.arrow.setLength(len, Math.min(0.05, 0.3 * len), Math.min(0.03, 0.2 * len));
    }
  }

  tcpPosition() {
    return this.robot.tcp.getWorldPosition(new THREE.Vector3());
  }

  /** Only the robot (for the coverage test) or everything. */
  robotOnly(on) {
    this.extras.visible = !on;
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
