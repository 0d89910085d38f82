// spica view: the growing ear (ear.glb) with a time slider, organ toggles and picking, and the traits
// chart (traits.csv); or a plot (plot.glb, plot.json): every culm an instance of shared meshes, picking
// naming the plant, culm and organ; or a `spica synth` dataset (dataset.js): its images with their labels.
// Served by `spica view`; everything is local (no CDN).
//
// For automation the page exposes window.spicaViewer = { ready, setFrame(i), state(), pick(x, y), instances() };
// for a dataset pick(x, y) gives the COCO records at that pixel and show(name) opens another image.
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { openDataset } from "./dataset.js";
import "./style.css";

const $ = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";
const BACKGROUND = 0xdfe2e5;
const PLAY_FPS = 12;
const TRAITS = [  // column, label, colour
  ["spike_length_mm", "spike length (mm)", "#3b6db3"],
  ["n_grains", "grains", "#b8860b"],
  ["grain_length_mm", "grain length (mm)", "#2e8b57"],
  ["grain_volume_mm3", "grain volume (mm³)", "#a0522d"],
];
const STAGE_COLOURS = { heading: "#dfe8d0", anthesis: "#f1efc8", milk: "#f4e6c4", dough: "#efd9b0", maturity: "#e6cf9e" };
// ear.glb is in glTF's frame: metres, +Y up (the root node turns spica's +z up and scales its millimetres)
const MM_PER_UNIT = 1000;

// ---------------------------------------------------------------- renderer, camera, lights
const canvas = $("canvas");
// Multisampling costs a software rasterizer (SwiftShader, llvmpipe) half its frame rate; GPUs keep it.
function softwareRenderer() {
  try {
    const gl = document.createElement("canvas").getContext("webgl2");
    if (!gl) return false;
    let name = String(gl.getParameter(gl.RENDERER));
    if (/^WebKit/.test(name)) {  // masked (Chromium, Safari): ask for the real name
      const info = gl.getExtension("WEBGL_debug_renderer_info");
      if (info) name = String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL));
    }
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(name);
  } catch {
    return false;
  }
}
const software = softwareRenderer();
const renderer = new THREE.WebGLRenderer({ canvas, antialias: !software, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(BACKGROUND);
const camera = new THREE.PerspectiveCamera(30, 1, 0.001, 10);  // three.js's +Y up, as glTF's
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f94, 2.2));
const key = new THREE.DirectionalLight(0xffffff, 1.6);
const fill = new THREE.DirectionalLight(0xffffff, 0.6);
scene.add(key, fill, key.target, fill.target);

let dirty = true;
const requestRender = () => { dirty = true; };
controls.addEventListener("change", requestRender);

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas.parentElement;
  if (w === 0 || h === 0) return;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  requestRender();
}
new ResizeObserver(resize).observe(canvas.parentElement);

// ---------------------------------------------------------------- the loaded run
let run = null;  // { kind, gltf, root, mixer, meshes, nFrames, fps, duration, thermal, zadoks, stages, traits, colourTracks, keyFrames }
let frame = 0;
let playing = null;
let firstDraw = null;  // resolves the current load's promise after its first render

function onFrameDrawn() {
  if (firstDraw) { const done = firstDraw; firstDraw = null; done(); }
}

function loop() {
  if (dirty) {
    dirty = false;
    renderer.render(scene, camera);
    if (run) onFrameDrawn();
  }
  requestAnimationFrame(loop);
}
requestAnimationFrame(loop);

function parseCsv(text) {
  const [head, ...lines] = text.trim().split(/\r?\n/);
  const names = head.split(",");
  const columns = Object.fromEntries(names.map((name) => [name, []]));
  for (const line of lines) {
    const cells = line.split(",");
    names.forEach((name, i) => {
      const cell = cells[i] ?? "";
      columns[name].push(name === "stage" ? cell : (cell === "" ? NaN : Number(cell)));
    });
  }
  return columns;
}

