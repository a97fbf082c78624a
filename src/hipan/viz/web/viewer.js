// hipan view: the replay page (issue #22). It reads world.json (hipan-world/1) and replay.json
// (hipan-replay/1, written by `hipan view`), and draws with three.js, vendored beside it.
// World coordinates as hipan's: metres, z up, yaw about +z. window.hipanViewer is the page's
// test hook (tests/viewer/viewer_test.mjs): it is what a test may read or drive.
import * as THREE from 'three';
import { OrbitControls } from './vendor/OrbitControls.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

const hook = { ready: false, frames: 0, errors: [] };
window.hipanViewer = hook;

function fail(message) {
  hook.errors.push(message);
  const e = document.getElementById('error');
  e.textContent = message;
  e.style.display = 'block';
  console.error(message);
}

async function load(name) {
  const r = await fetch(name);
  if (!r.ok) throw new Error(`${name}: ${r.status} ${r.statusText}`);
  return r.json();
}

// --- the world ---

// the ground's bilinear height at (x, y), clamped outside (docs/world-format.md)
function groundHeight(hf, x, y) {
  const fx = Math.min(Math.max(x / hf.resolution - 0.5, 0), hf.nx - 1);
  const fy = Math.min(Math.max(y / hf.resolution - 0.5, 0), hf.ny - 1);
  const ix = Math.min(Math.floor(fx), hf.nx - 2), iy = Math.min(Math.floor(fy), hf.ny - 2);
  const tx = fx - ix, ty = fy - iy;
  const h = (i, j) => hf.heights[j * hf.nx + i];
  if (hf.nx < 2 || hf.ny < 2) return hf.heights[0];
  return (1 - ty) * ((1 - tx) * h(ix, iy) + tx * h(ix + 1, iy)) + ty * ((1 - tx) * h(ix, iy + 1) + tx * h(ix + 1, iy + 1));
}

function groundMesh(hf) {
  const { nx, ny, resolution: res, heights } = hf;
  const pos = new Float32Array(nx * ny * 3), col = new Float32Array(nx * ny * 3);
  let lo = Infinity, hi = -Infinity;
  for (const h of heights) { lo = Math.min(lo, h); hi = Math.max(hi, h); }
  const span = Math.max(hi - lo, 0.05);
  for (let j = 0; j < ny; ++j) {
    for (let i = 0; i < nx; ++i) {
      const k = j * nx + i, v = (heights[k] - lo) / span;
      pos.set([(i + 0.5) * res, (j + 0.5) * res, heights[k]], 3 * k);
      // the figures' ground shading: light grey-beige, darker low
      const b = 0.78 + 0.17 * v;
      col.set([b, b * 0.98, b * 0.9], 3 * k);
    }
  }
  const index = [];
  for (let j = 0; j + 1 < ny; ++j) {
    for (let i = 0; i + 1 < nx; ++i) {
      const a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      index.push(a, b, d, a, d, c);
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.BufferAttribute(col, 3));
  g.setIndex(index);
  g.computeVertexNormals();
  return new THREE.Mesh(g, new THREE.MeshLambertMaterial({ vertexColors: true }));
}

function boxMeshes(world, colors) {
  const out = [];
  for (const b of world.boxes) {
    const [hx, hy, hz] = b.half_extents;
    const ground = groundHeight(world.heightfield, b.center[0], b.center[1]);
    const gap = b.center[2] - hz - ground;
    const overhang = gap > 0.05;  // as the figures' rule: something a robot may pass under
    const m = new THREE.Mesh(new THREE.BoxGeometry(2 * hx, 2 * hy, 2 * hz), new THREE.MeshLambertMaterial({
      color: colors.kinds[b.kind] || '#888888', transparent: overhang, opacity: overhang ? 0.6 : 1.0 }));
    m.position.set(b.center[0], b.center[1], b.center[2]);
    m.rotation.z = b.yaw || 0;
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(m.geometry),
                                         new THREE.LineBasicMaterial({ color: 0x222222, transparent: true, opacity: 0.35 }));
    m.add(edges);
    m.userData = { kind: b.kind, gap: overhang ? gap : null, size: [2 * hx, 2 * hy, 2 * hz] };
    out.push(m);
  }
  return out;
}

