// The bondsim browser viewer: connects to /ws, builds the scene from the first two
// messages and draws every pose the server pushes (live) or that it asks for (replay).
//
// URL parameters, with the meaning of `bondsim-visual render`'s options
// (docs/rendering.md): azimuth, elevation (degrees), distance (mm), target (x,y,z mm),
// fov (degrees), grid (1 or 0), background (r,g,b each 0..1); t, the replay time (s);
// ui=0 hides every overlay; token, when the server needs one.
// window.bondsimReady turns true once the frame of the requested state is drawn (live:
// the current pose; replay: the pose at t).  window.bondsimView has the counters.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { messageKind, decodeGeometry, decodePose, GEOMETRY_MESSAGE, POSE_MESSAGE } from './messages.js';
import { frameCamera, clipPlanes } from './framing.js';
import { bodyMaterial } from './shading.js';
import { Markers, ReplayControls, showText, showStatus } from './overlays.js';

THREE.ColorManagement.enabled = false;

const params = new URLSearchParams(location.search);
function numberParam(name) {
  if (!params.has(name)) return undefined;
  const v = Number(params.get(name));
  if (!Number.isFinite(v)) throw new Error(`URL parameter ${name}=${params.get(name)}, expected a number`);
  return v;
}
function vectorParam(name) {
  if (!params.has(name)) return undefined;
  const v = params.get(name).split(',').map(Number);
  if (v.length !== 3 || !v.every(Number.isFinite))
    throw new Error(`URL parameter ${name}=${params.get(name)}, expected three numbers x,y,z`);
  return v;
}

const view = {
  ready: false, connected: false, ended: false, closeCode: undefined, closeReason: '',
  posesReceived: 0, posesDrawn: 0, t: undefined, q: [], states: 0, session: 0, contacts: 0,
  delays: [],                 // ms from each drawn pose's STATE (live) to its drawing
  poseBytes: 0,               // the last pose message's size
  firstPoseMs: undefined, lastPoseMs: undefined,  // performance.now() at the first and last pose
};
window.bondsimView = view;
window.bondsimReady = false;

const ui = params.get('ui') !== '0';
if (!ui) document.body.classList.add('no-ui');

const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(30, 1, 1, 10);
const controls = new OrbitControls(camera, canvas);

let description, bodies = [], markers, replay, framing;
let latest, drawnPose, dirty = false, requestedT, inFlight = false, wantT;

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  dirty = true;
}

function setUpCamera() {
  const options = {
    azimuth: numberParam('azimuth') ?? description.camera.azimuth,
    elevation: numberParam('elevation') ?? description.camera.elevation,
    distance: numberParam('distance') ?? description.camera.distance ?? undefined,
    target: vectorParam('target') ?? description.camera.target ?? undefined,
    fov: numberParam('fov') ?? description.camera.fov,
  };
  framing = { center: description.framing.center, radius: description.framing.radius };
  const c = frameCamera(framing, options, canvas.clientWidth / canvas.clientHeight);
  camera.fov = c.fov;
  camera.near = c.near;
  camera.far = c.far;
  camera.position.set(...c.eye);
  // OrbitControls turns about the world's y; for any view not straight up or down the
  // renderer's up vector gives the same view as +y.
  camera.up.set(...(Math.abs(Math.cos((options.elevation * Math.PI) / 180)) > 1e-9 ? [0, 1, 0] : c.up));
  camera.lookAt(...c.target);
  controls.target.set(...c.target);
  controls.update();
  camera.updateProjectionMatrix();
  framing.reach = c.reach;
  controls.addEventListener('change', () => {
    const p = clipPlanes(camera.position.distanceTo(controls.target),
                         framing.reach + controls.target.distanceTo(new THREE.Vector3(...c.target)));
    camera.near = p.near;
    camera.far = p.far;
    camera.updateProjectionMatrix();
    dirty = true;
  });
}