// Colours animated through KHR_animation_pointer (three.js core does not apply them): evaluate the
// material tracks ourselves, linear between keys as the file says.
async function colourTracks(gltf) {
  const parser = gltf.parser;
  const json = parser.json;
  const materialsByIndex = new Map();
  gltf.scene.traverse((object) => {
    if (!object.isMesh) return;
    const index = parser.associations.get(object.material)?.materials;
    if (index === undefined) return;
    if (!materialsByIndex.has(index)) materialsByIndex.set(index, new Set());
    materialsByIndex.get(index).add(object.material);
  });
  const tracks = [];
  for (const animation of json.animations ?? []) {
    for (const channel of animation.channels) {
      const pointer = channel.target.extensions?.KHR_animation_pointer?.pointer;
      const match = pointer && /^\/materials\/(\d+)\/pbrMetallicRoughness\/baseColorFactor$/.exec(pointer);
      if (!match) continue;
      const sampler = animation.samplers[channel.sampler];
      const [input, output] = await Promise.all([parser.getDependency("accessor", sampler.input),
        parser.getDependency("accessor", sampler.output)]);
      tracks.push({ materials: [...(materialsByIndex.get(Number(match[1])) ?? [])], times: input.array,
        values: output.array, step: sampler.interpolation === "STEP" });
    }
  }
  return tracks;
}

function applyColours(time) {
  for (const track of run.colourTracks) {
    const { times, values } = track;
    let i = 0;
    while (i < times.length - 1 && times[i + 1] <= time) i++;
    const next = Math.min(i + 1, times.length - 1);
    const span = times[next] - times[i];
    const w = track.step || span <= 0 ? 0 : Math.min(Math.max((time - times[i]) / span, 0), 1);
    const rgb = [0, 1, 2].map((c) => values[4 * i + c] * (1 - w) + values[4 * next + c] * w);
    for (const material of track.materials) material.color.setRGB(...rgb, THREE.LinearSRGBColorSpace);
  }
}

// three.js sizes a morphed mesh as if its weights summed to at most 1; spica's quantized targets
// are increments that add up, so measure each organ at every keyframe (for picking and culling).
function measureBounds(meshes, mixer, keyTimes) {
  const boxes = meshes.map(() => new THREE.Box3());
  const point = new THREE.Vector3();
  for (const time of keyTimes) {
    mixer.setTime(time);
    meshes.forEach((mesh, m) => {
      for (let i = 0, n = mesh.geometry.attributes.position.count; i < n; i++) {
        boxes[m].expandByPoint(mesh.getVertexPosition(i, point));
      }
    });
  }
  meshes.forEach((mesh, m) => {
    mesh.geometry.boundingBox = boxes[m];
    mesh.geometry.boundingSphere = boxes[m].getBoundingSphere(new THREE.Sphere());
  });
}

function frameBox(frames, meshes) {
  const box = new THREE.Box3();
  for (const f of frames) {
    showFrame(f);
    run.root.updateMatrixWorld(true);
    for (const mesh of meshes) if (worldScale(mesh) > 1e-3) box.expandByObject(mesh, true);
  }
  return box;
}

// the spike (florets, glumes, awns, rachis) fills the view; the peduncle and leaf may run out of it
const FRAMED_OUT = new Set(["peduncle", "leaf"]);
function frameCamera() {
  const spike = run.meshes.filter((mesh) => !FRAMED_OUT.has(organOf(mesh).organ_type));
  const box = frameBox([0, run.nFrames - 1], spike.length ? spike : run.meshes);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3());
  const fov = THREE.MathUtils.degToRad(camera.fov);
  const across = Math.max(size.x, size.z);  // the ear stands along +Y; x and z are horizontal
  const distance = 1.15 * Math.max(size.y / 2 / Math.tan(fov / 2),
    across / 2 / Math.tan(fov / 2) / Math.max(camera.aspect, 1e-3)) + across / 2;
  // look at the broad face: along the thinner of the two horizontal axes, a little from above
  const direction = size.x <= size.z ? new THREE.Vector3(1, 0.12, 0.25) : new THREE.Vector3(-0.25, 0.12, 1);
  camera.position.copy(centre).addScaledVector(direction.normalize(), distance);
  camera.near = distance / 100;
  camera.far = distance * 10;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
  key.position.copy(centre).add(new THREE.Vector3(distance, distance, distance));  // upper front right
  fill.position.copy(centre).add(new THREE.Vector3(-distance, -distance * 0.3, -distance * 0.5));
  key.target.position.copy(centre);
  fill.target.position.copy(centre);
}

