// The logged samples of a run (window.ORBITANK_REPLAY.series, column-wise) and their
// interpolation at any replay time: linear for vectors, slerp for the base attitude.

/** Index i with t[i] <= time < t[i+1] (clamped to the ends). */
export function sampleIndex(t, time) {
  if (time <= t[0]) return 0;
  const last = t.length - 1;
  if (time >= t[last]) return last;
  let lo = 0;
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** Where `time` falls: sample i and the fraction w towards sample i + 1. */
export function locate(t, time) {
  const i = sampleIndex(t, time);
  if (i >= t.length - 1) return { i, w: 0 };
  const w = (time - t[i]) / (t[i + 1] - t[i]);
  return { i, w: Math.min(1, Math.max(0, w)) };
}

function lerpColumn(col, at) {
  const a = col[at.i];
  if (at.w === 0) return a;
  return a + (col[at.i + 1] - a) * at.w;
}

/** Every column of a group (e.g. q: one column per joint) at `at`. */
export function lerpGroup(group, at) {
  return group.map((col) => lerpColumn(col, at));
}

/** Unit quaternion [x y z w] at `at`, by slerp between the two samples. */
export function slerpQuat(quat, at) {
  const a = quat.map((c) => c[at.i]);
  if (at.w === 0) return a;
  const b = quat.map((c) => c[at.i + 1]);
  let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (dot < 0) {
    for (let k = 0; k < 4; ++k) b[k] = -b[k];
    dot = -dot;
  }
  let wa = 1 - at.w;
  let wb = at.w;
  if (dot < 0.9999995) {
    const th = Math.acos(Math.min(1, dot));
    const s = Math.sin(th);
    wa = Math.sin((1 - at.w) * th) / s;
    wb = Math.sin(at.w * th) / s;
  }
  const r = a.map((v, k) => wa * v + wb * b[k]);
  const n = Math.hypot(...r);
  return r.map((v) => v / n);
}

/** The logged state at `time`: joint angles, base pose, TCP actual/desired, force, tank... */
export function stateAt(series, time) {
  const at = locate(series.t, time);
  return {
    index: at.i,
    q: lerpGroup(series.q, at),
    base_p: lerpGroup(series.base_p, at),
    base_quat: slerpQuat(series.base_quat, at),
    p: lerpGroup(series.p, at),
    p_des: lerpGroup(series.p_des, at),
    F_ext: lerpGroup(series.F_ext, at).map((v) => v ?? 0),
    tank_T: lerpColumn(series.tank_T, at),
    // The floating target's logged pose (absent in runs without one, and in older data files).
    target_p: series.target_p ? lerpGroup(series.target_p, at) : null,
    target_quat: series.target_quat ? slerpQuat(series.target_quat, at) : null,
  };
}
