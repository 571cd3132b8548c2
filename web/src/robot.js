// The robot of a run in the scene: its URDF (urdf-loader) placed on the model's base frame, the
// TCP frame, and a stand-in for what has no visual geometry: links as capsules between joint
// frames. Meshes are not loaded (a file:// page cannot fetch files): a mesh visual falls back to
// the capsules instead of blocking the robot.
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';

const CAPSULE_RADIUS = 0.035; // [m]
const capsuleMaterial = new THREE.MeshPhongMaterial({ color: 0x9fb4c8, shininess: 40 });

function poseMatrix(frame) {
  const [x, y, z] = frame.xyz;
  const [qx, qy, qz, qw] = frame.quat;
  return new THREE.Matrix4().compose(
    new THREE.Vector3(x, y, z),
    new THREE.Quaternion(qx, qy, qz, qw),
    new THREE.Vector3(1, 1, 1),
  );
}

function setLocal(object, matrix) {
  matrix.decompose(object.position, object.quaternion, object.scale);
  object.updateMatrix();
}

function hasMesh(object) {
  let found = false;
  object.traverse((o) => {
    if (o.isMesh && !o.userData.placeholder) found = true;
  });
  return found;
}

/** Visual children of a link (not its child joints). */
function linkVisualsHaveMesh(link) {
  return link.children.some((c) => c.isURDFVisual && hasMesh(c));
}

function capsule(from, to) {
  const d = new THREE.Vector3().subVectors(to, from);
  const len = d.length();
  const geo =
    len > 1e-6
      ? new THREE.CapsuleGeometry(CAPSULE_RADIUS, len, 4, 12)
      : new THREE.SphereGeometry(CAPSULE_RADIUS * 1.3, 16, 12);
  const mesh = new THREE.Mesh(geo, capsuleMaterial);
  mesh.position.copy(from).addScaledVector(d, 0.5);
  if (len > 1e-6) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
  mesh.userData.fallback = true;
  return mesh;
}

/** Capsules from a link's origin to each of its child joints (a ball if it has none). */
function addFallback(link) {
  const origin = new THREE.Vector3();
  const joints = link.children.filter((c) => c.isURDFJoint);
  if (joints.length === 0) link.add(capsule(origin, origin));
  for (const j of joints) link.add(capsule(origin, j.position.clone()));
}

function parseUrdf(text) {
  const loader = new URDFLoader();
  loader.parseCollision = false;
  loader.loadMeshCb = (path, manager, material, done) => {
    console.warn(`orbitank replay: mesh ${path} not loaded (file:// page), link shown as capsules`);
    const placeholder = new THREE.Group();
    placeholder.userData.placeholder = true;
    done(placeholder);
  };
  return loader.parse(text);
}

/** The frames of the model's body `body` that are URDF links, as [link, X_BL]. */
function linksOnBody(data, urdf, body) {
  return data.robot.frames
    .filter((f) => f.body === body && urdf.links[f.name])
    .map((f) => [urdf.links[f.name], poseMatrix(f)]);
}

/**
 * Builds the robot: returns { base, urdf, tcp, joints, fallbackLinks }. `base` is the model's
 * body 0 frame (place it at the logged base pose); `tcp` an object at the TCP frame.
 */
export function buildRobot(data) {
  const urdf = parseUrdf(data.robot.urdf);
  const base = new THREE.Group();
  base.name = 'base';
  // The URDF root link sits on body 0 at its frame's pose (e.g. the mount on the satellite bus).
  const rootFrame = data.robot.frames.find((f) => f.name === urdf.urdfName && f.body === 0);
  if (!rootFrame) throw new Error(`URDF root link ${urdf.urdfName} is not a frame of the base`);
  setLocal(urdf, poseMatrix(rootFrame));
  base.add(urdf);

  const joints = data.robot.joints.map((name) => {
    const j = urdf.joints[name];
    if (!j) throw new Error(`joint ${name} of the log is not in the URDF`);
    j.ignoreLimits = true; // show what was logged, even past a limit
    return j;
  });

  const fallbackLinks = [];
  for (const link of Object.values(urdf.links)) {
    if (!linkVisualsHaveMesh(link)) {
      addFallback(link);
      fallbackLinks.push(link.name);
    }
  }

  // TCP: X_W,TCP = X_W,L * X_BL^-1 * X_BF for a URDF link L on the TCP's body.
  const tcpFrame = data.robot.frames[data.robot.tcp_frame];
  const onBody = linksOnBody(data, urdf, tcpFrame.body);
  if (onBody.length === 0) throw new Error('no URDF link on the TCP frame body');
  const [link, X_BL] = onBody[0];
  const tcp = new THREE.Object3D();
  tcp.name = 'tcp';
  setLocal(tcp, X_BL.clone().invert().multiply(poseMatrix(tcpFrame)));
  link.add(tcp);
  return { base, urdf, tcp, joints, fallbackLinks };
}

/** Sets the robot to a logged state (base pose in the world, joint angles). */
export function poseRobot(robot, state) {
  robot.base.position.set(...state.base_p);
  const [x, y, z, w] = state.base_quat;
  robot.base.quaternion.set(x, y, z, w);
  robot.joints.forEach((j, k) => j.setJointValue(state.q[k]));
  robot.base.updateMatrixWorld(true);
}