// --- the robots ---


function legLink(length, radius, material) {
  const g = new THREE.CylinderGeometry(radius, radius, length, 10);
  g.rotateX(Math.PI / 2);
  g.translate(0, 0, -length / 2);
  return new THREE.Mesh(g, material);
}

// a robot: the trunk and, with recorded joints, the legs (hip abduction about x, thigh and calf
// about y, the chain of reference/unitree-go1.md); without them, the body tier's body box
function makeRobot(run, robot) {
  const root = new THREE.Group();
  const color = new THREE.Color(run.color);
  const mat = new THREE.MeshLambertMaterial({ color });
  const joints = run.samples.joints !== undefined;
  const [hx, hy, hz] = robot.half_extents;
  // with legs, the go1's trunk: its box and the two cylinders beside it (reference/unitree-go1.md)
  const trunk = joints ? new THREE.BoxGeometry(0.40, 0.196, 0.114) : new THREE.BoxGeometry(2 * hx, 2 * hy, 2 * hz);
  const body = new THREE.Mesh(trunk, mat);
  body.add(new THREE.LineSegments(new THREE.EdgesGeometry(trunk), new THREE.LineBasicMaterial({ color: 0x111111 })));
  root.add(body);
  // the head: which way it faces
  const head = new THREE.Mesh(new THREE.BoxGeometry(0.06, 0.08, 0.06), new THREE.MeshLambertMaterial({ color: 0x222222 }));
  head.position.set(joints ? 0.2 : hx, 0, 0.01);
  root.add(head);
  const pivots = [];
  if (joints) {
    const L = robot.legs, legMat = new THREE.MeshLambertMaterial({ color: color.clone().multiplyScalar(0.7) });
    // the legs in the recorded joints' order (legged_gym's: FL, FR, RL, RR), each hip, thigh, calf
    const legs = robot.joint_names.filter((_, k) => k % 3 === 0).map((n) => n.slice(0, 2));
    for (const leg of legs) {
      const sx = leg[0] === 'F' ? 1 : -1, sy = leg[1] === 'L' ? 1 : -1;
      const hip = new THREE.Group();
      hip.position.set(sx * L.hip[0], sy * L.hip[1], 0);
      const motor = new THREE.Mesh(new THREE.CylinderGeometry(0.046, 0.046, 0.08, 14), legMat);
      motor.position.set(0, sy * L.thigh_y, 0);
      hip.add(motor);
      const thigh = new THREE.Group();
      thigh.position.set(0, sy * L.thigh_y, 0);
      thigh.add(legLink(L.thigh_length, 0.018, legMat));
      const calf = new THREE.Group();
      calf.position.set(0, 0, -L.thigh_length);
      calf.add(legLink(L.calf_length, 0.012, legMat));
      const foot = new THREE.Mesh(new THREE.SphereGeometry(L.foot_radius, 10, 8), legMat);
      foot.position.set(0, 0, -L.calf_length);
      calf.add(foot);
      thigh.add(calf);
      hip.add(thigh);
      root.add(hip);
      pivots.push(hip, thigh, calf);
    }
  }
  return { root, pivots };
}

// the pose at time t: linear between samples (yaw the short way round); the last after the end
function poseAt(s, t) {
  const n = s.t.length;
  if (t <= s.t[0]) return { k: 0, a: 0 };
  if (t >= s.t[n - 1]) return { k: n - 1, a: 0 };
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (s.t[m] <= t) lo = m; else hi = m; }
  return { k: lo, a: (t - s.t[lo]) / Math.max(s.t[lo + 1] - s.t[lo], 1e-9) };
}
const lerp = (arr, k, a) => (a === 0 ? arr[k] : arr[k] + a * (arr[k + 1] - arr[k]));
function lerpAngle(arr, k, a) {
  if (a === 0) return arr[k];
  const d = Math.atan2(Math.sin(arr[k + 1] - arr[k]), Math.cos(arr[k + 1] - arr[k]));
  return arr[k] + a * d;
}

