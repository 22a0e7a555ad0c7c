// The studio as a teacher uses it (issue 18's findings, each reproduced here first): undo
// stays within its map, exports follow the run shown, a bad or cut-short link loads what is
// valid and says what it ignored, quick Plan presses leave one run, results of another scene
// are cleared or marked, the map keeps its size, paused time is not planning time.
//
//   node tests/web/teacher_test.mjs SERVER_BINARY SOURCE_DIR
import assert from 'node:assert/strict';
import { startServer, launchBrowser, suite, href, waitStatus, statusOf } from './support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser();
const { check, finish } = suite('teacher', browser, server);

// Drags on the map in world coordinates of the map shown.
async function drag(page, from, to) {
  // The map shown: the edited or uploaded one (in the URL), else the built-in one.
  const q = new URL(await href(page)).searchParams;
  const b = q.get('custom') ? JSON.parse(q.get('custom')).bounds : (await (await fetch(`${base}/api/maps/${q.get('map')}`)).json()).bounds;
  const r = await page.locator('#canvas').boundingBox();
  const px = ([x, y]) => [r.x + ((x - b.min[0]) / (b.max[0] - b.min[0])) * r.width, r.y + ((b.max[1] - y) / (b.max[1] - b.min[1])) * r.height];
  await page.mouse.move(...px(from));
  await page.mouse.down();
  await page.mouse.move(...px(to), { steps: 5 });
  await page.mouse.up();
}
const custom = async (page) => new URL(await href(page)).searchParams.get('custom');
async function planToEnd(page) {
  const before = await statusOf(page);
  await page.click('#plan');
  await page.waitForFunction((b) => {
    const t = document.getElementById('status').textContent;
    return t !== b && /(solved|failed)$/.test(t);
  }, before, { timeout: 60000 });
}
async function switchMap(page, name) {
  await page.selectOption('#map', name);
  await page.waitForFunction((n) => new URLSearchParams(location.search).get('map') === n && document.getElementById('status').textContent === 'ready', name);
}

await check('1: undo stays within its map', async (page) => {
  await page.goto(`${base}/?map=bugtrap`);
  await waitStatus(page, /^ready$/);
  await page.selectOption('#tool', 'rect');
  await drag(page, [1, 1], [3, 3]);
  assert.ok(await custom(page), 'the rectangle made no edited map');
  await switchMap(page, 'nonconvex');
  assert.equal(await page.getByTestId('undo').isDisabled(), true, 'Undo offered on a map with no edits');
  await page.getByTestId('undo').click({ force: true });
  await page.keyboard.press('Control+z');
  assert.equal(await custom(page), null, "bugtrap's walls came back over nonconvex");
  assert.equal(await page.locator('#map').inputValue(), 'nonconvex');
  // Edits on the new map undo as before, down to the built-in map (the button is enabled
  // once the page has taken the edit, which on a busy machine is after the drag returns).
  await drag(page, [1, 1], [2, 2]);
  await page.waitForFunction(() => !document.querySelector('[data-testid="undo"]').disabled);
  await page.getByTestId('undo').click();
  assert.equal(await custom(page), null, "the first edit undoes back to the built-in map");
  assert.equal(await page.getByTestId('undo').isDisabled(), true);
  assert.equal(await page.getByTestId('redo').isDisabled(), false);
});

