// Uploaded ROS maps: the YAML, PGM decoding, PIL's grey, and the server's occupancy rule.
import test from 'node:test';
import assert from 'node:assert/strict';
import { parseRosYaml, parsePgm, greyFromRgba, mapFromRos, vectorMapFromJson } from '../../../web/src/ros_map.js';
import { decodeRuns } from '../../../web/src/occupancy.js';

test('parses map_server YAML with defaults and comments', () => {
  const m = parseRosYaml('# a map\nimage: maps/intel.pgm\nresolution: 0.05  # metres\norigin: [-10.5, 3, 0.0]\nnegate: 0\n');
  assert.deepEqual(m, { image: 'maps/intel.pgm', resolution: 0.05, origin: [-10.5, 3, 0], negate: false, occupied_thresh: 0.65, mode: 'trinary' });
  assert.equal(parseRosYaml('image: a.png\nresolution: 1\norigin: [0, 0]\nnegate: 1\noccupied_thresh: 0.5\n').negate, true);
});

test('refuses YAML it cannot honour, saying why', () => {
  const ok = 'image: a.png\nresolution: 0.1\norigin: [0, 0, 0]\n';
  assert.throws(() => parseRosYaml(ok.replace('image: a.png\n', '')), /"image" is missing/);
  assert.throws(() => parseRosYaml(ok.replace('0.1', 'fine')), /"resolution" must be a number \(got "fine"\)/);
  assert.throws(() => parseRosYaml(ok.replace('0.1', '-1')), /"resolution" must be positive/);
  assert.throws(() => parseRosYaml(ok.replace('[0, 0, 0]', '[0, 0, 0.5]')), /yaw must be 0/);
  assert.throws(() => parseRosYaml(ok.replace('[0, 0, 0]', '[0]')), /"origin" must be \[x, y, yaw\]/);
  assert.throws(() => parseRosYaml(ok + 'mode: raw\n'), /mode "raw" is not supported/);
  assert.throws(() => parseRosYaml(ok + '- a list item\n'), /cannot read the line/);
});

test('decodes P5 and P2 PGMs, scaling other maxvals as PIL does', () => {
  const p5 = new Uint8Array([...new TextEncoder().encode('P5\n# c\n3 1\n255\n'), 0, 128, 255]);
  assert.deepEqual(parsePgm(p5), { width: 3, height: 1, grey: Uint8Array.from([0, 128, 255]) });
  const p2 = new TextEncoder().encode('P2 2 2 15\n0 15\n7 8\n');
  assert.deepEqual([...parsePgm(p2).grey], [0, 255, 119, 136]);  // round(7 / 15 * 255) = 119
  assert.throws(() => parsePgm(new TextEncoder().encode('P6 1 1 255 xxx')), /not a PGM/);
  assert.throws(() => parsePgm(new TextEncoder().encode('P2 2 2 255\n1 2 3')), /ends early/);
});

test('grey uses PIL weights; occupied when (255 - v) / 255 > occupied_thresh', () => {
  assert.deepEqual([...greyFromRgba([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 0], 3, 1).grey], [76, 150, 29]);
  const meta = { resolution: 0.5, origin: [1, 2, 0], negate: false, occupied_thresh: 0.65 };
  // v <= 89 is occupied at the default threshold.
  const map = mapFromRos(meta, { width: 4, height: 1, grey: Uint8Array.from([89, 90, 0, 255]) });
  assert.deepEqual(map.bounds, { min: [1, 2], max: [3, 2.5] });
  assert.deepEqual([...decodeRuns(map.occupancy)], [1, 0, 1, 0]);
  assert.deepEqual(map.occupancy.runs, [0, 1, 1, 1, 1]);
  const neg = mapFromRos({ ...meta, negate: true }, { width: 2, height: 1, grey: Uint8Array.from([166, 165]) });
  assert.deepEqual([...decodeRuns(neg.occupancy)], [1, 0]);
  assert.throws(() => mapFromRos(meta, { width: 1, height: 1, grey: Uint8Array.from([0]) }), /no free pixel/);
});

test('JSON maps: 2-D vector maps only, naming no files', () => {
  const m = { dimension: 2, bounds: { min: [0, 0], max: [5, 5] }, obstacles: [{ type: 'circle', center: [1, 1], radius: 0.5 }], name: 'x' };
  assert.deepEqual(vectorMapFromJson(m), { dimension: 2, bounds: m.bounds, obstacles: m.obstacles });
  assert.throws(() => vectorMapFromJson({ ...m, dimension: 3 }), /only 2-D maps/);
  assert.throws(() => vectorMapFromJson({ ...m, bounds: { min: [0, 10], max: [10, 0] } }), /min y \(10\) must be below max y \(0\)/);
  assert.throws(() => vectorMapFromJson({ ...m, bounds: { min: [0], max: [10, 10] } }), /"bounds" must be/);
  assert.throws(() => vectorMapFromJson({ ...m, obstacles: 'none' }), /"obstacles" must be a list/);
  assert.throws(() => vectorMapFromJson({ ...m, occupancy: 'intel.yaml' }), /names an occupancy file/);
  assert.throws(() => vectorMapFromJson({ obstacles: [] }), /not a map/);
});
