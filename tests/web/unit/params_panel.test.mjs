// params_panel.js: which values join the scenario, and the panel built on a minimal stub of
// document.createElement (elements that keep their children and properties).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { buildParamsPanel, setParam } from '../../../web/src/params_panel.js';

const WINDOW = { name: 'window_s', type: 'number', default: 2.5, min: 0.1, max: 10, description: 'window length' };
const STEPS = { name: 'max_control_steps', type: 'integer', default: 20, min: 1, max: 100, description: 'steps' };
const GP = { name: 'use_gp', type: 'boolean', default: true, description: 'constraint GP' };
const DET = { name: 'deterministic', type: 'boolean', default: false, description: 'one thread, fixed order' };

test('a value other than the default joins the values; the default leaves them', () => {
  const values = {};
  assert.equal(setParam(values, WINDOW, '3'), true);
  assert.deepEqual(values, { window_s: 3 });
  assert.equal(setParam(values, WINDOW, '2.5'), false);
  assert.deepEqual(values, {});
  assert.equal(setParam(values, GP, false), true);
  assert.deepEqual(values, { use_gp: false });
  assert.equal(setParam(values, GP, true), false);
  assert.deepEqual(values, {});
});

test('a cleared or non-numeric field means the default, not 0', () => {
  // A number input reads '' when empty or holding no number.
  for (const raw of ['', '  ', 'abc']) {
    const values = { window_s: 4 };
    assert.equal(setParam(values, WINDOW, raw), false, JSON.stringify(raw));
    assert.deepEqual(values, {}, JSON.stringify(raw));
  }
  const values = {};
  assert.equal(setParam(values, STEPS, '0'), true, 'a typed 0 is a value');
  assert.deepEqual(values, { max_control_steps: 0 });
});

class Element {
  constructor(tag) { Object.assign(this, { tag, children: [], dataset: {} }); }
  append(...c) { this.children.push(...c); }
  replaceChildren(...c) { this.children = c; }
}
// Each test file runs in its own process, so the stub can simply stay.
globalThis.document = { createElement: (tag) => new Element(tag) };

const PLANNER = { name: 'bowconnect', params: [WINDOW, DET, STEPS, GP] };
const inputs = (container) => container.children.map((label) => label.children[1]);

test('one labelled input per parameter but deterministic, showing the value or the default', () => {
  const container = new Element('div');
  container.append(new Element('stale'));
  buildParamsPanel(container, PLANNER, { max_control_steps: 50 }, () => {});
  assert.deepEqual(container.children.map((l) => [l.tag, l.title, l.children[0]]),
    [['label', 'window length', 'window_s'], ['label', 'steps', 'max_control_steps'], ['label', 'constraint GP', 'use_gp']]);
  const [w, s, g] = inputs(container);
  assert.deepEqual([w.dataset.param, w.type, w.min, w.max, w.step, w.value], ['window_s', 'number', 0.1, 10, 'any', 2.5]);
  assert.deepEqual([s.dataset.param, s.type, s.step, s.value], ['max_control_steps', 'number', 1, 50]);
  assert.deepEqual([g.dataset.param, g.type, g.checked], ['use_gp', 'checkbox', true]);
});

test('a change updates the values and calls back; a cleared field shows the default again', () => {
  const container = new Element('div');
  const values = {};
  let changes = 0;
  buildParamsPanel(container, PLANNER, values, () => { changes++; });
  const [w, , g] = inputs(container);
  w.value = '4';
  w.onchange();
  g.checked = false;
  g.onchange();
  assert.deepEqual(values, { window_s: 4, use_gp: false });
  w.value = '';
  w.onchange();
  assert.deepEqual(values, { use_gp: false });
  assert.equal(w.value, 2.5);
  assert.equal(changes, 3);
});

test('no planner, no inputs', () => {
  const container = new Element('div');
  buildParamsPanel(container, undefined, {}, () => {});
  assert.deepEqual(container.children, []);
});

test('a parameter shows only for the models it applies to; workers stop at the server\'s cap; out of range is refused', () => {
  const CAR = { name: 'car_lattice', type: 'boolean', default: true, description: 'cars', applies_to: { turns_in_place: false } };
  const WORKERS = { name: 'workers', type: 'integer', default: 0, min: 0, max: 64, description: 'trees', applies_to: {} };
  const planner = { name: 'bowconnect', params: [WORKERS, CAR] };
  const unicycle = { capabilities: { turns_in_place: true } }, bicycle = { capabilities: { turns_in_place: false } };
  const said = [];
  const names = (model) => {
    const c = new Element('div');
    buildParamsPanel(c, planner, {}, () => {}, { model, maxWorkers: 16, say: (t) => said.push(t) });
    return c;
  };
  assert.deepEqual(inputs(names(unicycle)).map((i) => i.dataset.param), ['workers']);
  const car = names(bicycle);
  assert.deepEqual(inputs(car).map((i) => i.dataset.param), ['workers', 'car_lattice']);
  const workers = inputs(car)[0];
  assert.equal(workers.max, 16);
  workers.value = '64';
  workers.onchange();
  assert.deepEqual(said, ['workers must be a whole number between 0 and 16']);
  assert.equal(workers.value, 0);
});
