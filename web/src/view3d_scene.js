// The 3-D scene of a 3-D map (three.js from npm, see package.json; loaded by view3d.js): its bounds, obstacles,
// start and goal, the trees and the trajectory, with orbit controls. World z is up.
// Rendering is on demand (a change of the picture or of the camera), not a loop, so an idle
// studio costs nothing.
import * as THREE from 'three';
import { OrbitControls } from '../vendor/OrbitControls.js';
import { api } from './api.js';
import { rampCss } from './colour.js';
import { plannerColour } from './compare.js';

// The 2-D view's tree colours (render.js), given as opaque here and faded by the material.
const TREE_COLOURS = { forward: 0x1f77b4, backward: 0xff7f0e };
// Both sides: a mesh file's winding is not checked, and the far walls give a box its depth.
const OBSTACLE = { color: 0x6b6b78, transparent: true, opacity: 0.45, depthWrite: false, side: THREE.DoubleSide };
const FLOATS_PER_SEGMENT = 6;
const ASPECT = 0.7;  // height / width, as style.css has it

// Fills in a view made by view3d.js's makeView3d, once.
export function initView3d(view) {
  if (view.initialised) return view;
  view.initialised = true;
  const { el } = view;
  Object.assign(view, { renderer: null, trees: new Map(), trajectory: null, trajectorySource: null, frames: 0, ready: false });
  let renderer;
  try {
    // preserveDrawingBuffer: the picture stays readable after it is shown (PNG export, tests).
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    el.textContent = `no 3-D view: WebGL is not available here (${e.message})`;
    return view;
  }
  renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
  renderer.setSize(800, 800 * ASPECT, false);  // CSS sizes the canvas; resize() follows it
  renderer.setClearColor(0xffffff);
  el.append(renderer.domElement);
  renderer.domElement.setAttribute('aria-label', '3-D map, trees and trajectory (drag to orbit, wheel to zoom)');
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(0.4, -0.6, 1);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(45, 1 / ASPECT, 0.01, 1000);
  camera.up.set(0, 0, 1);  // before the controls, which orbit about `up`
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.addEventListener('change', () => render(view));
  const map = new THREE.Group(), markers = new THREE.Group(), overlay = new THREE.Group();
  scene.add(map, markers, overlay);
  Object.assign(view, { renderer, scene, camera, controls, map, markers, overlay });
  // Read-only numbers for tests and for a look from the console.
  window.__bowcView3d = Object.freeze({ stats: () => stats(view) });
  new ResizeObserver(() => resize(view)).observe(el);
  return view;
}

// The drawing buffer follows the width the page gives the view (0 while hidden).
function resize(view) {
  const w = view.el.clientWidth;
  if (!w || w === view.width) return;
  view.width = w;
  view.renderer.setSize(w, Math.round(w * ASPECT), false);
  render(view);
}

function stats(view) {
  let segments = 0;
  for (const t of view.trees.values()) segments += t.count;
  return { visible: !view.el.hidden, ready: view.ready, frames: view.frames, obstacles: view.map?.userData.obstacles ?? 0,
           meshes: view.map?.userData.meshes ?? 0, trees: view.trees.size, treeSegments: segments,
           trajectoryPoints: view.trajectory?.userData.points ?? 0 };
}

function render(view) {
  if (!view.renderer || view.el.hidden) return;
  view.renderer.render(view.scene, view.camera);
  view.frames++;
}

function clearGroup(g) {
  for (const o of [...g.children]) {
    g.remove(o);
    o.traverse((x) => { x.geometry?.dispose(); x.material?.dispose(); });
  }
}

