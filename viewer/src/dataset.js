// spica view of a `spica synth` dataset: the images listed from dataset.json (split and design values),
// one image shown with its labels from coco.json toggled over it (boxes and masks per category,
// every instance its own colour), the picture, the semantic map or depth beneath, and a click
// giving the COCO records of the instances at that pixel.
import { forEachPixel, maskHas, maskRuns, npzArray } from "./labels.js";

const $ = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";
const MASK_ALPHA = 128;  // of every mask pixel on the overlay: the picture shows through
// the class colours of labels.json's "semantic" names
const SEMANTIC_COLOURS = { sky: [156, 195, 230], soil: [139, 106, 74], ear: [224, 180, 60], awn: [242, 226, 138],
  leaf: [63, 143, 58], stem: [154, 205, 90] };
const CATEGORY_COLOURS = { 1: "#ff3b30", 2: "#2f80ed", 3: "#ffd60a" };  // box strokes: head, spikelet, grain

let data = null;  // { base, manifest, coco, byImage, categories }
let shown = null;  // { entry, image, annotations, width, height, picture, semantic, depth, classes }

async function fetchOk(url, as) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response[as]();
}

function loadImage(url) {
  return new Promise((resolve, reject) => {
    const image = new Image();
    image.onload = () => resolve(image);
    image.onerror = () => reject(new Error(`${url}: not an image`));
    image.src = url;
  });
}

function pixelsOf(image) {
  const canvas = Object.assign(document.createElement("canvas"), { width: image.naturalWidth, height: image.naturalHeight });
  const context = canvas.getContext("2d", { willReadFrequently: true });
  context.drawImage(image, 0, 0);
  return context.getImageData(0, 0, canvas.width, canvas.height);
}

