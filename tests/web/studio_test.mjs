// The studio in a real browser (Debian's chromium driven by playwright-core) against a real
// server: it loads with the default map, plans a run and draws its trees and solution, keeps
// the scenario in the URL, offers only the models a map fits, pauses / steps / resumes a
// run, and shows the server's message for bad input.
//
//   node tests/web/studio_test.mjs SERVER_BINARY SOURCE_DIR
import assert from 'node:assert/strict';
import { startServer, launchBrowser, suite, href, waitStatus, statusOf, screenshotPixels, inkOf } from './support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser();
const { check, finish } = suite('studio', browser, server);
const status = statusOf;

// Pixels of the canvas: bluish ones (the forward tree; the map itself is grey, start green,
// goal red) and near-black ones (the solution, drawn over everything).
const countPixels = (page, kind) =>
  page.evaluate((kind) => {
    const c = document.getElementById('canvas');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
      if (kind === 'blue' ? b > r + 40 && b > g + 10
          : kind === 'grey' ? Math.abs(r - 90) < 20 && Math.abs(g - 90) < 20 && Math.abs(b - 90) < 20
          : r < 40 && g < 40 && b < 40) n++;
    }
    return n;
  }, kind);

await check('loads with the default map and every planner', async (page) => {
  await page.goto(base);
  await waitStatus(page, /^ready$/);
  assert.equal(await page.locator('#map').inputValue(), 'bugtrap');
  assert.ok((await page.locator('#map option').count()) >= 11);
  assert.equal(await page.locator('#planner option').count(), 7);
  assert.deepEqual(await page.locator('#model option').allTextContents(), ['unicycle', 'bicycle']);
});

await check('plans a run, draws its trees and solution, shares the scenario in the URL', async (page) => {
  // Without guidance the trees spread (with it they follow the answer, under its line).
  await page.goto(`${base}/?map=forest&seed=3&deterministic=true&p.guidance=false`);
  await waitStatus(page, /^ready$/);
  assert.equal(await page.locator('#deterministic').isChecked(), true);
  const blueBefore = await countPixels(page, 'blue');
  const blackBefore = await countPixels(page, 'black');
  await page.click('#plan');
  await waitStatus(page, /solved$/);
  assert.match(await page.locator('#result').textContent(), /length\d+\.\d m/);
  // What the screen shows (a screenshot, not the canvas's own pixels) is a drawn map.
  const screen = inkOf(await screenshotPixels(page, page.getByTestId('map-canvas')));
  assert.ok(screen.colours > 40 && screen.ink > 0.05, `the map on screen is nearly blank: ${JSON.stringify(screen)}`);
  assert.ok((await countPixels(page, 'blue')) > blueBefore + 50, 'no forward tree drawn');
  assert.ok((await countPixels(page, 'black')) > blackBefore + 50, 'no solution drawn');
  // Plots of speed, turning and jerk over time (uPlot) appear with the answer.
  assert.equal(await page.locator('#plots canvas').count(), 3);
  assert.deepEqual(await page.locator('#plots > div').evaluateAll((ds) => ds.map((d) => d.dataset.plot)),
                   ['speed (m/s)', 'yaw rate (rad/s)', 'jerk (m/s³)']);
  // The GP panel shows the last window's maps.
  assert.match(await page.locator('#gp-caption').textContent(), /worker \d+ \((forward|backward)\), \d+ candidates/);
  const gpColours = await page.evaluate(() => {
    const c = document.getElementById('gp-acquisition');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 16) seen.add(`${d[i]},${d[i + 1]},${d[i + 2]}`);
    return seen.size;
  });
  assert.ok(gpColours > 8, `the acquisition map is flat (${gpColours} colours)`);
  // The timeline: at its start the trees are gone, at the end they are back.
  const events = Number(await page.locator('#scrub').getAttribute('max'));
  assert.ok(events > 10, `only ${events} events`);
  assert.match(await page.locator('#scrub-label').textContent(), /\(live\)/);
  await page.locator('#scrub').fill('1');
  await page.waitForFunction(() => /^event 1 of/.test(document.getElementById('scrub-label').textContent));
  await page.waitForTimeout(100);
  assert.ok((await countPixels(page, 'blue')) <= blueBefore + 5, 'trees drawn at the start of the timeline');
  await page.locator('#scrub').fill(String(events));
  await page.waitForFunction(() => /\(live\)/.test(document.getElementById('scrub-label').textContent));
  await page.waitForTimeout(100);
  assert.ok((await countPixels(page, 'blue')) > blueBefore + 50, 'trees missing at the end of the timeline');
  // Replay: one event at a time with its caption, the keyboard too, then a timed replay to the end.
  await page.locator('#scrub').fill('1');
  await page.waitForFunction(() => /^event 1 of/.test(document.getElementById('scrub-label').textContent));
  assert.match(await page.getByTestId('caption').textContent(), /^The run starts: bowconnect with the unicycle model/);
  await page.getByTestId('replay-next').click();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /^event 3 of/.test(document.getElementById('scrub-label').textContent));
  assert.match(await page.getByTestId('caption').textContent(), /worker \d/);
  // Mid-run, the last window's rollouts are in the map (grey where they stay clear).
  for (let i = 0; i < 40 && !/plans a window/.test(await page.getByTestId('caption').textContent()); i++)
    await page.keyboard.press('ArrowRight');
  assert.match(await page.getByTestId('caption').textContent(), /plans a window/);
  await page.waitForTimeout(100);
  const rolloutGrey = await countPixels(page, 'grey');
  assert.ok(rolloutGrey > 30, `no rollouts drawn (${rolloutGrey} grey pixels)`);
  await page.selectOption('#replay-speed', '4');
  await page.getByTestId('replay').click();
  await page.waitForFunction(() => /\(live\)/.test(document.getElementById('scrub-label').textContent), null, { timeout: 20000 });
  assert.match(await page.getByTestId('caption').textContent(), /^Done: solved in/);
  const url = new URL(await href(page));
  assert.equal(url.searchParams.get("map"), "forest");
  assert.equal(url.searchParams.get('seed'), '3');
  assert.ok(url.searchParams.get('start'), 'start not in the URL');
});