await check('2: exports follow the run shown: off after a map switch, a compare or an upload, working when on', async (page) => {
  await page.goto(`${base}/?map=forest&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await planToEnd(page);
  const exportsOff = () => page.evaluate(() => ['export-traj-json', 'export-traj-csv', 'export-tree'].map((id) => document.getElementById(id).disabled));
  assert.deepEqual(await exportsOff(), [false, false, false]);
  await switchMap(page, 'office');
  assert.deepEqual(await exportsOff(), [true, true, true]);
  await planToEnd(page);
  const download = page.waitForEvent('download');
  await page.getByTestId('export-json').click();
  assert.match((await download).suggestedFilename(), /^trajectory-.*\.json$/);
  await page.uncheck('[data-compare="rrt"]');
  await page.uncheck('[data-compare="bow"]');
  await page.getByTestId('compare-button').click();
  await waitStatus(page, /^compared 1 planners?$/, 60000);
  assert.deepEqual(await exportsOff(), [true, true, true]);
  await page.getByTestId('upload-map').setInputFiles({
    name: 'room.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ dimension: 2, bounds: { min: [0, 0], max: [10, 10] }, obstacles: [] })),
  });
  await waitStatus(page, /^map uploaded/);
  assert.deepEqual(await exportsOff(), [true, true, true]);
});

await check('3: a bad or cut-short link loads what is valid in it and says what it ignored', async (page) => {
  await page.goto(`${base}/?map=forest&p.window_s=abc&seed=4`);
  await waitStatus(page, /^ready/);
  assert.equal(await page.locator('#map').inputValue(), 'forest');
  assert.equal(await page.locator('#seed').inputValue(), '4');
  assert.ok((await page.locator('#model option').count()) > 0, 'empty model selector');
  assert.match(await statusOf(page), /ignored.*p\.window_s/);
  assert.doesNotMatch(await href(page), /window_s/);
  // An edited-map link cut short in the middle of its JSON.
  const map = { dimension: 2, bounds: { min: [0, 0], max: [20, 20] }, obstacles: [{ type: 'rect', min: [8, 8], max: [12, 12] }] };
  const full = `${base}/?map=bugtrap&model=unicycle&seed=7&custom=${encodeURIComponent(JSON.stringify(map))}`;
  await page.goto(full.slice(0, full.length - 20));
  await waitStatus(page, /^ready/);
  assert.equal(await page.locator('#map').inputValue(), 'bugtrap');
  assert.equal(await page.locator('#seed').inputValue(), '7');
  assert.match(await statusOf(page), /ignored.*edited map/);
  assert.equal(await custom(page), null);
  // Names that do not exist, and poses that are not numbers.
  await page.goto(`${base}/?map=atlantis&planner=astar&model=tank&start=a,b&goal=3`);
  await waitStatus(page, /^ready/);
  assert.equal(await page.locator('#map').inputValue(), 'bugtrap');
  assert.equal(await page.locator('#planner').inputValue(), 'bowconnect');
  for (const what of ['map atlantis', 'planner astar', 'model tank', 'start', 'goal']) assert.match(await statusOf(page), new RegExp(`ignored.*${what}`));
  await planToEnd(page);
  assert.match(await statusOf(page), /solved$/);
});

await check('4 and 12: REST as a student and a teacher at a terminal would use it', async (page) => {
  await page.goto(`${base}/`);
  await waitStatus(page, /^ready$/);
  const call = (method, path, body) => page.evaluate(async ({ method, path, body }) => {
    const r = await fetch(path, { method, body });
    return { status: r.status, json: await r.json() };
  }, { method, path, body });
  // A built-in map's name is a whole problem: its own model, poses, radii and time limit.
  const own = (await (await fetch(`${base}/api/maps/bugtrap`)).json()).problem;
  const plan = await call('POST', '/api/plan', JSON.stringify({ map: 'bugtrap' }));
  assert.equal(plan.status, 200, JSON.stringify(plan.json));
  assert.equal(plan.json.solved, true);
  assert.equal(plan.json.model, own.model);
  const run = await call('POST', '/api/runs', JSON.stringify({ map: 'bugtrap', paused: true }));
  assert.equal(run.json.time_limit_s, own.time_limit_s);
  // Controls with no body, an unknown run, and cancel by POST.
  assert.equal((await call('POST', `/api/runs/${run.json.id}/step`)).status, 200);
  const unknown = await call('POST', '/api/runs/no-such-run/step');
  assert.deepEqual([unknown.status, unknown.json.error.code], [404, 'unknown_run']);
  assert.equal((await call('POST', `/api/runs/${run.json.id}/cancel`)).status, 200);
  // An unsolved answer has its metrics, null.
  const walled = { dimension: 2, bounds: { min: [0, 0], max: [10, 10] },
                   obstacles: [{ type: 'rect', min: [6, 3], max: [10, 3.5] }, { type: 'rect', min: [6, 6.5], max: [10, 7] }, { type: 'rect', min: [6, 3], max: [6.5, 7] }] };
  const failed = await call('POST', '/api/plan', JSON.stringify({ map: walled, model: 'unicycle', robot_radius: 0.3, start: [2, 5, 0], goal: [8, 5], goal_radius: 0.3, time_limit_s: 0.2 }));
  assert.equal(failed.json.solved, false);
  assert.equal(failed.json.metrics.length_m, null);
});

await check('5: quick presses of p leave one run on the server', async (page) => {
  await page.goto(`${base}/?map=bugtrap&paused=true`);
  await waitStatus(page, /^ready$/);
  for (let i = 0; i < 9; i++) await page.keyboard.press('p');
  await waitStatus(page, /^run [0-9a-f]+: paused/);
  await page.waitForTimeout(500);
  const health = await (await fetch(`${base}/api/health`)).json();
  assert.equal(health.active_runs, 1, JSON.stringify(health));
  await page.getByTestId('play-pause').click();
  await waitStatus(page, /solved$/, 60000);
});

await check('6: results of another scene are cleared, or marked as the previous scene', async (page) => {
  await page.goto(`${base}/?map=forest&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await planToEnd(page);
  assert.equal(await page.locator('#plots canvas').count(), 3);
  assert.notEqual(await page.locator('#result').textContent(), '');
  // An edit keeps the run on screen but marks it as the scene before.
  await page.selectOption('#tool', 'rect');
  await drag(page, [10, 10], [11, 11]);
  assert.equal(await page.locator('#stale').isVisible(), true, 'no mark on results of the scene before the edit');
  await page.getByTestId('undo').click();
  assert.equal(await page.locator('#stale').isVisible(), false, 'undoing back to the planned scene still marks it stale');
  // Another map clears everything that described the old one.
  await switchMap(page, 'quad-1');
  assert.equal(await page.locator('#plots canvas').count(), 0);
  assert.equal(await page.locator('#result').textContent(), '');
  assert.equal(await page.getByTestId('caption').textContent(), '');
  assert.equal(await page.locator('#gp-caption').textContent(), 'no window yet');
  assert.equal(await page.locator('#stale').isVisible(), false);
});

await check('7: the map keeps its size: cold, paused with a long caption, solved, after an upload', async (page) => {
  await page.goto(`${base}/?map=bugtrap&paused=true`);
  await waitStatus(page, /^ready$/);
  const width = async () => (await page.locator('#canvas').boundingBox()).width;
  const cold = await width();
  await page.click('#plan');
  await waitStatus(page, /paused/);
  await page.getByTestId('step-button').click();
  await page.waitForFunction(() => document.getElementById('caption').textContent.length > 20);
  assert.ok(Math.abs((await width()) - cold) < 1, `paused: ${await width()} vs ${cold}`);
  await page.getByTestId('play-pause').click();
  await waitStatus(page, /solved$/, 60000);
  assert.ok(Math.abs((await width()) - cold) < 1, `solved: ${await width()} vs ${cold}`);
  await page.getByTestId('upload-map').setInputFiles({
    name: 'a-map-file-with-a-long-name-for-the-file-input.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ dimension: 2, bounds: { min: [0, 0], max: [20, 20] }, obstacles: [] })),
  });
  await waitStatus(page, /^map uploaded/);
  assert.ok(Math.abs((await width()) - cold) < 1, `uploaded: ${await width()} vs ${cold}`);
});

await check('8: paused time is reported apart from planning time', async (page) => {
  await page.goto(`${base}/?map=forest&paused=true&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /paused/);
  await page.waitForTimeout(1500);
  await page.getByTestId('play-pause').click();
  await waitStatus(page, /solved$/, 60000);
  const m = /planned in ([0-9.]+) s.*paused ([0-9.]+) s/.exec(await statusOf(page));
  assert.ok(m, await statusOf(page));
  assert.ok(Number(m[2]) >= 1.4 && Number(m[1]) < 1.4, await statusOf(page));
});

await check('9: a paused run can be stepped through event by event; Resume follows it live; slow replay is readable', async (page) => {
  await page.goto(`${base}/?map=forest&paused=true&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /paused/);
  const label = () => page.locator('#scrub-label').textContent();
  // Right arrow at the live end of a paused run steps the planner; the event buttons work.
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /event ([1-9]\d*) of/.test(document.getElementById('scrub-label').textContent));
  assert.equal(await page.getByTestId('replay-back').isDisabled(), false, 'event stepping is off while paused');
  await page.getByTestId('step-button').click();
  await page.waitForFunction(() => Number(/of (\d+)/.exec(document.getElementById('scrub-label').textContent)?.[1]) > 3);
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  assert.doesNotMatch(await label(), /live/);
  const back = Number(/event (\d+)/.exec(await label())[1]);
  assert.equal(back, Number(/of (\d+)/.exec(await label())[1]) - 2);
  // Resume goes live again, and the run ends on screen.
  await page.getByTestId('play-pause').click();
  await waitStatus(page, /solved$/, 60000);
  assert.match(await label(), /\(live\)$/);
  // 1 event a second: after 2.5 s the replay has shown about 3 events, not hundreds.
  await page.selectOption('#replay-speed', 'e1');
  await page.getByTestId('replay').click();
  await page.waitForTimeout(2500);
  const shown = Number(/event (\d+)/.exec(await label())[1]);
  assert.ok(shown >= 1 && shown <= 4, await label());
  assert.match(await page.getByTestId('caption').textContent(), /\S/);
});