// Shown for 3-D maps only. Mesh obstacles come from the server as triangles.
export async function setMap3d(view, info) {
  const is3d = info?.dimension === 3;
  view.el.hidden = !is3d;
  const token = (view.mapToken = (view.mapToken ?? 0) + 1);  // a slower earlier call stops short
  if (!view.renderer || !is3d) return;
  view.ready = false;
  clearGroup(view.map);
  clearTrees(view);
  const b = info.bounds, lo = new THREE.Vector3(...b.min), hi = new THREE.Vector3(...b.max);
  const size = hi.clone().sub(lo), centre = lo.clone().add(hi).multiplyScalar(0.5);
  view.scale = size.length();
  const box = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(size.x, size.y, size.z)),
                                     new THREE.LineBasicMaterial({ color: 0x333333 }));
  box.position.copy(centre);
  const floor = new THREE.GridHelper(Math.max(size.x, size.y), Math.round(Math.max(size.x, size.y)), 0xbbbbbb, 0xe2e2e2);
  floor.rotation.x = Math.PI / 2;  // the helper lies in x-z; the floor is x-y
  floor.position.set(centre.x, centre.y, lo.z);
  view.map.add(box, floor);
  const obstacles = info.map?.obstacles ?? [];
  const material = new THREE.MeshLambertMaterial(OBSTACLE);
  const edges = new THREE.LineBasicMaterial({ color: 0x44444f, transparent: true, opacity: 0.6 });
  let meshes = 0;
  const shapes = await Promise.all(obstacles.map(async (o, i) => {
    if (o.type === 'box') {
      const d = o.max.map((v, k) => v - o.min[k]);
      const g = new THREE.BoxGeometry(...d);
      g.translate(...o.min.map((v, k) => v + d[k] / 2));
      return g;
    }
    if (o.type === 'sphere') return new THREE.SphereGeometry(o.radius, 24, 16).translate(...o.center);
    if (o.type !== 'mesh') return null;
    const m = await api.mesh(info.name, i);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(m.positions, 3));
    g.computeVertexNormals();
    meshes++;
    return g;
  }));
  if (token !== view.mapToken) return;  // another map was chosen meanwhile
  for (const g of shapes.filter(Boolean)) {
    view.map.add(new THREE.Mesh(g, material));
    // Outlines only where faces meet at an angle: a sphere's or a mesh pillar's facets stay quiet.
    view.map.add(new THREE.LineSegments(new THREE.EdgesGeometry(g, 30), edges));
  }
  view.map.userData = { obstacles: shapes.filter(Boolean).length, meshes };
  // From the south-west corner, above: the whole volume in sight.
  const d = view.scale;
  view.camera.near = d / 500;
  view.camera.far = d * 20;
  view.camera.position.copy(centre).addScaledVector(new THREE.Vector3(-0.45, -0.75, 0.6).normalize(), 1.1 * d);
  view.camera.updateProjectionMatrix();
  view.controls.target.copy(centre);
  view.controls.update();
  view.ready = true;
  render(view);
}

// A tree is one LineSegments whose buffer grows by doubling; new edges are appended and only
// their range is uploaded, so a live run costs what it adds, not what it has.
function treeObject(view, worker, direction) {
  let t = view.trees.get(worker);
  if (!t) {
    const material = new THREE.LineBasicMaterial({ color: TREE_COLOURS[direction] ?? 0x888888, transparent: true, opacity: 0.8 });
    t = { lines: new THREE.LineSegments(new THREE.BufferGeometry(), material), count: 0, capacity: 0, used: 0, last: null };
    t.lines.frustumCulled = false;  // the bounding sphere would go stale as the tree grows
    view.overlay.add(t.lines);
    view.trees.set(worker, t);
  }
  return t;
}

function grow(t, segments) {
  if (segments <= t.capacity) return;
  const capacity = Math.max(1024, 2 ** Math.ceil(Math.log2(segments)));
  const data = new Float32Array(capacity * FLOATS_PER_SEGMENT);
  if (t.count) data.set(t.lines.geometry.attributes.position.array.subarray(0, t.count * FLOATS_PER_SEGMENT));
  t.lines.geometry.dispose();
  t.lines.geometry = new THREE.BufferGeometry();
  const attr = new THREE.BufferAttribute(data, 3).setUsage(THREE.DynamicDrawUsage);
  t.lines.geometry.setAttribute('position', attr);
  t.capacity = capacity;
  t.fresh = true;  // a new buffer: upload all of it
}

function updateTree(view, worker, tree) {
  const t = treeObject(view, worker, tree.direction);
  t.lines.material.color.set(TREE_COLOURS[tree.direction] ?? 0x888888);  // a worker's direction may differ run to run
  // Edges are the events' own objects, so the tree goes on where it stopped while its last
  // edge is still there (live, or replaying forward); otherwise (another run, the timeline
  // moved back) it starts over.
  const e = tree.edges;
  let changed = false;
  if (e.length < t.used || (t.used && e[t.used - 1] !== t.last)) {
    Object.assign(t, { used: 0, count: 0 });
    t.lines.geometry.setDrawRange(0, 0);
    changed = true;
  }
  if (t.used === e.length) return changed;
  let segments = t.count;
  for (let i = t.used; i < e.length; i++) segments += e[i].points.length;
  grow(t, segments);
  const attr = t.lines.geometry.attributes.position, a = attr.array, first = t.count;
  let k = t.count * FLOATS_PER_SEGMENT;
  for (let i = t.used; i < e.length; i++) {
    // Each edge is a chain of positions hanging from the node at `from`.
    let p = e[i].from;
    for (const q of e[i].points) {
      a[k++] = p[0]; a[k++] = p[1]; a[k++] = p[2] ?? 0;
      a[k++] = q[0]; a[k++] = q[1]; a[k++] = q[2] ?? 0;
      p = q;
    }
  }
  t.count = segments;
  t.used = e.length;
  t.last = e[e.length - 1];
  if (!t.fresh) attr.addUpdateRange(first * FLOATS_PER_SEGMENT, (segments - first) * FLOATS_PER_SEGMENT);
  t.fresh = false;
  attr.needsUpdate = true;
  t.lines.geometry.setDrawRange(0, segments * 2);
  return true;
}

function clearTrees(view) {
  for (const t of view.trees.values()) {
    view.overlay.remove(t.lines);
    t.lines.geometry.dispose();
    t.lines.material.dispose();
  }
  view.trees.clear();
}

