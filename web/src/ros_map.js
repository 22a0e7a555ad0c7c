// Reading an uploaded ROS map_server map (YAML + PGM/PNG image) into inline occupancy cells,
// with the server's rules (FORMATS.md; planner/world/occupancy_map.cpp): grey as PIL reads
// it, occupied when (255 - v) / 255 > occupied_thresh (negate flips it), yaw 0 only.
import { encodeRuns } from './occupancy.js';

// map_server's YAML is flat `key: value` lines; a full YAML parser would be a dependency
// for six keys.
export function parseRosYaml(text) {
  const out = {};
  for (const raw of text.split(/\r?\n/)) {
    const line = raw.replace(/#.*$/, '').trim();
    if (!line) continue;
    const m = /^([A-Za-z_]+)\s*:\s*(.*)$/.exec(line);
    if (!m) throw new Error(`map YAML: cannot read the line "${raw.trim()}" (expected key: value)`);
    out[m[1]] = m[2].replace(/^["']|["']$/g, '');
  }
  const need = (k) => {
    if (out[k] === undefined || out[k] === '') throw new Error(`map YAML: "${k}" is missing`);
    return out[k];
  };
  const num = (k, v) => {
    const x = Number(v);
    if (!Number.isFinite(x)) throw new Error(`map YAML: "${k}" must be a number (got "${v}")`);
    return x;
  };
  const origin = need('origin').replace(/^\[|\]$/g, '').split(',').map((s) => s.trim());
  if (origin.length < 2 || origin.length > 3) throw new Error(`map YAML: "origin" must be [x, y, yaw] (got "${out.origin}")`);
  const meta = {
    image: need('image'),
    resolution: num('resolution', need('resolution')),
    origin: origin.map((v, i) => num(`origin[${i}]`, v)),
    negate: ['1', 'true'].includes(String(out.negate ?? '0').toLowerCase()),
    occupied_thresh: out.occupied_thresh === undefined ? 0.65 : num('occupied_thresh', out.occupied_thresh),
    mode: out.mode ?? 'trinary',
  };
  if (!(meta.resolution > 0)) throw new Error(`map YAML: "resolution" must be positive (got ${meta.resolution})`);
  if ((meta.origin[2] ?? 0) !== 0) throw new Error('map YAML: the origin\'s yaw must be 0: rotated maps are not supported');
  if (meta.mode === 'raw') throw new Error('map YAML: mode "raw" is not supported: use trinary or scale');
  return meta;
}

// A binary (P5) or ascii (P2) PGM as 8-bit grey, scaled as PIL scales it.
export function parsePgm(bytes) {
  let pos = 2;
  const magic = String.fromCharCode(bytes[0], bytes[1]);
  if (magic !== 'P5' && magic !== 'P2') throw new Error('not a PGM image (expected P5 or P2)');
  const token = () => {
    for (;;) {
      while (pos < bytes.length && /\s/.test(String.fromCharCode(bytes[pos]))) pos++;
      if (bytes[pos] !== 0x23) break;  // a # comment to the end of the line
      while (pos < bytes.length && bytes[pos] !== 0x0a) pos++;
    }
    let s = '';
    while (pos < bytes.length && /\d/.test(String.fromCharCode(bytes[pos]))) s += String.fromCharCode(bytes[pos++]);
    if (!s) throw new Error('PGM image: its header or pixel data ends early');
    return Number(s);
  };
  const width = token(), height = token(), maxval = token();
  if (maxval < 1 || maxval > 65535) throw new Error(`PGM image: maxval ${maxval} is not in 1..65535`);
  const grey = new Uint8Array(width * height);
  const scale = (v) => (maxval === 255 ? v : maxval < 256 ? Math.round((v / maxval) * 255) : Math.min(255, Math.round((v / maxval) * 65535)));
  if (magic === 'P5') pos++;
  for (let i = 0; i < grey.length; i++) {
    let v;
    if (magic === 'P2') v = token();
    else if (maxval < 256) v = bytes[pos++];
    else { v = (bytes[pos] << 8) | bytes[pos + 1]; pos += 2; }
    if (v === undefined || Number.isNaN(v)) throw new Error('PGM image: fewer pixels than its header promises');
    grey[i] = scale(v);
  }
  return { width, height, grey };
}

// RGBA pixels to grey with PIL's convert("L") weights (alpha ignored, as on the server).
export function greyFromRgba(rgba, width, height) {
  const grey = new Uint8Array(width * height);
  for (let i = 0; i < grey.length; i++)
    grey[i] = (rgba[4 * i] * 19595 + rgba[4 * i + 1] * 38470 + rgba[4 * i + 2] * 7471 + 0x8000) >> 16;
  return { width, height, grey };
}

// The inline map an uploaded ROS map becomes: its image's extent and its cells.
export function mapFromRos(meta, image) {
  const cells = new Uint8Array(image.width * image.height);
  let free = 0;
  for (let i = 0; i < cells.length; i++) {
    let p = (255 - image.grey[i]) / 255;
    if (meta.negate) p = 1 - p;
    cells[i] = p > meta.occupied_thresh ? 1 : 0;
    free += 1 - cells[i];
  }
  if (!free) throw new Error('the map has no free pixel: check negate and occupied_thresh');
  const [ox, oy] = meta.origin;
  return {
    dimension: 2,
    bounds: { min: [ox, oy], max: [ox + image.width * meta.resolution, oy + image.height * meta.resolution] },
    obstacles: [],
    occupancy: { resolution: meta.resolution, origin: [ox, oy], width: image.width, height: image.height, runs: encodeRuns(cells) },
  };
}

// The browser's half: the chosen files (a YAML and the image it names, or a JSON map) to
// an inline map.
export async function mapFromFiles(files) {
  const list = [...files];
  const json = list.find((f) => /\.json$/i.test(f.name));
  if (json) return vectorMapFromJson(JSON.parse(await json.text()));
  const yaml = list.find((f) => /\.ya?ml$/i.test(f.name));
  if (!yaml) throw new Error('choose a JSON map, or a ROS map\'s YAML file together with its image');
  const meta = parseRosYaml(await yaml.text());
  const base = meta.image.split('/').pop();
  const img = list.find((f) => f.name === base);
  if (!img) throw new Error(`the YAML names the image "${meta.image}": choose it together with the YAML`);
  if (/\.pgm$/i.test(img.name)) return mapFromRos(meta, parsePgm(new Uint8Array(await img.arrayBuffer())));
  const bitmap = await createImageBitmap(img, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d');
  ctx.drawImage(bitmap, 0, 0);
  const rgba = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
  return mapFromRos(meta, greyFromRgba(rgba, bitmap.width, bitmap.height));
}

// A JSON map the studio can edit and send inline: 2-D, no files named inside it.
export function vectorMapFromJson(m) {
  if (!m || typeof m !== 'object' || !m.bounds) throw new Error('not a map: a JSON map has "bounds" and "obstacles" (FORMATS.md)');
  if ((m.dimension ?? 2) !== 2) throw new Error('only 2-D maps can be uploaded and edited here');
  if (typeof m.occupancy === 'string') throw new Error(`the map names an occupancy file ("${m.occupancy}"): upload that ROS map's YAML and image instead`);
  // The server's checks, said before anything is shown: bounds of two finite numbers each, min below max.
  const { min, max } = m.bounds;
  const pair = (v) => Array.isArray(v) && v.length === 2 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
  if (!pair(min) || !pair(max)) throw new Error('"bounds" must be {"min": [x, y], "max": [x, y]} in metres');
  for (const [i, axis] of [[0, 'x'], [1, 'y']])
    if (!(min[i] < max[i])) throw new Error(`"bounds": min ${axis} (${min[i]}) must be below max ${axis} (${max[i]})`);
  if (m.obstacles !== undefined && !Array.isArray(m.obstacles)) throw new Error('"obstacles" must be a list');
  const out = { dimension: 2, bounds: m.bounds, obstacles: m.obstacles ?? [] };
  if (m.occupancy) out.occupancy = m.occupancy;
  if (m.sdf_resolution) out.sdf_resolution = m.sdf_resolution;
  return out;
}