const scratch = new THREE.Vector3();
function worldScale(object) {
  object.getWorldScale(scratch);
  return scratch.x / run.rootScale;
}

function frameTime(f) {
  // a plot's animation has a key per keyframe (run.keyFrames, plot frames): frame f sits between two keys
  let key = f;
  if (run.keyFrames) {
    const keys = run.keyFrames;
    let i = 0;
    while (i < keys.length - 2 && keys[i + 1] <= f) i++;
    const span = keys[i + 1] - keys[i];
    key = keys.length < 2 || span <= 0 ? 0 : i + Math.min(Math.max((f - keys[i]) / span, 0), 1);
  }
  // LoopRepeat wraps at the clip's end: stay just inside it
  return Math.min(key / run.fps, run.duration * (1 - 1e-6));
}

function showFrame(f) {
  const time = frameTime(f);
  run.mixer.setTime(time);
  applyColours(time);
}

function stageOf(f) {
  const stage = run.traits?.stage?.[f];
  if (stage) return stage;
  let name = "";
  for (const [stageName, start] of Object.entries(run.stageFrames).sort((a, b) => a[1] - b[1])) {
    if (f >= start) name = stageName;
  }
  return name;
}

function setFrame(i) {
  if (!run) throw new Error("no run loaded yet");
  const f = Math.max(0, Math.min(run.nFrames - 1, Math.round(Number(i))));
  frame = f;
  showFrame(f);
  $("time").value = String(f);
  $("frame").textContent = `frame ${f + 1}/${run.nFrames}`;
  $("tt").textContent = run.thermal[f].toFixed(0);
  $("zadoks").textContent = run.zadoks[f].toFixed(0);
  $("stage").textContent = stageOf(f);
  updateCursor();
  if (pickedMesh) showPicked(pickedMesh);
  requestRender();
  return f;
}

function state() {
  if (!run) return null;
  return { kind: run.kind, frame, n_frames: run.nFrames, thermal_time: run.thermal[frame], zadoks: run.zadoks[frame],
    stage: stageOf(frame) };
}