// The returned trajectory as a tube coloured by speed (WebGL draws lines one pixel wide).
function trajectoryTube(view, traj) {
  // Repeated positions (hovering) would leave the tube's frames without a tangent.
  const pts = [], speeds = [];
  for (const s of traj.states) {
    const p = new THREE.Vector3(s[0], s[1], s[2]);
    if (pts.length && p.distanceTo(pts[pts.length - 1]) < 1e-6) continue;
    pts.push(p);
    speeds.push(Math.hypot(s[4], s[5], s[6]));
  }
  if (pts.length < 2) return polyline(traj.states, 0x111111);
  const vmax = Math.max(1e-9, ...speeds);
  const curve = new THREE.CatmullRomCurve3(pts, false, 'centripetal');
  const n = Math.min(2000, 3 * (pts.length - 1)), radial = 8;
  const geometry = new THREE.TubeGeometry(curve, n, Math.max(0.03, view.scale * 0.004), radial, false);
  // The tube's rings are evenly spaced by arc length: find each ring's state by the same measure.
  const along = [0];
  for (let i = 1; i < pts.length; i++) along.push(along[i - 1] + pts[i].distanceTo(pts[i - 1]));
  const total = along[along.length - 1] || 1, colours = [], c = new THREE.Color();
  let j = 0;
  for (let ring = 0; ring <= n; ring++) {
    const s = (ring / n) * total;
    while (j + 1 < along.length - 1 && along[j + 1] < s) j++;
    c.setStyle(rampCss(speeds[j] / vmax));
    for (let r = 0; r <= radial; r++) colours.push(c.r, c.g, c.b);
  }
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
  const tube = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ vertexColors: true }));
  tube.userData.points = pts.length;
  return tube;
}

function polyline(points, colour) {
  const g = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2] ?? 0)));
  return new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour }));
}

function updateTrajectory(view, run, comparison) {
  const traj = run?.done?.trajectory;
  const source = traj?.states?.length > 1 ? traj : run?.solution ?? comparison ?? null;
  if (source === view.trajectorySource) return false;
  view.trajectorySource = source;
  if (view.trajectory) {
    view.overlay.remove(view.trajectory);
    view.trajectory.traverse((x) => { x.geometry?.dispose(); x.material?.dispose(); });
    view.trajectory = null;
  }
  if (!source) return true;
  if (source === traj) view.trajectory = trajectoryTube(view, traj);
  else if (source === comparison) {
    // Each planner's trajectory in its colour, as in the 2-D view.
    view.trajectory = new THREE.Group();
    comparison.results.forEach((r) => {
      if (r.traj?.solved) view.trajectory.add(polyline(r.traj.states, plannerColour(r.planner)));
    });
  } else view.trajectory = polyline(source, 0x111111);  // the solution's positions, before the final answer
  view.overlay.add(view.trajectory);
  return true;
}

function updateMarkers(view, scenario) {
  const key = JSON.stringify([scenario.start, scenario.goal, scenario.robotRadius, scenario.goalRadiusShown]);
  if (key === view.markersKey) return false;
  view.markersKey = key;
  clearGroup(view.markers);
  const r = Math.max(0.05, scenario.robotRadius ?? 0.2);
  if (scenario.start?.length >= 3) {
    const [x, y, z, yaw = 0] = scenario.start;
    const ball = new THREE.Mesh(new THREE.SphereGeometry(r, 20, 14), new THREE.MeshLambertMaterial({ color: 0x2ca02c }));
    ball.position.set(x, y, z);
    const heading = new THREE.ArrowHelper(new THREE.Vector3(Math.cos(yaw), Math.sin(yaw), 0), ball.position, 3 * r, 0x145214);
    view.markers.add(ball, heading);
  }
  if (scenario.goal?.length >= 3) {
    const goal = new THREE.Mesh(new THREE.SphereGeometry(Math.max(0.05, scenario.goalRadiusShown ?? 0.3), 20, 14),
                                new THREE.MeshLambertMaterial({ color: 0xd62728, transparent: true, opacity: 0.6, depthWrite: false }));
    goal.position.set(...scenario.goal.slice(0, 3));
    view.markers.add(goal);
  }
  return true;
}

// Called with what the 2-D view draws (main.js scheduleDraw): brings the scene up to date and
// shows it, only when something in it changed (the 2-D view redraws for its animations too).
export function draw3d(view, scenario, run, comparison = null) {
  if (!view.renderer || view.el.hidden || !view.ready) return;
  let changed = updateMarkers(view, scenario);
  const workers = run ? run.trees : new Map();
  for (const [w, t] of view.trees) {
    if (workers.has(w)) continue;
    view.overlay.remove(t.lines);
    t.lines.geometry.dispose();
    t.lines.material.dispose();
    view.trees.delete(w);
    changed = true;
  }
  for (const [w, tree] of workers) changed = updateTree(view, w, tree) || changed;
  changed = updateTrajectory(view, run, comparison) || changed;
  if (changed) render(view);
}
