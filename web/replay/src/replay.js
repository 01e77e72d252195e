// The replay viewer: plays a trial's glTF scene (the simulator's truth) with
// what the robot believed drawn over it (perceived item boxes, planned and
// executed grasp paths) and the behavior tree on a timeline.
//
// Data (inlined by autograsp into the page): window.AUTOGRASP_TRIAL (trial.json
// plus replay_start_s, the sim time of the scene's first key),
// window.AUTOGRASP_GLB (trial.glb, base64), window.AUTOGRASP_IMAGES (name ->
// data URL of the perception steps' pictures).
//
// URL hash (for links and the headless test): #t=SECONDS shows that sim time,
// paused; view=ex,ey,ez,tx,ty,tz,fov sets the camera (eye and target in the
// world frame W of the trial, z up, metres; vertical field of view, degrees).
// When the first frame is drawn, document.title becomes "ready t=<time>".
import * as THREE from 'three';
import {GLTFLoader} from 'three/examples/jsm/loaders/GLTFLoader.js';
import {OrbitControls} from 'three/examples/jsm/controls/OrbitControls.js';

const trial = window.AUTOGRASP_TRIAL;
const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
renderer.setPixelRatio(1);
renderer.setClearColor(0x1e2430);
view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(2, 4, 1);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
const controls = new OrbitControls(camera, renderer.domElement);

// The trial's world W (MuJoCo: z up) under three.js's y-up, as in trial.glb.
const world = new THREE.Group();
world.rotation.x = -Math.PI / 2;
scene.add(world);
const W = (p) => new THREE.Vector3(p[0], p[1], p[2]);
const toThree = (p) => new THREE.Vector3(p[0], p[2], -p[1]);

// ---- What the robot believed ----------------------------------------------------
const believed = trial.believed || {};
for (const item of believed.perceived_items || []) {
  const box = new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(...item.size_m)),
      new THREE.LineBasicMaterial({color: 0xffd000}));
  box.position.copy(W(item.p_B_m));
  box.rotation.z = item.yaw_B_rad || 0;
  world.add(box);
}
function addPath(points, color) {
  if (!points || points.length < 2) return;
  const geometry = new THREE.BufferGeometry().setFromPoints(points.map(W));
  world.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({color})));
}
addPath(believed.planned_grasp_path_B_m, 0x00c8ff);
addPath(believed.executed_grasp_path_B_m, 0xff40ff);

// ---- Panel ----------------------------------------------------------------------
document.getElementById('outcome').innerHTML =
    `<h2>trial ${trial.trial}, seed ${trial.seed}: ` +
    (trial.success ? '<span class="ok">SUCCESS</span>' :
                     `<span class="failed">FAILURE</span></h2><div>${escapeHtml(trial.failure_reason)}</div>`) +
    '</h2>';
const errors = [];
for (const key of ['position_error_mm', 'orientation_error_deg', 'place_error_mm']) {
  const v = (trial.metrics || {})[key];  // a number, or a list of them
  if (v !== undefined) errors.push(`${key}: ${[].concat(v).map((x) => x.toFixed(2)).join(', ')}`);
}
document.getElementById('errors').innerHTML = errors.map(escapeHtml).join('<br>');
const images = window.AUTOGRASP_IMAGES || {};
document.getElementById('images').innerHTML = Object.keys(images).map((name) =>
    `<h2>${escapeHtml(name)}</h2><img alt="${escapeHtml(name)}" src="${images[name]}">`).join('');
function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c]));
}

// ---- Time -----------------------------------------------------------------------
const actions = trial.actions || [];
const t0 = trial.replay_start_s || 0;
let t1 = trial.sim_time_s || 0;
let now = t0, playing = false, speed = 1, mixer = null, clipAction = null;
const scrub = document.getElementById('scrub');
const clock = document.getElementById('clock');
const playButton = document.getElementById('play');

// The action running at time t and the deepest tree node RUNNING then (from
// the tree's status changes).
function activeNode(t) {
  const action = actions.filter((a) => a.start_time_s <= t && t < a.end_time_s).pop();
  return (action ? action.name + ' in ' : '') + runningNode(t);
}
function runningNode(t) {
  const running = new Map();
  let last = '';
  for (const tr of trial.node_transitions || []) {
    if (tr.time_s > t) break;
    if (tr.to === 'RUNNING') running.set(tr.uid, tr.path); else running.delete(tr.uid);
    last = tr.path;
  }
  let deepest = '';
  for (const path of running.values()) if (path.length >= deepest.length) deepest = path;
  return deepest || last;
}