// ---------------------------------------------------------------- picking
const raycaster = new THREE.Raycaster();
function meshAt(x, y) {
  if (!run) return null;
  const rect = canvas.getBoundingClientRect();
  if (x < rect.left || x > rect.right || y < rect.top || y > rect.bottom) return null;
  const ndc = new THREE.Vector2(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  run.root.updateMatrixWorld(true);
  const candidates = run.meshes.filter((mesh) => mesh.visible && worldScale(mesh) > 1e-3);
  const hit = raycaster.intersectObjects(candidates, false)[0];
  return hit ? hit.object : null;
}

function organOf(mesh) {
  return mesh.userData.name ? mesh.userData : mesh.parent.userData;
}

function pick(x, y) {
  if (run?.kind === "plot") return plotPick(plotHit(x, y));
  const mesh = meshAt(x, y);
  if (!mesh) return null;
  const organ = organOf(mesh);
  return { name: organ.name, type: organ.organ_type };
}

let pickedMesh = null;
// length and width of an organ as drawn now, independent of how the ear is turned: the two
// farthest vertices (a double sweep) give the length, twice the farthest vertex from their line the width
function extentAt(mesh) {
  const points = [];
  for (let i = 0, n = mesh.geometry.attributes.position.count; i < n; i++) {
    points.push(mesh.getVertexPosition(i, new THREE.Vector3()).applyMatrix4(mesh.matrixWorld));
  }
  if (points.length < 2) return [0, 0];
  const centre = points.reduce((sum, point) => sum.add(point), new THREE.Vector3()).divideScalar(points.length);
  const farthest = (from) => points.reduce((best, point) => (point.distanceTo(from) > best.distanceTo(from) ? point : best));
  const a = farthest(centre);
  const b = farthest(a);
  const axis = new THREE.Vector3().subVectors(b, a);
  const length = axis.length();
  if (length === 0) return [0, 0];
  axis.divideScalar(length);
  const offset = new THREE.Vector3();
  let width = 0;
  for (const point of points) {
    offset.subVectors(point, a);
    width = Math.max(width, offset.addScaledVector(axis, -offset.dot(axis)).length());
  }
  return [length, 2 * width];
}

// spica writes grain sizes per ear (traits.csv), not per floret: a floret shows its own state and
// size, and the ear's mean grain at this frame
function grainState(mesh, organ) {
  if (worldScale(mesh) <= 1e-3) return frame < (organ.first_frame ?? 0) ? "not formed yet" : "aborted (gone)";
  if (organ.fertile === 0) return "sterile floret: no grain";
  if (organ.grain === 0) return "no grain set";
  const stage = stageOf(frame);
  const what = { heading: "floret before flowering", anthesis: "flowering", milk: "grain filling (milk)",
    dough: "grain filling (dough)", maturity: "ripe grain" }[stage] ?? stage;
  const value = (column) => run.traits?.[column]?.[frame];
  const [length, width, volume] = ["grain_length_mm", "grain_width_mm", "grain_volume_mm3"].map(value);
  if (!Number.isFinite(length)) return `${what}; no grain yet`;
  const size = `${length.toFixed(1)} × ${(width ?? NaN).toFixed(1)} mm` + (Number.isFinite(volume) ? `, ${volume.toFixed(1)} mm³` : "");
  return `${what}; the ear's grains now average ${size}`;
}

function floretSize(mesh) {
  mesh.updateMatrixWorld(true);
  const [length, width] = extentAt(mesh).map((value) => value * MM_PER_UNIT);
  return `${length.toFixed(1)} × ${width.toFixed(1)} mm`;
}

function showPicked(mesh) {
  const organ = organOf(mesh);
  const rows = [["name", organ.name], ["type", organ.organ_type], ["parent", organ.parent ?? "none"]];
  if (organ.spikelet !== undefined && organ.spikelet >= 0) rows.push(["spikelet", organ.spikelet]);
  if (organ.floret !== undefined && organ.floret >= 0) rows.push(["floret", organ.floret]);
  if (organ.organ_type === "floret") {
    rows.push(["grain", grainState(mesh, organ)]);
    if (worldScale(mesh) > 1e-3) rows.push(["floret size", floretSize(mesh)]);
  }
  const list = document.createElement("dl");
  for (const [term, value] of rows) {
    const dt = document.createElement("dt");
    const dd = document.createElement("dd");
    dt.textContent = term;
    dd.textContent = String(value);
    list.append(dt, dd);
  }
  $("picked").replaceChildren(list);
}

let pressed = null;
canvas.addEventListener("pointerdown", (event) => { pressed = [event.clientX, event.clientY]; });
canvas.addEventListener("pointerup", (event) => {
  if (!pressed || Math.hypot(event.clientX - pressed[0], event.clientY - pressed[1]) > 4) return;
  pressed = null;
  if (run?.kind === "plot") {
    pickedPlot = plotPick(plotHit(event.clientX, event.clientY));
    showPlotPicked(pickedPlot);
    return;
  }
  const mesh = meshAt(event.clientX, event.clientY);
  pickedMesh = mesh;
  if (mesh) showPicked(mesh);
  else $("picked").replaceChildren(Object.assign(document.createElement("p"), { className: "hint", textContent: "Click an organ." }));
});

// ---------------------------------------------------------------- organ toggles
function kindOf(mesh) {
  return run.kind === "plot" ? mesh.userData.part : organOf(mesh).organ_type;
}

function buildToggles() {
  const counts = new Map();
  for (const mesh of run.meshes) {
    const type = kindOf(mesh);
    counts.set(type, (counts.get(type) ?? 0) + 1);
  }
  const boxes = [...counts].sort().map(([type, count]) => {
    const label = document.createElement("label");
    const input = Object.assign(document.createElement("input"), { type: "checkbox", checked: true, id: `toggle-${type}` });
    input.dataset.type = type;
    input.addEventListener("change", () => {
      for (const mesh of run.meshes) if (kindOf(mesh) === type) mesh.visible = input.checked;
      requestRender();
    });
    label.append(input, `${type} (${count})`);
    return label;
  });
  $("organs").replaceChildren(...boxes);
}

// ---------------------------------------------------------------- traits chart
const chart = { width: 320, height: 200, left: 26, right: 8, top: 8, bottom: 22 };
function xOf(tt) {
  const span = run.thermal[run.nFrames - 1] - run.thermal[0] || 1;
  return chart.left + ((tt - run.thermal[0]) / span) * (chart.width - chart.left - chart.right);
}
function el(name, attributes) {
  const node = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attributes)) node.setAttribute(k, String(v));
  return node;
}