await check('13: a comparison can be cancelled, holds Plan meanwhile, shows limits and one colour per planner', async (page) => {
  await page.goto(`${base}/?map=forest&seed=2&compare=bowconnect,rrt,sst`);
  await waitStatus(page, /^ready$/);
  await page.getByTestId('compare-button').click();
  await waitStatus(page, /^comparing: (rrt|sst)/, 60000);
  assert.equal(await page.locator('#plan').isDisabled(), true, 'Plan offered while comparing');
  assert.equal(await page.getByTestId('compare-button').textContent(), 'Cancel comparison');
  await page.getByTestId('compare-button').click();
  await waitStatus(page, /^comparison cancelled after [1-3] of 3 planners$/, 30000);
  assert.equal(await page.locator('#plan').isDisabled(), false);
  const health = await (await fetch(`${base}/api/health`)).json();
  assert.equal(health.active_runs, 0, JSON.stringify(health));
  const header = await page.locator('#compare-table tr').first().textContent();
  assert.match(header, /limit \(s\)/);
  const swatch = (name) => page.locator('#compare-table tr').filter({ has: page.locator('td:nth-child(2)', { hasText: new RegExp(`^${name}$`) }) })
    .locator('.swatch').evaluate((e) => e.style.background);
  const bc = await swatch('bowconnect');
  // The same planner keeps its colour when another set is compared.
  await page.uncheck('[data-compare="bowconnect"]');
  await page.uncheck('[data-compare="sst"]');
  await page.check('[data-compare="bow"]');
  await page.check('[data-compare="bowconnect"]');
  await page.getByTestId('compare-button').click();
  await waitStatus(page, /^compared 3 planners$/, 60000);
  assert.equal(await swatch('bowconnect'), bc);
  assert.notEqual(await swatch('bow'), bc);
});