// --- the page ---

async function main() {
  let world, replay;
  try {
    [world, replay] = await Promise.all([load('world.json'), load('replay.json')]);
  } catch (e) {
    fail(`cannot read the replay (${e.message}). Serve this folder, e.g. python3 -m http.server -d FOLDER, ` +
         'and open http://localhost:8000/ (browsers refuse to read files beside a page opened from file://).');
    return;
  }
  if (world.format !== 'hipan-world/1' || replay.format !== 'hipan-replay/1') {
    fail(`not a hipan viewer folder: world.json is ${world.format}, replay.json is ${replay.format}`);
    return;
  }
  const colors = replay.colors, hf = world.heightfield;
  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setScissorTest(true);
  view.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xeef0f2);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888877, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.4);
  sun.position.set(world.size[0] * 0.3, -world.size[1] * 0.2, 12);
  scene.add(sun);
  scene.add(groundMesh(hf));
  const boxes = boxMeshes(world, colors);
  for (const b of boxes) scene.add(b);

  // the planned path, the start and the goal
  const lift = 0.03;
  if (replay.path.length > 1) {
    const pts = replay.path.map((p) => new THREE.Vector3(p[0], p[1], p[2] + lift));
    scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
                             new THREE.LineDashedMaterial({ color: colors.path, dashSize: 0.2, gapSize: 0.1 }))
      .computeLineDistances());
  }
  const [sx, sy, syaw] = replay.task.start;
  const start = new THREE.Mesh(new THREE.ConeGeometry(0.12, 0.3, 3), new THREE.MeshLambertMaterial({ color: colors.start }));
  start.geometry.rotateZ(-Math.PI / 2);
  start.position.set(sx, sy, groundHeight(hf, sx, sy) + 0.05);
  start.rotation.z = syaw;
  scene.add(start);
  const [gx, gy, gz] = replay.task.goal;
  const goal = new THREE.Mesh(new THREE.CylinderGeometry(0.2, 0.2, 0.04, 24).rotateX(Math.PI / 2),
                              new THREE.MeshLambertMaterial({ color: colors.goal }));
  goal.position.set(gx, gy, gz + 0.02);
  scene.add(goal);
  const pole = new THREE.Mesh(new THREE.CylinderGeometry(0.015, 0.015, 1.0, 8).rotateX(Math.PI / 2),
                              new THREE.MeshLambertMaterial({ color: colors.goal }));
  pole.position.set(gx, gy, gz + 0.5);
  scene.add(pole);

  // the robots, each on a layer of its own (the side-by-side views show one each), and trails
  const robots = replay.runs.map((run, i) => {
    const r = makeRobot(run, replay.robot);
    const s = run.samples;
    const trail = new THREE.Line(new THREE.BufferGeometry().setFromPoints(
      s.t.map((_, k) => new THREE.Vector3(s.x[k], s.y[k], groundHeight(hf, s.x[k], s.y[k]) + lift))),
      new THREE.LineBasicMaterial({ color: run.color }));
    r.root.add(new THREE.Object3D());  // the depth camera's mount: filled below
    scene.add(r.root);
    scene.add(trail);
    r.root.traverse((o) => o.layers.set(i + 1));
    trail.layers.set(i + 1);
    return { ...r, run, trail };
  });
  const duration = Math.max(...replay.runs.map((r) => r.samples.t[r.samples.t.length - 1]), 0.1);

  // the legend and the title
  document.getElementById('title').textContent =
    `${replay.family} (world ${replay.world_seed}), task ${replay.task.id}, run seed ${replay.run_seed}: ` +
    `l = ${replay.task.shortest_path_m.toFixed(1)} m`;
  const legend = document.getElementById('legend');
  const target = document.getElementById('target');
  replay.runs.forEach((run, i) => {
    const d = document.createElement('div');
    d.innerHTML = `<i style="background:${run.color}"></i><b></b><span></span>`;
    d.querySelector('b').textContent = run.label === run.method ? `${run.method} (${run.tier})` : run.label;
    d.querySelector('span').textContent =
      `${run.outcome}, ${run.time_s.toFixed(1)} s, SPL ${(100 * run.spl).toFixed(0)}, ${run.collisions} collisions` +
      (run.samples.joints ? '' : ' · body box (no joints recorded)');
    legend.appendChild(d);
    const o = document.createElement('option');
    o.value = i;
    o.textContent = run.label;
    target.appendChild(o);
  });

  // cameras: orbit over the world, follow behind a robot, and its depth camera's view
  const camera = new THREE.PerspectiveCamera(50, 1, 0.01, 500);
  const cx = world.size[0] / 2, cy = world.size[1] / 2, reach = Math.max(world.size[0], world.size[1]);
  camera.position.set(cx - 0.15 * reach, cy - 0.75 * reach, 0.75 * reach);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(cx, cy, 0);
  controls.update();
  const cam = replay.camera;
  // a three.js camera looks along -z with +y up; the mount looks along +x with +z up
  const mountToCamera = new THREE.Matrix4().makeBasis(new THREE.Vector3(0, -1, 0), new THREE.Vector3(0, 0, 1),
                                                       new THREE.Vector3(-1, 0, 0));

  let t = 0, playing = false, speed = 1;
  const scrub = document.getElementById('scrub'), clock = document.getElementById('clock');
  const play = document.getElementById('play');
  const layoutSel = document.getElementById('layout'), cameraSel = document.getElementById('camera');

  function pose(i) {
    const { root, pivots, run } = robots[i];
    const s = run.samples;
    const { k, a } = poseAt(s, t);
    root.position.set(lerp(s.x, k, a), lerp(s.y, k, a), lerp(s.z, k, a));
    root.rotation.set(lerp(s.roll, k, a), lerp(s.pitch, k, a), lerpAngle(s.yaw, k, a), 'ZYX');
    if (s.joints) {
      const q0 = s.joints[k], q1 = s.joints[Math.min(k + 1, s.joints.length - 1)];
      for (let j = 0; j < pivots.length; ++j) {
        const q = q0[j] + a * (q1[j] - q0[j]);
        if (j % 3 === 0) pivots[j].rotation.x = q; else pivots[j].rotation.y = q;
      }
    }
    root.updateMatrixWorld(true);
  }

  function placeCamera(c, i, mode) {
    const root = robots[i].root;
    if (mode === 'follow') {
      const yaw = root.rotation.z;
      c.position.set(root.position.x - 1.8 * Math.cos(yaw), root.position.y - 1.8 * Math.sin(yaw), root.position.z + 1.1);
      c.up.set(0, 0, 1);
      c.lookAt(root.position.x + 0.5 * Math.cos(yaw), root.position.y + 0.5 * Math.sin(yaw), root.position.z);
      c.fov = 60;
    } else {
      // the depth camera: its mount in the body frame, tilted by its pitch
      const mount = new THREE.Matrix4().compose(new THREE.Vector3(...cam.position),
                                                new THREE.Quaternion().setFromEuler(new THREE.Euler(0, cam.pitch, 0)),
                                                new THREE.Vector3(1, 1, 1));
      const m = root.matrixWorld.clone().multiply(mount).multiply(mountToCamera);
      m.decompose(c.position, c.quaternion, new THREE.Vector3());
      c.fov = cam.vfov_deg;
    }
  }

  function render() {
    for (let i = 0; i < robots.length; ++i) pose(i);
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h, false);
    const side = layoutSel.value === 'side' && robots.length > 1;
    const panes = side ? robots.length : 1;
    const mode = cameraSel.value, who = Number(target.value || 0);
    for (let p = 0; p < panes; ++p) {
      const x = Math.round((p * w) / panes), pw = Math.round(((p + 1) * w) / panes) - x;
      renderer.setViewport(x, 0, pw, h);
      renderer.setScissor(x, 0, pw, h);
      camera.layers.set(0);
      for (let i = 0; i < robots.length; ++i) {
        if (!side || i === p) camera.layers.enable(i + 1);
      }
      const c = mode === 'orbit' ? camera : camera.clone();
      if (mode !== 'orbit') placeCamera(c, side ? p : who, mode);
      c.aspect = pw / h;
      c.updateProjectionMatrix();
      renderer.render(scene, c);
    }
    clock.textContent = `${t.toFixed(1)} / ${duration.toFixed(1)} s`;
    scrub.value = Math.round((1000 * t) / duration);
    hook.frames += 1;
  }

  function setTime(v) {
    t = Math.min(Math.max(v, 0), duration);
    render();
  }

  let last = performance.now();
  function tick(now) {
    const dt = (now - last) / 1000;
    last = now;
    if (playing) {
      t += dt * speed;
      if (t >= duration) { t = duration; playing = false; play.textContent = '▶'; }
    }
    render();
    requestAnimationFrame(tick);
  }

  play.onclick = () => {
    if (!playing && t >= duration) t = 0;
    playing = !playing;
    play.textContent = playing ? '❚❚' : '▶';
  };
  document.getElementById('speed').onchange = (e) => { speed = Number(e.target.value); };
  scrub.oninput = () => { playing = false; play.textContent = '▶'; setTime((scrub.value / 1000) * duration); };
  cameraSel.onchange = () => { controls.enabled = cameraSel.value === 'orbit'; };
  window.addEventListener('keydown', (e) => { if (e.code === 'Space') { e.preventDefault(); play.onclick(); } });

  // the gap under each overhang, on hover
  const tip = document.getElementById('tip'), ray = new THREE.Raycaster(), mouse = new THREE.Vector2();
  renderer.domElement.addEventListener('pointermove', (e) => {
    if (cameraSel.value !== 'orbit' || layoutSel.value === 'side') { tip.style.display = 'none'; return; }
    const rect = renderer.domElement.getBoundingClientRect();
    mouse.set(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
    ray.setFromCamera(mouse, camera);
    const hit = ray.intersectObjects(boxes, false)[0];
    if (!hit) { tip.style.display = 'none'; return; }
    const u = hit.object.userData;
    tip.textContent = u.gap !== null ? `${u.kind}: ${u.gap.toFixed(2)} m gap under it` :
      `${u.kind}: ${u.size.map((v) => v.toFixed(2)).join(' × ')} m`;
    tip.style.left = `${e.clientX + 12}px`;
    tip.style.top = `${e.clientY + 12}px`;
    tip.style.display = 'block';
  });

  // the test hook
  Object.assign(hook, {
    boxCount: () => boxes.length,
    worldBoxCount: world.boxes.length,
    robotCount: () => robots.length,
    duration,
    setTime,
    setLayout: (v) => { layoutSel.value = v; render(); },
    setCamera: (v) => { cameraSel.value = v; cameraSel.onchange(); render(); },
    robotPosition: (i) => robots[i].root.position.toArray(),
    trajectoryEnd: (i) => {
      const s = robots[i].run.samples, n = s.t.length - 1;
      return [s.x[n], s.y[n], s.z[n]];
    },
    // the drawn picture's mean and variance of grey levels (a blank canvas has none)
    canvasStats: () => {
      render();
      const src = renderer.domElement, c = document.createElement('canvas');
      c.width = 200;
      c.height = Math.max(1, Math.round((200 * src.height) / src.width));
      const g = c.getContext('2d');
      g.drawImage(src, 0, 0, c.width, c.height);
      const px = g.getImageData(0, 0, c.width, c.height).data;
      let s = 0, s2 = 0;
      const n = px.length / 4;
      for (let k = 0; k < px.length; k += 4) {
        const v = (px[k] + px[k + 1] + px[k + 2]) / 3;
        s += v;
        s2 += v * v;
      }
      return { mean: s / n, variance: s2 / n - (s / n) * (s / n) };
    },
  });
  window.addEventListener('resize', render);
  render();
  hook.ready = true;
  requestAnimationFrame(tick);
}

main().catch((e) => fail(`viewer: ${e.stack || e}`));