function buildChart() {
  const svg = $("chart");
  svg.replaceChildren();
  const bottom = chart.height - chart.bottom;
  const top = chart.top;
  const entries = Object.entries(run.stageFrames).sort((a, b) => a[1] - b[1]);
  entries.forEach(([stage, start], i) => {
    const end = i + 1 < entries.length ? entries[i + 1][1] : run.nFrames - 1;
    const x0 = xOf(run.thermal[start]);
    const x1 = xOf(run.thermal[end]);
    svg.append(el("rect", { class: "band", x: x0, y: top, width: Math.max(x1 - x0, 0.5), height: bottom - top,
      fill: STAGE_COLOURS[stage] ?? "#eee" }));
    if (x1 - x0 < 4.2 * stage.length) return;  // no room for the name
    const label = el("text", { x: x0 + 1, y: top + 7 });
    label.textContent = stage;
    svg.append(label);
  });
  svg.append(el("line", { class: "axis", x1: chart.left, y1: bottom, x2: chart.width - chart.right, y2: bottom }));
  svg.append(el("line", { class: "axis", x1: chart.left, y1: top, x2: chart.left, y2: bottom }));
  const span = run.thermal[run.nFrames - 1] - run.thermal[0];
  for (let i = 0; i <= 4; i++) {
    const tt = run.thermal[0] + (span * i) / 4;
    const tick = el("text", { x: xOf(tt) - 6, y: bottom + 9 });
    tick.textContent = tt.toFixed(0);
    svg.append(tick);
  }
  const caption = el("text", { x: chart.width - chart.right - 62, y: bottom + 19 });
  caption.textContent = "thermal time (°Cd)";
  svg.append(caption);
  const yLabel = el("text", { x: 2, y: top + 8 });
  yLabel.textContent = "max";
  svg.append(yLabel);
  for (const [column, , colour] of TRAITS) {
    const values = run.traits?.[column];
    if (!values) continue;
    const finite = values.filter(Number.isFinite);
    const max = Math.max(...finite.map(Math.abs), 0) || 1;
    let d = "";
    let pen = "M";
    values.forEach((value, f) => {
      if (!Number.isFinite(value)) { pen = "M"; return; }
      const y = bottom - (value / max) * (bottom - top - 10);
      d += `${pen}${xOf(run.thermal[f]).toFixed(1)},${y.toFixed(1)}`;
      pen = "L";
    });
    if (d) svg.append(el("path", { d, fill: "none", stroke: colour, "stroke-width": 1.4 }));
  }
  svg.append(el("line", { class: "cursor", id: "cursor", x1: 0, y1: top, x2: 0, y2: bottom }));
}

function updateCursor() {
  const cursor = $("cursor");
  if (!cursor) return;
  const x = xOf(run.thermal[frame]);
  cursor.setAttribute("x1", x);
  cursor.setAttribute("x2", x);
  const rows = TRAITS.filter(([column]) => run.traits?.[column]).map(([column, label, colour]) => {
    const value = run.traits[column][frame];
    const row = document.createElement("div");
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = colour;
    row.append(swatch, `${label}: ${Number.isFinite(value) ? (Number.isInteger(value) ? value : value.toFixed(2)) : "–"}`);
    return row;
  });
  $("legend").replaceChildren(...rows);
}