// A colour of its own for the i-th instance of a category: hues a golden angle apart
function instanceColour(i, category) {
  const hue = ((i * 137.508) + category * 41) % 360;
  const [s, l] = category === 1 ? [0.95, 0.5] : category === 2 ? [0.85, 0.6] : [0.9, 0.42];
  const f = (n) => {
    const k = (n + hue / 30) % 12;
    return Math.round(255 * (l - s * Math.min(l, 1 - l) * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return [f(0), f(8), f(4)];
}

function element(tag, attributes = {}, text) {
  const node = Object.assign(document.createElement(tag), attributes);
  if (text !== undefined) node.textContent = text;
  return node;
}

function svg(name, attributes) {
  const node = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attributes)) node.setAttribute(k, String(v));
  return node;
}

function definitionList(rows) {
  const list = document.createElement("dl");
  for (const [term, value] of rows) list.append(element("dt", {}, term), value instanceof Node ? value : element("dd", {}, String(value)));
  return list;
}

const fraction = (value) => (Number.isFinite(value) ? value.toFixed(3) : "–");
const designValue = (value) => (typeof value === "number" && !Number.isInteger(value) ? value.toFixed(3) : String(value));

// ---------------------------------------------------------------- the listing
function buildList() {
  const items = data.manifest.images.map((entry) => {
    const button = element("button", { type: "button", className: "image-entry" });
    button.dataset.name = entry.name;
    const thumbnail = element("img", { src: data.base + entry.image, alt: "", loading: "lazy", width: 56, height: 56 });
    const text = element("span", { className: "entry-text" });
    text.append(element("strong", {}, entry.name), " ", element("span", { className: `split split-${entry.split}` }, entry.split));
    const values = Object.entries(entry.values ?? {}).filter(([key]) => !(key in data.fixed))
      .map(([key, value]) => `${key} ${designValue(value)}`).join(" · ");
    text.append(element("span", { className: "values" }, values));
    button.append(thumbnail, text);
    button.addEventListener("click", () => open(entry.name));
    return button;
  });
  $("images").replaceChildren(...items);
}

function buildToggles() {
  const rows = data.categories.map(({ id, name }) => {
    const row = element("div", { className: "label-row" });
    const box = element("input", { type: "checkbox", id: `toggle-box-${id}`, checked: id === 1 });
    const mask = element("input", { type: "checkbox", id: `toggle-mask-${id}`, checked: false });
    box.addEventListener("change", drawBoxes);
    mask.addEventListener("change", drawOverlay);
    const swatch = element("span", { className: "swatch" });
    swatch.style.background = CATEGORY_COLOURS[id] ?? "#888";
    const boxLabel = element("label");
    boxLabel.append(box, "box");
    const maskLabel = element("label");
    maskLabel.append(mask, "mask");
    row.append(swatch, element("span", { className: "category" }, `${name} `), element("span", { id: `count-${id}`, className: "count" }), boxLabel, maskLabel);
    return row;
  });
  $("label-toggles").replaceChildren(...rows);
  for (const input of document.querySelectorAll("input[name='layer']")) input.addEventListener("change", drawBase);
}

// ---------------------------------------------------------------- one image
function layer() {
  return document.querySelector("input[name='layer']:checked")?.value ?? "picture";
}

function fit() {
  if (!shown) return;
  const area = $("picture");
  const scale = Math.min(area.clientWidth / shown.width, area.clientHeight / shown.height) * 0.96;
  const width = `${Math.max(1, Math.floor(shown.width * scale))}px`;
  const height = `${Math.max(1, Math.floor(shown.height * scale))}px`;
  const frame = $("picture-frame");
  frame.style.width = width;
  frame.style.height = height;
}
new ResizeObserver(fit).observe($("picture"));

function drawBase() {
  if (!shown) return;
  const canvas = $("base");
  const context = canvas.getContext("2d");
  const { width, height } = shown;
  const which = layer();
  let legend = "";
  if (which === "picture") {
    context.drawImage(shown.picture, 0, 0);
  } else if (which === "semantic") {
    const out = context.createImageData(width, height);
    const values = shown.semantic.data;
    for (let i = 0; i < width * height; i++) {
      const colour = SEMANTIC_COLOURS[shown.classes[values[4 * i]]] ?? [0, 0, 0];
      out.data.set(colour, 4 * i);
      out.data[4 * i + 3] = 255;
    }
    context.putImageData(out, 0, 0);
    const present = [...new Set(Array.from({ length: width * height }, (_, i) => values[4 * i]))].sort((a, b) => a - b);
    legend = present.map((v) => shown.classes[v] ?? `class ${v}`);
  } else {
    const { data: depth } = shown.depth;
    let near = Infinity;
    let far = -Infinity;
    for (const z of depth) if (Number.isFinite(z)) { near = Math.min(near, z); far = Math.max(far, z); }
    const out = context.createImageData(width, height);
    const span = far - near || 1;
    for (let i = 0; i < width * height; i++) {
      const z = depth[i];
      const grey = Number.isFinite(z) ? Math.round(255 - 225 * (z - near) / span) : 0;  // near: bright
      out.data.set([grey, grey, grey, 255], 4 * i);
    }
    context.putImageData(out, 0, 0);
    legend = Number.isFinite(near) ? `depth ${near.toFixed(3)} m (white) to ${far.toFixed(3)} m (dark); black: nothing hit` : "nothing hit";
  }
  showLegend(which, legend);
}

function showLegend(which, legend) {
  const box = $("layer-legend");
  if (which !== "semantic") { box.replaceChildren(legend ? element("span", {}, legend) : ""); return; }
  box.replaceChildren(...legend.map((name) => {
    const item = element("span", { className: "legend-item" });
    const swatch = element("span", { className: "swatch" });
    swatch.style.background = `rgb(${(SEMANTIC_COLOURS[name] ?? [0, 0, 0]).join(",")})`;
    item.append(swatch, name);
    return item;
  }));
}

// every mask of the categories toggled on, heads first, then spikelets, then grains on top; each
// instance its own colour, alpha MASK_ALPHA (a later layer replaces a pixel, it does not blend)
function drawOverlay() {
  if (!shown) return;
  const { width, height } = shown;
  const canvas = $("overlay");
  const context = canvas.getContext("2d");
  const out = context.createImageData(width, height);
  for (const { id } of data.categories) {
    if (!$(`toggle-mask-${id}`)?.checked) continue;
    shown.annotations.filter((a) => a.category_id === id).forEach((annotation) => {
      const colour = annotation.colour;
      forEachPixel(annotation.runs, (index) => {
        out.data[4 * index] = colour[0];
        out.data[4 * index + 1] = colour[1];
        out.data[4 * index + 2] = colour[2];
        out.data[4 * index + 3] = MASK_ALPHA;
      });
    });
  }
  context.putImageData(out, 0, 0);
}

// COCO boxes [x, y, width, height] in pixel-edge coordinates: the SVG's user units are the image's pixels
function drawBoxes() {
  if (!shown) return;
  const group = $("boxes");
  group.setAttribute("viewBox", `0 0 ${shown.width} ${shown.height}`);
  const rects = [];
  for (const { id } of data.categories) {
    if (!$(`toggle-box-${id}`)?.checked) continue;
    for (const annotation of shown.annotations.filter((a) => a.category_id === id)) {
      const [x, y, w, h] = annotation.bbox;
      const rect = svg("rect", { x, y, width: w, height: h, class: `box box-${id}`, stroke: CATEGORY_COLOURS[id] ?? "#888",
        "data-id": annotation.id });
      rects.push(rect);
    }
  }
  for (const annotation of shown.picked ?? []) {
    const [x, y, w, h] = annotation.bbox;
    rects.push(svg("rect", { x, y, width: w, height: h, class: "box picked", "data-id": annotation.id }));
  }
  group.replaceChildren(...rects);
}

function imageInfo() {
  const { entry, image } = shown;
  const rows = [["image", entry.image], ["split", entry.split], ["frame", image.frame ?? entry.frame],
    ["thermal time", `${Number(image.thermal_time ?? entry.thermal_time).toFixed(0)} °Cd`],
    ["size", `${shown.width} × ${shown.height}`],
    ["heads", shown.annotations.filter((a) => a.category_id === 1).length],
    ["seed", entry.seed], ["plot", entry.plot]];
  for (const [key, value] of Object.entries(entry.values ?? {})) rows.push([key, designValue(value)]);
  $("image-info").replaceChildren(definitionList(rows));
}

// show an image from a click or a key: the page's `ready` follows it, a failure goes to the status line
function open(name) {
  const done = show(name);
  done.catch((error) => { $("status").textContent = `error: ${error.message ?? error}`; console.error(error); });
  window.spicaViewer.ready = done.then(() => undefined);
}

let latest = 0;  // the last image asked for: an earlier one that loads later is not shown
async function show(name) {
  const entry = data.manifest.images.find((item) => item.name === name);
  if (!entry) throw new Error(`no image ${name} in dataset.json`);
  const ticket = ++latest;
  $("status").textContent = `loading ${entry.name}…`;
  const image = data.coco.images.find((item) => item.file_name === entry.image);
  if (!image) throw new Error(`${entry.image} is not in coco.json`);
  const folder = entry.image.slice(0, entry.image.lastIndexOf("/") + 1);
  // the picture and its boxes and masks are needed; the semantic map and depth are shown when there
  const [picture, semanticImage, labels, depth] = await Promise.all([
    loadImage(data.base + entry.image),
    loadImage(data.base + folder + "semantic.png").catch(() => null),
    fetchOk(data.base + folder + "labels.json", "json").catch(() => ({})),
    fetchOk(data.base + folder + "geometry.npz", "arrayBuffer").then((buffer) => npzArray(buffer, "depth"))
      .catch(() => null),
  ]);
  if (ticket !== latest) return;
  const byCategory = {};
  const annotations = (data.byImage.get(image.id) ?? []).map((annotation) => {
    const i = byCategory[annotation.category_id] = (byCategory[annotation.category_id] ?? -1) + 1;
    return { ...annotation, runs: maskRuns(annotation.segmentation), colour: instanceColour(i, annotation.category_id) };
  });
  const width = picture.naturalWidth;
  const height = picture.naturalHeight;
  shown = { entry, image, annotations, width, height, picture, semantic: semanticImage && pixelsOf(semanticImage),
    depth, classes: labels.semantic ?? [], picked: [] };
  for (const [value, present] of [["semantic", shown.semantic], ["depth", shown.depth]]) {
    const radio = document.querySelector(`input[name='layer'][value='${value}']`);
    radio.disabled = !present;
    radio.parentElement.title = present ? "" : `this image has no ${value === "depth" ? "geometry.npz" : "semantic.png"}`;
    if (!present && radio.checked) document.querySelector("input[name='layer'][value='picture']").checked = true;
  }
  for (const id of ["base", "overlay"]) Object.assign($(id), { width, height });
  for (const { id } of data.categories) {
    $(`count-${id}`).textContent = `(${annotations.filter((a) => a.category_id === id).length})`;
  }
  for (const button of document.querySelectorAll(".image-entry")) button.classList.toggle("current", button.dataset.name === name);
  fit();
  drawBase();
  drawOverlay();
  drawBoxes();
  imageInfo();
  showPicked(null);
  const url = new URL(location.href);
  url.searchParams.set("image", name);
  history.replaceState(null, "", url);
  $("status").textContent = `${data.name}: dataset of ${data.manifest.images.length} images; ${entry.name} (${entry.split}), `
    + `${width} × ${height}, ${annotations.length} instances`;
}

// ---------------------------------------------------------------- picking
function pixelAt(clientX, clientY) {
  if (!shown) return null;
  const rect = $("picture-frame").getBoundingClientRect();
  const x = Math.floor(((clientX - rect.left) / rect.width) * shown.width);
  const y = Math.floor(((clientY - rect.top) / rect.height) * shown.height);
  return x >= 0 && y >= 0 && x < shown.width && y < shown.height ? [x, y] : null;
}

const RECORD_KEYS = ["id", "category_id", "image_id", "stage", "spikelets", "grains", "visible_fraction",
  "in_image_fraction", "area", "bbox", "iscrowd"];

// the COCO records of the instances at a pixel, heads first
function pick(clientX, clientY) {
  const pixel = pixelAt(clientX, clientY);
  if (!pixel) return null;
  const [x, y] = pixel;
  const hits = shown.annotations.filter((annotation) => maskHas(annotation.runs, x, y))
    .sort((a, b) => a.category_id - b.category_id);
  const records = hits.map(({ runs, colour, ...record }) => ({ ...record, category: data.names[record.category_id] }));
  const semantic = shown.semantic ? shown.classes[shown.semantic.data[4 * (y * shown.width + x)]] ?? null : null;
  const depth = shown.depth?.data[y * shown.width + x];
  return { image: shown.entry.name, pixel, semantic, depth: Number.isFinite(depth) ? depth : null, annotations: records };
}

function recordList(record) {
  const rows = [["annotation id", record.id], ["category", `${record.category} (${record.category_id})`]];
  for (const key of RECORD_KEYS.slice(3)) {
    if (!(key in record)) continue;
    const value = record[key];
    rows.push([key.replaceAll("_", " "), key.endsWith("fraction") ? fraction(value) : Array.isArray(value) ? value.join(", ") : value ?? "–"]);
  }
  for (const [key, value] of Object.entries(record)) {  // any further field spica writes
    if (RECORD_KEYS.includes(key) || ["category", "organs", "segmentation"].includes(key)) continue;
    rows.push([key.replaceAll("_", " "), typeof value === "object" ? JSON.stringify(value) : value]);
  }
  const organs = element("dd");
  const details = element("details", { className: "organs" });
  details.append(element("summary", {}, `${record.organs?.length ?? 0} organs`), element("span", {}, (record.organs ?? []).join(", ")));
  details.open = (record.organs?.length ?? 0) <= 6;
  organs.append(details);
  rows.push(["organs", organs]);
  const section = element("div", { className: `record record-${record.category_id}` });
  section.append(definitionList(rows));
  return section;
}

function showPicked(picked) {
  if (!picked) {
    $("instance").replaceChildren(element("p", { className: "hint" }, "Click a head, a spikelet or a grain."));
    return;
  }
  const where = `pixel (${picked.pixel[0]}, ${picked.pixel[1]})` + (picked.semantic ? `: ${picked.semantic}` : "")
    + (picked.depth !== null ? `, ${picked.depth.toFixed(3)} m away` : "");
  const parts = [element("p", { className: "where" }, where)];
  if (!picked.annotations.length) parts.push(element("p", { className: "hint" }, "no labelled instance here"));
  parts.push(...picked.annotations.map(recordList));
  $("instance").replaceChildren(...parts);
}

let pressed = null;
function listen() {
  const frame = $("picture-frame");
  frame.addEventListener("pointerdown", (event) => { pressed = [event.clientX, event.clientY]; });
  frame.addEventListener("pointerup", (event) => {
    if (!pressed || Math.hypot(event.clientX - pressed[0], event.clientY - pressed[1]) > 4) return;
    pressed = null;
    const picked = pick(event.clientX, event.clientY);
    shown.picked = picked ? shown.annotations.filter((a) => picked.annotations.some((p) => p.id === a.id)) : [];
    drawBoxes();
    showPicked(picked);
  });
  document.addEventListener("keydown", (event) => {
    // arrows move radio buttons, sliders, lists and text: leave those to them
    if (!shown || event.target.closest?.("input:not([type='checkbox']), select, textarea")) return;
    const step = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1 }[event.key];
    if (!step) return;
    const images = data.manifest.images;
    const next = images[(images.indexOf(shown.entry) + step + images.length) % images.length];
    event.preventDefault();
    open(next.name);
  });
}