function buildScene(geometry) {
  const bg = vectorParam('background') ?? description.background;
  renderer.setClearColor(new THREE.Color(...bg), 1);
  bodies = description.bodies.map((b, i) => {
    const g = geometry.bodies[i];
    if (!g) return null;
    const mesh = new THREE.BufferGeometry();
    mesh.setAttribute('position', new THREE.BufferAttribute(g.positions, 3));
    mesh.setAttribute('normal', new THREE.BufferAttribute(g.normals, 3));
    mesh.setIndex(new THREE.BufferAttribute(g.indices, 1));
    const m = new THREE.Mesh(mesh, bodyMaterial(b.color));
    m.matrixAutoUpdate = false;
    m.frustumCulled = false; // placed by its matrix alone
    scene.add(m);
    return m;
  });
  const gridShown = params.has('grid') ? params.get('grid') !== '0' : description.grid.shown;
  if (gridShown && geometry.grid.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(geometry.grid, 3));
    scene.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: new THREE.Color(...description.grid.color) })));
  }
  markers = new Markers(scene, description, description.framing.radius);
  markers.setVisible(ui);
  resize();
  setUpCamera();
  if (description.mode === 'replay') {
    const { begin, end } = description.replay;
    replay = new ReplayControls(begin, end, askFor);
    requestedT = Math.min(Math.max(numberParam('t') ?? begin, begin), end);
    replay.show(requestedT);
    askFor(requestedT);
  }
}

function askFor(t) {
  wantT = t;
  if (inFlight || !socket || socket.readyState !== WebSocket.OPEN) return;
  inFlight = true;
  socket.send(JSON.stringify({ t }));
  wantT = undefined;
}

function applyPose(pose) {
  pose.bodies.forEach((m, i) => {
    const b = bodies[i];
    if (!b) return;
    b.matrix.set(m[0], m[3], m[6], m[9], m[1], m[4], m[7], m[10], m[2], m[5], m[8], m[11], 0, 0, 0, 1);
    b.matrixWorldNeedsUpdate = true;
  });
  markers.update(pose);
}

function draw(now) {
  requestAnimationFrame(draw);
  if (replay) replay.frame(now);
  if (!description || !dirty) return;
  dirty = false;
  renderer.render(scene, camera);
  if (!latest || latest === drawnPose) return; // a camera move: no new pose
  drawnPose = latest;
  ++view.posesDrawn;
  if (Number.isFinite(latest.publishedMs)) {
    view.delays.push(performance.timeOrigin + performance.now() - latest.publishedMs);
    if (view.delays.length > 100000) view.delays.shift();
  }
  if (ui) showText(description, latest, view.posesDrawn);
  if (!window.bondsimReady && (description.mode === 'live' || latest.t === requestedT)) {
    view.ready = true;
    window.bondsimReady = true;
  }
}

function onPose(buffer) {
  const pose = decodePose(buffer);
  ++view.posesReceived;
  view.poseBytes = buffer.byteLength;
  view.lastPoseMs = performance.now();
  view.firstPoseMs ??= view.lastPoseMs;
  view.t = pose.t;
  view.q = pose.q;
  view.states = pose.states;
  view.contacts = pose.contacts.length;
  view.session = pose.session;
  latest = pose;
  applyPose(pose);
  dirty = true;
  if (replay) {
    inFlight = false;
    if (wantT !== undefined) askFor(wantT);
  }
}

let socket;
function connect() {
  const token = params.get('token');
  socket = new WebSocket(`ws://${location.host}/ws${token ? `?token=${encodeURIComponent(token)}` : ''}`);
  socket.binaryType = 'arraybuffer';
  socket.onopen = () => { view.connected = true; showStatus('connected'); };
  socket.onmessage = (e) => {
    if (typeof e.data === 'string') {
      description = JSON.parse(e.data);
      return;
    }
    const kind = messageKind(e.data);
    if (kind === GEOMETRY_MESSAGE) buildScene(decodeGeometry(e.data, description));
    else if (kind === POSE_MESSAGE) onPose(e.data);
  };
  socket.onclose = (e) => {
    view.connected = false;
    view.ended = true;
    view.closeCode = e.code;
    view.closeReason = e.reason;
    showStatus(e.code === 1000 ? `ended: ${e.reason || 'closed'}` : `disconnected (${e.code}${e.reason ? ': ' + e.reason : ''})`);
  };
}

window.addEventListener('resize', () => { if (description) resize(); });
connect();
requestAnimationFrame(draw);