// ---------------------------------------------------------------- time controls
$("time").addEventListener("input", (event) => { stop(); setFrame(event.target.value); });
function stop() {
  if (playing) { clearInterval(playing); playing = null; $("play").textContent = "Play"; }
}
$("play").addEventListener("click", () => {
  if (!run) return;
  if (playing) return stop();
  if (frame >= run.nFrames - 1) setFrame(0);
  $("play").textContent = "Pause";
  playing = setInterval(() => {
    if (frame >= run.nFrames - 1) return stop();
    setFrame(frame + 1);
  }, 1000 / PLAY_FPS);
});

function buildStageButtons() {
  const buttons = Object.entries(run.stageFrames).sort((a, b) => a[1] - b[1]).map(([stage, f]) => {
    const button = Object.assign(document.createElement("button"), { type: "button", textContent: stage });
    button.dataset.frame = f;
    button.dataset.stage = stage;
    button.addEventListener("click", () => { stop(); setFrame(f); });
    return button;
  });
  $("stages").replaceChildren(...buttons);
}

let saveView = () => {
  renderer.render(scene, camera);
  canvas.toBlob((blob) => {
    const link = document.createElement("a");
    link.href = URL.createObjectURL(blob);
    link.download = `spica-${run?.name ?? "ear"}-frame${frame}.png`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  }, "image/png");
};
$("save").addEventListener("click", () => saveView());

// ---------------------------------------------------------------- loading
function dispose() {
  if (!run) return;
  stop();
  scene.remove(run.gltf.scene);
  run.gltf.scene.traverse((object) => {
    if (object.isMesh) { object.geometry.dispose(); object.material.dispose(); }
  });
  run = null;
  pickedMesh = null;
  pickedPlot = null;
}

async function fetchBuffer(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.arrayBuffer();
}

// ---------------------------------------------------------------- plots
// plot.glb: one mesh per distinct organ shape; GLTFLoader gives every node that uses a mesh its own
// Mesh object sharing the one BufferGeometry and material (no copy of the vertices), with its own
// morph weights, which the growth animation sets per culm (its ear's frame, its leaves' senescence).
let pickedPlot = null;

// the box a shared geometry can fill at any weights: spica's plot targets blend at most two keyframes
// (weights summing to at most 1), so the base and each base + target bound it
function morphBounds(geometry) {
  const position = geometry.attributes.position;
  const box = new THREE.Box3().setFromBufferAttribute(position);
  const point = new THREE.Vector3();
  for (const target of geometry.morphAttributes.position ?? []) {
    for (let i = 0; i < position.count; i++) {
      point.fromBufferAttribute(position, i);
      point.x += target.getX(i); point.y += target.getY(i); point.z += target.getZ(i);
      box.expandByPoint(point);
    }
  }
  geometry.boundingBox = box;
  geometry.boundingSphere = box.getBoundingSphere(new THREE.Sphere());
}

// three.js's frame: metres, +Y up; spica's plot frame: +z up, glTF's -Z is spica's +y
const toPlotFrame = (point) => [point.x, -point.z, point.y];