function setTime(t) {
  now = Math.min(Math.max(t, t0), t1);
  if (mixer) {
    // A clamped action pauses at its end: unpause it so that scrubbing back works.
    clipAction.paused = false;
    mixer.setTime(now - t0);
  }
  scrub.value = String(Math.round(1000 * (now - t0) / Math.max(t1 - t0, 1e-9)));
  clock.textContent = `t = ${now.toFixed(2)} s`;
  document.getElementById('active').textContent = 'active: ' + activeNode(now);
  drawTimeline();
}

// The timeline: one row of the actions (green ok, red failed) on sim time,
// the current time as a white line.
const timeline = document.getElementById('timeline');
function drawTimeline() {
  const w = timeline.clientWidth, h = timeline.clientHeight;
  if (timeline.width !== w || timeline.height !== h) {
    timeline.width = w;
    timeline.height = h;
  }
  const g = timeline.getContext('2d');
  g.fillStyle = '#161b24';
  g.fillRect(0, 0, w, h);
  const x = (t) => 10 + (w - 20) * (t - t0) / Math.max(t1 - t0, 1e-9);
  g.font = '11px sans-serif';
  actions.forEach((a, i) => {
    const x0 = x(a.start_time_s), x1 = Math.max(x(a.end_time_s), x0 + 2);
    g.fillStyle = a.status === 'ok' ? '#3a9a4a' : '#c03a3a';
    g.fillRect(x0, 12, x1 - x0 - 1, 40);
    g.fillStyle = '#dde';
    g.save();
    g.translate(x0 + 2, 62 + (i % 3) * 13);
    g.fillText(a.name, 0, 0);
    g.restore();
  });
  g.fillStyle = '#ffffff';
  g.fillRect(x(now) - 1, 4, 3, h - 8);
}

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', () => {
  resize();
  drawTimeline();
});

playButton.onclick = () => {
  playing = !playing;
  if (playing && now >= t1) setTime(t0);
  playButton.textContent = playing ? 'pause' : 'play';
};
document.getElementById('speed').onchange = (e) => {
  speed = Number(e.target.value);
};
scrub.oninput = () => {
  setTime(t0 + (t1 - t0) * Number(scrub.value) / 1000);
};

// ---- The scene ------------------------------------------------------------------
function fromBase64(text) {
  const bytes = atob(text);
  const out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; ++i) out[i] = bytes.charCodeAt(i);
  return out.buffer;
}

const hash = new URLSearchParams(location.hash.slice(1));
new GLTFLoader().parse(fromBase64(window.AUTOGRASP_GLB), '', (gltf) => {
  scene.add(gltf.scene);
  if (gltf.animations.length > 0) {
    mixer = new THREE.AnimationMixer(gltf.scene);
    const clip = gltf.animations[0];
    // Played once and held at its end (repeating would wrap the last key to the first).
    clipAction = mixer.clipAction(clip);
    clipAction.setLoop(THREE.LoopOnce, 1);
    clipAction.clampWhenFinished = true;
    clipAction.play();
    t1 = Math.max(t1, t0 + clip.duration);
  }
  resize();
  const v = (hash.get('view') || '').split(',').map(Number);
  if (v.length === 7 && v.every(Number.isFinite)) {
    camera.position.copy(toThree(v.slice(0, 3)));
    controls.target.copy(toThree(v.slice(3, 6)));
    camera.fov = v[6];
    camera.updateProjectionMatrix();
  } else {
    // Across the table from the robot, above it, 2 m from the perceived
    // items' centre (else the scene's): the view of the trial's video.
    const items = believed.perceived_items || [];
    const centre = items.length > 0 ?
        items.reduce((c, it) => c.add(toThree(it.p_B_m)), new THREE.Vector3()).divideScalar(items.length) :
        new THREE.Box3().setFromObject(gltf.scene).getCenter(new THREE.Vector3());
    controls.target.copy(centre);
    camera.position.copy(centre).add(toThree([0.75, -0.433, 0.5]).multiplyScalar(2.0));
  }
  camera.lookAt(controls.target);
  controls.update();
  setTime(hash.has('t') ? Number(hash.get('t')) : t0);
  renderer.render(scene, camera);
  document.title = `ready t=${now.toFixed(2)}`;
  let last = performance.now();
  renderer.setAnimationLoop(() => {
    const wall = performance.now();
    if (playing) {
      setTime(now + speed * (wall - last) / 1000);
      if (now >= t1) {
        playing = false;
        playButton.textContent = 'play';
      }
    }
    last = wall;
    controls.update();
    renderer.render(scene, camera);
  });
}, (error) => {
  document.title = 'error';
  document.getElementById('outcome').textContent = 'trial.glb does not load: ' + error;
});