await check('the parameters panel follows the planner, and its values reach the URL and the run', async (page) => {
  await page.goto(`${base}/?map=forest&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await page.click('#params-panel summary');
  const windowInput = page.locator('#params input[data-param="window_s"]');
  assert.equal(await windowInput.inputValue(), '3');
  await windowInput.fill('2');
  await windowInput.dispatchEvent('change');
  assert.equal(new URL(await href(page)).searchParams.get('p.window_s'), '2');
  // A boolean is a checkbox, and what it sets the server takes (it refuses 0 and 1).
  const aim = page.locator('#params input[data-param="aim_first"]');
  assert.equal(await aim.getAttribute('type'), 'checkbox');
  assert.equal(await aim.isChecked(), true);
  await aim.uncheck();
  assert.equal(new URL(await href(page)).searchParams.get('p.aim_first'), 'false');
  assert.equal(await page.locator('#params input[data-param="workers"]').getAttribute('step'), '1');
  await page.click('#plan');
  await waitStatus(page, /solved$/);
  // The OMPL planners have their own table.
  await page.selectOption('#planner', 'rrt');
  assert.equal(await page.locator('#params input[data-param="window_s"]').count(), 0);
  assert.equal(await page.locator('#params input[data-param="max_control_steps"]').count(), 1);
  assert.equal(new URL(await href(page)).searchParams.get('p.window_s'), null);
  // A value out of range is refused by the panel, as the server would; what only the server
  // checks (one parameter against another) comes back as its message.
  await page.selectOption('#planner', 'bowconnect');
  await page.locator('#params input[data-param="window_s"]').fill('99');
  await page.locator('#params input[data-param="window_s"]').dispatchEvent('change');
  await waitStatus(page, /^window_s must be between 0\.3 and 10$/);
  assert.equal(new URL(await href(page)).searchParams.get('p.window_s'), null);
  await page.locator('#params input[data-param="commit_s"]').fill('4');
  await page.locator('#params input[data-param="commit_s"]').dispatchEvent('change');
  await page.click('#plan');
  await waitStatus(page, /error: params\.commit_s must not exceed params\.window_s/);
});

await check('exports the trajectory as JSON and CSV, the tree, and a PNG', async (page) => {
  await page.goto(`${base}/?map=forest&deterministic=true&seed=2`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /solved$/);
  const read = async (testid) => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId(testid).click()]);
    const stream = await dl.createReadStream();
    const chunks = [];
    for await (const c of stream) chunks.push(c);
    return { name: dl.suggestedFilename(), body: Buffer.concat(chunks) };
  };
  const json = JSON.parse((await read('export-json')).body.toString());
  assert.ok(json.states.length > 10 && json.controls.length === json.states.length - 1);
  const csv = (await read('export-csv')).body.toString().trim().split('\n');
  assert.equal(csv[0], 't,x,y,theta,v,omega,v_cmd,omega_cmd');
  assert.equal(csv.length, json.states.length + 1);
  const tree = JSON.parse((await read('export-tree')).body.toString());
  assert.ok(tree.workers.length >= 1 && tree.workers[0].edges.length > 0);
  const png = await read('export-png');
  assert.equal(png.body.subarray(1, 4).toString(), 'PNG');
});

await check('saves a scenario and loads it back', async (page) => {
  await page.goto(`${base}/?map=nonconvex&planner=bow&seed=7&start=3,4,0.5&p.window_s=2.5`);
  await waitStatus(page, /^ready$/);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('save-scenario').click()]);
  const path = await dl.path();
  const doc = JSON.parse(await (await import('node:fs/promises')).readFile(path, 'utf8'));
  assert.equal(doc.format, 'bowconnect-studio-scenario');
  assert.equal(doc.scenario.map, 'nonconvex');
  assert.equal(doc.problem.planner, 'bow');
  assert.equal(doc.problem.params.window_s, 2.5);
  assert.deepEqual(doc.problem.start, [3, 4, 0.5]);
  // Load it into a fresh page showing another map.
  await page.goto(`${base}/?map=forest`);
  await waitStatus(page, /^ready$/);
  await page.getByTestId('load-scenario').setInputFiles(path);
  await page.waitForURL(/map=nonconvex/);
  await waitStatus(page, /^ready$/);
  assert.equal(await page.locator('#planner').inputValue(), 'bow');
  assert.equal(await page.locator('#seed').inputValue(), '7');
  assert.equal(new URL(await href(page)).searchParams.get('p.window_s'), '2.5');
  // Something else is refused with a message.
  await page.getByTestId('load-scenario').setInputFiles({ name: 'x.json', mimeType: 'application/json', buffer: Buffer.from('{"a": 1}') });
  await waitStatus(page, /error: not a saved studio scenario/);
});

await check('edits the world: add, undo, redo, delete, revert; the edited map is what is planned in', async (page) => {
  await page.goto(`${base}/?map=forest&deterministic=true`);
  await waitStatus(page, /^ready$/);
  const info = await (await fetch(`${base}/api/maps/forest`)).json();
  const b = info.bounds;
  const client = async ([wx, wy]) => {
    const r = await page.locator('#canvas').boundingBox();
    return [r.x + ((wx - b.min[0]) / (b.max[0] - b.min[0])) * r.width, r.y + ((b.max[1] - wy) / (b.max[1] - b.min[1])) * r.height];
  };
  const drag = async (from, to) => {
    const [x0, y0] = await client(from), [x1, y1] = await client(to);
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    await page.mouse.move(x1, y1);
    await page.mouse.up();
  };
  // (location.href, not page.url(): playwright learns of replaceState a moment later.)
  const obstacles = async () => {
    const c = new URL(await page.evaluate(() => location.href)).searchParams.get('custom');
    return c ? JSON.parse(c).obstacles.length : null;
  };
  const n0 = info.map.obstacles.length;
  assert.equal(await obstacles(), null);
  // A rectangle over the start: the server refuses the edited world's start.
  await page.selectOption('#tool', 'rect');
  await drag([0.5, 0.5], [1.6, 1.6]);
  assert.equal(await obstacles(), n0 + 1);
  await page.click('#plan');
  await waitStatus(page, /error: start is inside an obstacle/);
  // Undo takes it away again, back to the built-in map (the planner then solves); redo
  // brings it back.
  await page.click('#undo');
  assert.equal(await obstacles(), null);
  await page.click('#redo');
  assert.equal(await obstacles(), n0 + 1);
  await page.keyboard.press('Control+z');
  assert.equal(await obstacles(), null);
  await page.click('#plan');
  await waitStatus(page, /solved$/);
  // A circle, then delete it by clicking inside it.
  await page.selectOption('#tool', 'circle');
  await drag([10, 3], [10.8, 3]);
  assert.equal(await obstacles(), n0 + 1);
  await page.selectOption('#tool', 'delete');
  await drag([10.1, 3.1], [10.1, 3.1]);
  assert.equal(await obstacles(), n0);
  await page.click('#revert');
  assert.equal(await obstacles(), null);
  // Place: a drag from a point sets the start there, heading along the drag; a shift-drag
  // sets the goal and its radius.
  await page.selectOption('#tool', 'place');
  await drag([3, 3], [3, 5]);
  let q = new URL(await href(page)).searchParams;
  const [sx, sy, sh] = q.get('start').split(',').map(Number);
  assert.ok(Math.abs(sx - 3) < 0.1 && Math.abs(sy - 3) < 0.1 && Math.abs(sh - Math.PI / 2) < 0.1, q.get('start'));
  await page.keyboard.down('Shift');
  await drag([18, 18], [18.8, 18]);
  await page.keyboard.up('Shift');
  q = new URL(await href(page)).searchParams;
  assert.ok(Math.abs(Number(q.get('goalRadius')) - 0.8) < 0.1, q.get('goalRadius'));
  assert.ok(Math.abs(Number(q.get('goal').split(',')[0]) - 18) < 0.1, q.get('goal'));
  await page.click('#plan');
  await waitStatus(page, /solved$/);
});

await check('compares planners on the scenario: a table and overlaid trajectories', async (page) => {
  await page.goto(`${base}/?map=forest&seed=2`);
  await waitStatus(page, /^ready$/);
  await page.locator('#compare-planners input[data-compare="kpiece"]').check();
  await page.getByTestId('compare-button').click();
  await waitStatus(page, /^compared 4 planners$/, 120000);
  const rows = await page.locator('#compare-table tr').allTextContents();
  assert.equal(rows.length, 5);
  for (const name of ['bowconnect', 'bow', 'rrt', 'kpiece']) assert.ok(rows.some((r) => r.includes(name)), `${name} missing`);
  assert.ok(rows.filter((r) => r.includes('yes')).length >= 3, rows.join(' / '));
});

await check('a 3-D map offers only the quadrotor', async (page) => {
  await page.goto(base);
  await waitStatus(page, /^ready$/);
  await page.selectOption('#map', 'quad-1');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('map') === 'quad-1');
  assert.deepEqual(await page.locator('#model option').allTextContents(), ['quadrotor']);
});

await check('pause, step and resume a run', async (page) => {
  await page.goto(`${base}/?map=forest&deterministic=true&paused=true`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /^run [0-9a-f]+: (queued|running|paused)/);
  await page.getByTestId('step-button').click();
  await waitStatus(page, /paused, \d+ events/);
  const events1 = Number((await status(page)).match(/(\d+) events/)[1]);
  await page.getByTestId('step-button').click();
  await page.waitForFunction((n) => {
    const m = document.getElementById('status').textContent.match(/(\d+) events/);
    return m && Number(m[1]) > n;
  }, events1);
  assert.equal(await page.getByTestId('play-pause').textContent(), 'Resume');
  await page.getByTestId('play-pause').click();
  await waitStatus(page, /solved$/);
});

await check('Plan again cancels the page\'s previous run; the time limit field reaches the URL and the run', async (page) => {
  await page.goto(`${base}/?map=bugtrap&paused=true`);
  await waitStatus(page, /^ready$/);
  assert.equal(await page.getByTestId('time-limit').getAttribute('placeholder'), '5');  // the map's own
  await page.click('#plan');
  await waitStatus(page, /^run [0-9a-f]+: (queued|running|paused)/);
  const first = (await status(page)).match(/^run ([0-9a-f]+)/)[1];
  await page.getByTestId('time-limit').fill('7.5');
  await page.getByTestId('time-limit').dispatchEvent('change');
  assert.match(await href(page), /[?&]timeLimit=7\.5(&|$)/);
  await page.click('#paused');  // the second run goes straight through
  await page.click('#plan');
  await page.waitForFunction((id) => !document.getElementById('status').textContent.startsWith(`run ${id}`), first);
  await waitStatus(page, /^run [0-9a-f]+: /);
  const second = (await status(page)).match(/^run ([0-9a-f]+)/)[1];
  const runStatus = (id) => page.evaluate(async (id) => (await fetch(`/api/runs/${id}`)).json(), id);
  await page.waitForFunction(async (id) => (await (await fetch(`/api/runs/${id}`)).json()).status === 'cancelled', first);
  assert.equal((await runStatus(second)).time_limit_s, 7.5);
  await waitStatus(page, /solved$/);
  // A link with the field opens with it filled in.
  await page.goto(`${base}/?map=bugtrap&timeLimit=3`);
  await waitStatus(page, /^ready$/);
  assert.equal(await page.getByTestId('time-limit').inputValue(), '3');
});

await check('bad input shows the server\'s message', async (page) => {
  // The start inside the trap's west wall.
  await page.goto(`${base}/?map=bugtrap&start=5.25,13,0`);
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /error: start is inside an obstacle/);
});

// Bridges are rare in these small worlds (a tree usually reaches the goal first), so the
// drawing of connection attempts is checked on a run made up here, through render.js itself.
await check('connection attempts are drawn while a run is shown, the bridge in magenta', async (page) => {
  await page.goto(`${base}/?map=forest`);
  await waitStatus(page, /^ready$/);
  const counts = await page.evaluate(async () => {
    const { makeView, setMap, draw } = await import('/src/render.js');
    const canvas = document.createElement('canvas');
    const view = makeView(canvas);
    setMap(view, null, { min: [0, 0], max: [10, 10] });
    const scene = { customMap: { dimension: 2, bounds: { min: [0, 0], max: [10, 10] }, obstacles: [] } };
    const run = (connections, done = null) => ({ id: 'x', trees: new Map(), connections, done, events: [] });
    const magenta = () => {
      const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 180 && d[i + 1] < 60 && d[i + 2] > 110) n++;
      return n;
    };
    const refused = { forward: [2, 2], backward: [3, 3], accepted: false, bridge: [] };
    const bridge = { forward: [2, 8], backward: [8, 8], accepted: true, bridge: [[2, 8], [5, 8.5], [8, 8]] };
    draw(view, scene, run([refused]));
    const onlyRefused = magenta();
    draw(view, scene, run([refused, bridge]));
    const withBridge = magenta();
    draw(view, scene, run([refused, bridge], { solved: true }));
    return { onlyRefused, withBridge, afterDone: magenta() };
  });
  assert.ok(counts.onlyRefused < 60, `a refused attempt drawn as a bridge (${counts.onlyRefused})`);
  assert.ok(counts.withBridge > counts.onlyRefused + 300, JSON.stringify(counts));
  assert.equal(counts.afterDone, 0, 'attempts still drawn over the answer');
});

await check('a link keeps the panel settings and the timeline position of a deterministic run', async (page) => {
  await page.goto(`${base}/?map=forest&seed=5&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await page.selectOption('#tool', 'circle');
  await page.fill('#brush', '0.8');
  await page.locator('#brush').dispatchEvent('change');
  await page.selectOption('#replay-speed', '4');
  await page.uncheck('#animate');
  await page.uncheck('[data-compare="rrt"]');
  await page.check('[data-compare="sst"]');
  await page.keyboard.press('p');  // the keyboard's plan
  await waitStatus(page, /solved$/);
  const n = Number(await page.locator('#scrub').getAttribute('max'));
  const at = Math.floor(n / 2);
  await page.locator('#scrub').fill(String(at));
  await page.waitForFunction((a) => new RegExp(`^event ${a} of`).test(document.getElementById('scrub-label').textContent), at);
  const caption = await page.getByTestId('caption').textContent();
  const link = await href(page);
  const q = new URL(link).searchParams;
  assert.deepEqual([q.get('tool'), q.get('brush'), q.get('speed'), q.get('still'), q.get('compare'), q.get('at')],
                   ['circle', '0.8', '4', 'true', 'bowconnect,bow,sst', String(at)]);
  // Opened elsewhere: the same settings, and the run replayed to the same event.
  const other = await page.context().browser().newPage({ viewport: { width: 1400, height: 1000 } });
  await other.goto(link);
  await waitStatus(other, /solved$/);
  await other.waitForFunction((a) => new RegExp(`^event ${a} of`).test(document.getElementById('scrub-label').textContent), at);
  assert.equal(await other.getByTestId('caption').textContent(), caption);
  assert.equal(await other.locator('#tool').inputValue(), 'circle');
  assert.equal(await other.locator('#brush').inputValue(), '0.8');
  assert.equal(await other.locator('#replay-speed').inputValue(), '4');
  assert.equal(await other.locator('#animate').isChecked(), false);
  assert.equal(await other.locator('[data-compare="rrt"]').isChecked(), false);
  assert.equal(await other.locator('[data-compare="sst"]').isChecked(), true);
  assert.equal(Number(await other.locator('#scrub').getAttribute('max')), n, 'the replayed run has another number of events');
  await other.close();
});

await finish();