// the shown image as PNG, as drawn (the layer beneath, the masks, the boxes) at the image's own size
function save() {
  if (!shown) return;
  const canvas = Object.assign(document.createElement("canvas"), { width: shown.width, height: shown.height });
  const context = canvas.getContext("2d");
  context.drawImage($("base"), 0, 0);
  context.drawImage($("overlay"), 0, 0);
  context.lineWidth = Math.max(1, shown.width / 512);
  for (const rect of $("boxes").querySelectorAll("rect")) {
    context.strokeStyle = rect.getAttribute("stroke") ?? "#fff";
    const [x, y, w, h] = ["x", "y", "width", "height"].map((k) => Number(rect.getAttribute(k)));
    context.strokeRect(x, y, w, h);
  }
  canvas.toBlob((blob) => {
    const link = document.createElement("a");
    link.href = URL.createObjectURL(blob);
    link.download = `spica-${shown.entry.name}-${layer()}.png`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  }, "image/png");
}

function state() {
  if (!shown) return null;
  return { kind: "dataset", image: shown.entry.name, n_images: data.manifest.images.length, layer: layer(),
    width: shown.width, height: shown.height,
    boxes: data.categories.filter(({ id }) => $(`toggle-box-${id}`).checked).map(({ id }) => id),
    masks: data.categories.filter(({ id }) => $(`toggle-mask-${id}`).checked).map(({ id }) => id) };
}