function plotHit(x, y) {
  if (!run) return null;
  const rect = canvas.getBoundingClientRect();
  if (x < rect.left || x > rect.right || y < rect.top || y > rect.bottom) return null;
  const ndc = new THREE.Vector2(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  run.root.updateMatrixWorld(true);
  return raycaster.intersectObjects(run.meshes.filter((mesh) => mesh.visible), false)[0] ?? null;
}

function plotPick(hit) {
  if (!hit) return null;
  const mesh = hit.object;
  const geometry = mesh.geometry;
  const index = Math.round(geometry.attributes._organ?.getX(hit.face.a) ?? 0);
  const organ = geometry.userData.organs?.[index] ?? mesh.userData.part;
  const culm = mesh.userData.culm;
  return { name: `${culm.culm}.${organ}`, plant: culm.plant, culm: culm.culm, organ, type: organ.split(".")[0],
    ear: culm.ear, point: toPlotFrame(hit.point) };
}

function showPlotPicked(picked) {
  if (!picked) {
    $("picked").replaceChildren(Object.assign(document.createElement("p"), { className: "hint", textContent: "Click an organ." }));
    return;
  }
  const rows = [["name", picked.name], ["plant", picked.plant], ["culm", picked.culm], ["organ", picked.organ],
    ["type", picked.type], ["distinct ear", picked.ear]];
  const list = document.createElement("dl");
  for (const [term, value] of rows) {
    const dt = document.createElement("dt");
    const dd = document.createElement("dd");
    dt.textContent = term;
    dd.textContent = String(value);
    list.append(dt, dd);
  }
  $("picked").replaceChildren(list);
}

function framePlot() {
  const box = new THREE.Box3();
  run.root.updateMatrixWorld(true);
  for (const mesh of run.meshes) box.expandByObject(mesh, false);
  const centre = box.getCenter(new THREE.Vector3());
  const radius = box.getBoundingSphere(new THREE.Sphere()).radius;
  const fov = THREE.MathUtils.degToRad(camera.fov);
  const distance = 0.85 * radius / Math.sin(fov / 2) / Math.min(Math.max(camera.aspect, 1e-3), 1);
  camera.position.copy(centre).addScaledVector(new THREE.Vector3(0.8, 0.9, 1.2).normalize(), distance);
  camera.near = distance / 200;
  camera.far = distance * 10;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
  key.position.copy(centre).add(new THREE.Vector3(distance, 2 * distance, distance));
  fill.position.copy(centre).add(new THREE.Vector3(-distance, distance * 0.3, -distance * 0.5));
  key.target.position.copy(centre);
  fill.target.position.copy(centre);
}

// every drawn instance: its node's name, its shared geometry and its morph weights now (for tests)
function instances() {
  if (!run) return [];
  return run.meshes.map((mesh) => ({ name: mesh.userData.name, geometry: mesh.geometry.uuid,
    part: run.kind === "plot" ? mesh.userData.part : organOf(mesh).organ_type,
    influences: [...(mesh.morphTargetInfluences ?? [])] }));
}

async function loadPlot(entry) {
  $("status").textContent = `loading ${entry.name}…`;
  const [glb, plot] = await Promise.all([
    fetchBuffer(entry.base + "plot.glb"),
    fetch(entry.base + "plot.json").then((response) => {
      if (!response.ok) throw new Error(`${entry.base}plot.json: HTTP ${response.status}`);
      return response.json();
    }),
  ]);
  const gltf = await new GLTFLoader().parseAsync(glb, entry.base);
  dispose();
  const root = gltf.scene.children[0];
  const meshes = [];
  const geometries = new Set();
  gltf.scene.traverse((object) => {
    if (!object.isMesh) return;
    const culm = object.parent.userData;  // the culm node: { name, plant, culm, ear }
    object.userData.culm = culm;
    object.userData.part = object.userData.name.slice(culm.culm.length + 1).split(".")[0];
    meshes.push(object);
    geometries.add(object.geometry);
  });
  for (const geometry of geometries) morphBounds(geometry);
  const mixer = new THREE.AnimationMixer(gltf.scene);
  for (const clip of gltf.animations) mixer.clipAction(clip).play();
  const frames = plot.frames;
  const nFrames = frames.thermal_time.length;
  const keyFrames = root.userData.frames ?? [...Array(nFrames).keys()];
  const fps = 24;
  run = {
    kind: "plot", name: entry.name, gltf, root, mixer, meshes, nFrames, fps, keyFrames,
    duration: Math.max((keyFrames.length - 1) / fps, ...gltf.animations.map((clip) => clip.duration), 1e-6),
    thermal: frames.thermal_time, zadoks: frames.zadoks, stageFrames: frames.stage_frames ?? {},
    traits: null, colourTracks: [], rootScale: root.scale.x,
  };
  scene.add(gltf.scene);
  $("time").max = String(nFrames - 1);
  buildToggles();
  buildStageButtons();
  buildChart();
  resize();
  framePlot();
  showPlotPicked(null);
  const drawn = new Promise((resolve) => { firstDraw = resolve; });
  setFrame(0);
  await drawn;
  const culms = new Set(meshes.map((mesh) => mesh.userData.culm.culm)).size;
  $("status").textContent = `${entry.name}: plot of ${culms} culms, ${meshes.length} instances of ${geometries.size} meshes, ${nFrames} frames`;
}

async function loadRun(entry) {
  if (entry.kind === "plot") return loadPlot(entry);
  $("status").textContent = `loading ${entry.name}…`;
  const [glb, traitsText] = await Promise.all([
    fetch(entry.base + "ear.glb").then((response) => {
      if (!response.ok) throw new Error(`${entry.base}ear.glb: HTTP ${response.status}`);
      return response.arrayBuffer();
    }),
    fetch(entry.base + "traits.csv").then((response) => (response.ok ? response.text() : null)),
  ]);
  const gltf = await new GLTFLoader().parseAsync(glb, entry.base);
  dispose();
  const root = gltf.scene.children[0];
  const extras = root.userData;
  const kind = "ear";
  const meshes = [];
  gltf.scene.traverse((object) => { if (object.isMesh) meshes.push(object); });
  const mixer = new THREE.AnimationMixer(gltf.scene);
  for (const clip of gltf.animations) mixer.clipAction(clip).play();
  const nFrames = extras.frames ?? extras.thermal_time.length;
  const fps = extras.frames_per_second ?? 24;
  run = {
    kind, name: entry.name, gltf, root, mixer, meshes, nFrames, fps, keyFrames: null,
    duration: Math.max((nFrames - 1) / fps, ...gltf.animations.map((clip) => clip.duration), 1e-6),
    thermal: extras.thermal_time, zadoks: extras.zadoks, stageFrames: extras.stage_frames ?? {},
    traits: traitsText ? parseCsv(traitsText) : null, colourTracks: await colourTracks(gltf),
    rootScale: root.scale.x,
  };
  const keyframes = extras.keyframes ?? [...Array(nFrames).keys()];
  measureBounds(meshes, mixer, keyframes.map((f) => Math.min(f / fps, run.duration * (1 - 1e-6))));
  scene.add(gltf.scene);
  $("time").max = String(nFrames - 1);
  buildToggles();
  buildStageButtons();
  buildChart();
  resize();
  frameCamera();
  $("picked").replaceChildren(Object.assign(document.createElement("p"), { className: "hint", textContent: "Click an organ." }));
  const drawn = new Promise((resolve) => { firstDraw = resolve; });
  setFrame(0);
  await drawn;
  $("status").textContent = `${entry.name}: ${meshes.length} organs, ${nFrames} frames`;
}

async function start() {
  const response = await fetch("runs.json");
  if (!response.ok) throw new Error(`runs.json: HTTP ${response.status}`);
  const listing = await response.json();
  if (listing.kind === "dataset") {
    const dataset = await openDataset(listing.runs[0]);
    Object.assign(window.spicaViewer, { pick: dataset.pick, state: dataset.state, show: dataset.show });
    saveView = dataset.save;
    return;
  }
  const wanted = new URLSearchParams(location.search).get("run");
  const first = listing.runs.find((entry) => entry.name === wanted) ?? listing.runs[0];
  const select = $("run");
  if (listing.kind === "batch" || listing.runs.length > 1) {
    select.replaceChildren(...listing.runs.map((entry) =>
      Object.assign(document.createElement("option"), { value: entry.name, textContent: entry.name, selected: entry === first })));
    $("run-picker").hidden = false;
    select.addEventListener("change", () => {
      const entry = listing.runs.find((item) => item.name === select.value);
      window.spicaViewer.ready = loadRun(entry).then(() => undefined);
      window.spicaViewer.ready.catch(fail);
    });
  }
  await loadRun(first);
}

function fail(error) {
  $("status").textContent = `error: ${error.message ?? error}`;
  console.error(error);
}

const ready = start();
ready.catch(fail);
window.spicaViewer = { ready: ready.then(() => undefined), setFrame, state, pick, instances };