await check('10: the GP panel labels its axes with the controls, has colour bars and the chosen candidate', async (page) => {
  await page.setViewportSize({ width: 1366, height: 768 });  // a projector's
  await page.goto(`${base}/?map=forest&paused=true&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /paused/);
  await page.getByTestId('step-button').click();
  await page.waitForFunction(() => document.getElementById('gp-caption').textContent !== 'no window yet');
  const fig = page.locator('#gp-acquisition').locator('xpath=..');
  assert.match(await fig.locator('.gp-x').textContent(), /v_cmd \(m\/s\)/);
  assert.match(await fig.locator('.gp-y').textContent(), /^-?[\d.]+omega_cmd \(rad\/s\)[\d.]+$/);
  assert.match(await fig.locator('.gp-bar').textContent(), /^-?[\d.]+-?[\d.]+$/);
  assert.match(await page.locator('#gp-caption').textContent(), /chosen #\d+: v_cmd -?[\d.]+ m\/s, omega_cmd -?[\d.]+ rad\/s|none feasible/);
  // Beside the map, not below the fold.
  const gp = await page.locator('#gp').boundingBox(), map = await page.locator('#canvas').boundingBox();
  assert.ok(gp.x >= map.x + map.width && gp.y + gp.height < 768, `GP panel at ${JSON.stringify(gp)}, map ${JSON.stringify(map)}`);
});

await check('11: start and goal moves undo; a 3-D map offers no drawing tools and takes altitudes', async (page) => {
  await page.goto(`${base}/?map=forest`);
  await waitStatus(page, /^ready$/);
  const q = async (k) => new URL(await href(page)).searchParams.get(k);
  const before = await q('start');
  await drag(page, [5, 5], [5, 7]);
  assert.notEqual(await q('start'), before);
  await page.getByTestId('undo').click();
  assert.equal(await q('start'), before);
  await page.goto(`${base}/?map=quad-1&tool=rect`);
  await waitStatus(page, /^ready$/);
  assert.equal(await page.locator('#tool').inputValue(), 'place');
  assert.equal(await page.locator('#tool option[value=rect]').evaluate((o) => o.disabled), true);
  assert.equal(await page.getByTestId('start-z').isVisible(), true);
  assert.equal(await page.getByTestId('start-z').inputValue(), '1');
  const ownZ = (await q('goal')).split(',')[2];
  await page.getByTestId('goal-z').fill('1.5');
  await page.getByTestId('goal-z').dispatchEvent('change');
  assert.equal((await q('goal')).split(',')[2], '1.5');
  await page.getByTestId('goal-z').fill('40');
  await page.getByTestId('goal-z').dispatchEvent('change');
  assert.match(await statusOf(page), /goal altitude refused: give a height between 0 and 4 m/);
  assert.equal((await q('goal')).split(',')[2], '1.5');
  await page.getByTestId('undo').click();
  assert.equal((await q('goal')).split(',')[2], ownZ);
  assert.equal(await page.getByTestId('goal-z').inputValue(), ownZ);
  await planToEnd(page);
  assert.match(await statusOf(page), /solved$/);
  // Back on a planar map the tools return and the altitudes go.
  await switchMap(page, 'bugtrap');
  assert.equal(await page.locator('#tool option[value=rect]').evaluate((o) => o.disabled), false);
  assert.equal(await page.getByTestId('start-z').isVisible(), false);
});

await check('the map is explained: its description, a legend of what is drawn, a scale bar, metrics for people', async (page) => {
  await page.goto(`${base}/?map=bugtrap&deterministic=true`);
  await waitStatus(page, /^ready$/);
  const info = await (await fetch(`${base}/api/maps/bugtrap`)).json();
  assert.equal(await page.getByTestId('map-description').textContent(), info.description);
  const legend = () => page.getByTestId('legend').textContent();
  assert.match(await legend(), /obstacle.*each metre of clearance.*start.*goal \(radius 0\.30 m\).*\d+(\.\d)? m$/);
  await planToEnd(page);
  assert.match(await legend(), /forward tree.*backward tree|forward tree/);
  assert.match(await legend(), /trajectory speed, 0 to [\d.]+ m\/s/);
  const result = await page.getByTestId('result').textContent();
  assert.match(result, /length\d+\.\d m/);
  assert.doesNotMatch(result, /\d\.\d{5,}/, 'a metric printed with all its digits');
  assert.equal((result.match(/length/g) ?? []).length, 1);
});

await check('the panel refuses what the server would: workers past its cap, car parameters for the unicycle, inverted bounds', async (page) => {
  await page.goto(`${base}/?map=forest&model=unicycle`);
  await waitStatus(page, /^ready$/);
  await page.locator('#params-panel summary').click();
  assert.equal(await page.locator('[data-param=car_lattice]').count(), 0, 'a car parameter offered for the unicycle');
  await page.selectOption('#model', 'bicycle');
  assert.equal(await page.locator('[data-param=car_lattice]').count(), 1);
  const workers = page.locator('[data-param=workers]');
  assert.equal(await workers.getAttribute('max'), '16');
  await workers.fill('64');
  await workers.dispatchEvent('change');
  assert.match(await statusOf(page), /workers must be (a whole number )?between 0 and 16/);
  assert.doesNotMatch(await href(page), /p\.workers/);
  await page.getByTestId('upload-map').setInputFiles({
    name: 'upside-down.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ dimension: 2, bounds: { min: [0, 10], max: [10, 0] }, obstacles: [] })),
  });
  await waitStatus(page, /^upload refused: "bounds": min y \(10\) must be below max y \(0\)$/);
});

await check('a goal no way reaches is said as the run starts', async (page) => {
  const walled = { dimension: 2, bounds: { min: [0, 0], max: [10, 10] },
                   obstacles: [{ type: 'rect', min: [6, 3], max: [10, 3.5] }, { type: 'rect', min: [6, 6.5], max: [10, 7] }, { type: 'rect', min: [6, 3], max: [6.5, 7] }] };
  await page.goto(`${base}/?map=bugtrap&model=unicycle&start=2,5,0&goal=8,5&timeLimit=1&custom=${encodeURIComponent(JSON.stringify(walled))}`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await page.getByTestId('hint').waitFor({ state: 'visible', timeout: 10000 });
  assert.match(await page.getByTestId('hint').textContent(), /goal cannot be reached.*radius 0\.30 m/);
  await waitStatus(page, /failed$/, 30000);
  // Another scene, another answer: the hint goes with the run.
  await switchMap(page, 'forest');
  assert.equal(await page.getByTestId('hint').isVisible(), false);
});

await finish();