// Open a dataset (runs.json's entry): list its images, show the one the URL names (?image=) or the first.
export async function openDataset(entry) {
  $("status").textContent = `loading ${entry.name}…`;
  const [manifest, coco] = await Promise.all([fetchOk(entry.base + "dataset.json", "json"),
    fetchOk(entry.base + "coco.json", "json")]);
  const byImage = new Map();
  for (const annotation of coco.annotations) {
    if (!byImage.has(annotation.image_id)) byImage.set(annotation.image_id, []);
    byImage.get(annotation.image_id).push(annotation);
  }
  const categories = [...coco.categories].sort((a, b) => a.id - b.id);
  // design values shared by every image are shown once, not on every entry of the list
  const fixed = {};
  const [first, ...rest] = manifest.images;
  for (const [key, value] of Object.entries(first?.values ?? {})) {
    if (rest.every((item) => item.values?.[key] === value)) fixed[key] = value;
  }
  data = { name: entry.name, base: entry.base, manifest, coco, byImage, categories, fixed,
    names: Object.fromEntries(categories.map(({ id, name }) => [id, name])) };
  for (const node of document.querySelectorAll(".run-only")) node.hidden = true;
  for (const node of document.querySelectorAll(".dataset-only")) node.hidden = false;
  $("fixed-values").textContent = Object.keys(fixed).length
    ? `all images: ${Object.entries(fixed).map(([key, value]) => `${key} ${designValue(value)}`).join(" · ")}` : "";
  buildToggles();
  buildList();
  listen();
  const wanted = new URLSearchParams(location.search).get("image");
  await show(manifest.images.some((item) => item.name === wanted) ? wanted : manifest.images[0].name);
  return { pick, show, state, save };
}
