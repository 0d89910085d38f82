// Readers of spica synth's label files in the browser: COCO compressed RLE masks, the .npz of depth and
// normals (a zip of .npy members), and what a pixel of a mask is.

// A COCO compressed RLE string as run lengths, zeros first, over the column-major pixels: each
// count is 5-bit groups of characters from 48 on (the sixth bit: more groups follow; the fifth bit
// of the last group: negative), and from the third on a difference to the count two before.
export function rleCounts(text) {
  const counts = [];
  let p = 0;
  while (p < text.length) {
    let value = 0;
    let shift = 0;
    let more = true;
    while (more) {
      const c = text.charCodeAt(p++) - 48;
      value |= (c & 0x1f) << shift;
      more = (c & 0x20) !== 0;
      shift += 5;
      if (!more && (c & 0x10)) value |= -1 << shift;
    }
    if (counts.length > 2) value += counts[counts.length - 2];
    counts.push(value);
  }
  return counts;
}

// A mask as its runs of ones: starts and ends (exclusive), column-major pixel indices, ascending.
export function maskRuns(segmentation) {
  const counts = typeof segmentation.counts === "string" ? rleCounts(segmentation.counts) : segmentation.counts;
  const starts = [];
  const ends = [];
  let position = 0;
  counts.forEach((count, i) => {
    if (i % 2 === 1 && count > 0) { starts.push(position); ends.push(position + count); }
    position += count;
  });
  return { height: segmentation.size[0], width: segmentation.size[1], starts: Int32Array.from(starts),
    ends: Int32Array.from(ends) };
}

// True when pixel (column x, row y) is in the mask (a binary search over its runs).
export function maskHas(runs, x, y) {
  if (x < 0 || y < 0 || x >= runs.width || y >= runs.height) return false;
  const index = x * runs.height + y;
  let low = 0;
  let high = runs.starts.length - 1;
  while (low <= high) {
    const middle = (low + high) >> 1;
    if (runs.ends[middle] <= index) low = middle + 1;
    else if (runs.starts[middle] > index) high = middle - 1;
    else return true;
  }
  return false;
}

// Call fill(rowMajorIndex) for every pixel of the mask.
export function forEachPixel(runs, fill) {
  const { height, width } = runs;
  for (let r = 0; r < runs.starts.length; r++) {
    for (let index = runs.starts[r]; index < runs.ends[r]; index++) {
      const x = Math.floor(index / height);
      fill((index - x * height) * width + x);
    }
  }
}

// ---------------------------------------------------------------- .npz (zip of .npy)
async function inflate(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate-raw"));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

// The members of a zip file: { name: { method, offset, size } }, from its central directory
// (with the zip64 extra field where a size or offset does not fit 32 bits).
function zipMembers(buffer) {
  const view = new DataView(buffer);
  let end = buffer.byteLength - 22;
  while (end >= 0 && view.getUint32(end, true) !== 0x06054b50) end--;
  if (end < 0) throw new Error("not a zip file (no end of central directory)");
  let count = view.getUint16(end + 10, true);
  let at = view.getUint32(end + 16, true);
  if (at === 0xffffffff || count === 0xffff) {
    const locator = end - 20;
    const record = Number(view.getBigUint64(locator + 8, true));
    count = Number(view.getBigUint64(record + 32, true));
    at = Number(view.getBigUint64(record + 48, true));
  }
  const members = {};
  const decoder = new TextDecoder();
  for (let i = 0; i < count; i++) {
    if (view.getUint32(at, true) !== 0x02014b50) throw new Error("bad zip central directory");
    const method = view.getUint16(at + 10, true);
    let size = view.getUint32(at + 20, true);
    const nameLength = view.getUint16(at + 28, true);
    const extraLength = view.getUint16(at + 30, true);
    const commentLength = view.getUint16(at + 32, true);
    let offset = view.getUint32(at + 42, true);
    const name = decoder.decode(new Uint8Array(buffer, at + 46, nameLength));
    // zip64: the 64-bit values follow in the order uncompressed, compressed, offset, for the fields that overflowed
    for (let e = at + 46 + nameLength; e < at + 46 + nameLength + extraLength;) {
      const tag = view.getUint16(e, true);
      const length = view.getUint16(e + 2, true);
      if (tag === 0x0001) {
        let f = e + 4;
        if (view.getUint32(at + 24, true) === 0xffffffff) f += 8;
        if (size === 0xffffffff) { size = Number(view.getBigUint64(f, true)); f += 8; }
        if (offset === 0xffffffff) offset = Number(view.getBigUint64(f, true));
      }
      e += 4 + length;
    }
    members[name] = { method, offset, size };
    at += 46 + nameLength + extraLength + commentLength;
  }
  return members;
}

// One array of an .npz: { shape, data } with data a typed array (float32, float64, uint8, uint16,
// int32: what spica's label files hold), C order.
export async function npzArray(buffer, name) {
  const member = zipMembers(buffer)[`${name}.npy`];
  if (!member) throw new Error(`no ${name}.npy in the npz`);
  const view = new DataView(buffer);
  const start = member.offset + 30 + view.getUint16(member.offset + 26, true) + view.getUint16(member.offset + 28, true);
  const raw = new Uint8Array(buffer, start, member.size);
  const bytes = member.method === 8 ? await inflate(raw) : raw.slice();
  const npy = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes[0] !== 0x93 || String.fromCharCode(...bytes.slice(1, 6)) !== "NUMPY") throw new Error(`${name}.npy is not .npy`);
  const major = bytes[6];
  const headerLength = major === 1 ? npy.getUint16(8, true) : npy.getUint32(8, true);
  const headerStart = major === 1 ? 10 : 12;
  const header = new TextDecoder().decode(bytes.slice(headerStart, headerStart + headerLength));
  const descr = /'descr':\s*'([^']+)'/.exec(header)?.[1];
  if (/'fortran_order':\s*True/.test(header)) throw new Error(`${name}.npy is in Fortran order`);
  const shape = (/'shape':\s*\(([^)]*)\)/.exec(header)?.[1] ?? "").split(",").map((s) => s.trim()).filter(Boolean).map(Number);
  const types = { "<f4": Float32Array, "<f8": Float64Array, "|u1": Uint8Array, "<u2": Uint16Array, "<i4": Int32Array };
  const Type = types[descr];
  if (!Type) throw new Error(`${name}.npy: unsupported dtype ${descr}`);
  const data = new Type(bytes.slice(headerStart + headerLength).buffer);
  return { shape, data };
}
