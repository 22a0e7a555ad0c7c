// The studio on a busy machine: with two processes hogging both cores, the default scenario
// and every map's default problem solve in the studio, watched as a user watches them (the
// page's own stream settings, the trees drawn), 10 times out of 10 within the problem's own
// time limit. The test starts its load and stops it; ctest runs it alone (RUN_SERIAL), so
// the hogs are the only other work.
//
//   node tests/web/busy_machine_test.mjs SERVER_BINARY SOURCE_DIR [RUNS_PER_PROBLEM]
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { startServer, launchBrowser, suite, waitStatus, statusOf } from './support/harness.mjs';

const [serverBin, src, runsArg] = process.argv.slice(2);
const runs = Number(runsArg ?? 10);

// Two busy loops at normal priority, one per core: the load a shared teaching machine has.
const hogs = [0, 1].map(() => spawn(process.execPath, ['-e', 'for (;;) {}'], { stdio: 'ignore' }));
const stopHogs = () => { for (const h of hogs) h.kill('SIGKILL'); };
process.on('exit', stopHogs);

const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser(['--use-angle=swiftshader', '--enable-unsafe-swiftshader']);
const { check, finish } = suite('studio on a busy machine', browser, server);

const maps = await (await fetch(`${base}/api/maps`)).json();
const problems = maps.filter((m) => m.has_default_problem).map((m) => m.name);

// The page's outcome of its latest run, once a run other than `previous` is done.
async function nextOutcome(page, previous) {
  await page.waitForFunction((prev) => {
    const m = /^run (\S+): \w+, planned in .* (solved|failed)$|^error/.exec(document.getElementById('status').textContent);
    return m && m[1] !== prev;
  }, previous, { timeout: 180000 });
  const text = await statusOf(page);
  const m = /^run (\S+): done, planned in ([\d.]+) s.*, (solved|failed)$/.exec(text);
  return m ? { id: m[1], solved: m[3] === 'solved', seconds: Number(m[2]), text } : { id: previous, solved: false, seconds: NaN, text };
}

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

// `runs` presses of Plan on one page, as a teacher presses it again and again; with
// `seeds`, each run with the next seed (typed into the seed field, as a user would).
async function repeatedly(name, query, seeds) {
  await check(`${name}: ${runs} of ${runs} solve with both cores busy`, async (page) => {
    await page.goto(`${base}/${query}`);
    await waitStatus(page, /^ready$/);
    const outcomes = [];
    let previous = null;
    for (let k = 1; k <= runs; k++) {
      if (seeds) {
        await page.locator('#seed').fill(String(k));
        await page.locator('#seed').dispatchEvent('change');
      }
      await page.click('#plan');
      const o = await nextOutcome(page, previous);
      previous = o.id;
      outcomes.push(o);
    }
    const solved = outcomes.filter((o) => o.solved);
    console.log(`  ${name}: ${solved.length}/${outcomes.length} solved, median ${median(solved.map((o) => o.seconds))?.toFixed(2)} s, ` +
                `slowest ${Math.max(...solved.map((o) => o.seconds)).toFixed(2)} s of planning`);
    const missed = outcomes.map((o, i) => (o.solved ? null : `run ${i + 1}: ${o.text}`)).filter(Boolean);
    assert.deepEqual(missed, [], `${missed.length} of ${outcomes.length} runs did not solve`);
  });
}

try {
  // The default scenario exactly as a newcomer gets it: the bare address, Plan pressed again and again.
  await repeatedly('the default scenario', '', false);
  for (const name of problems) await repeatedly(name, `?map=${encodeURIComponent(name)}`, true);
} finally {
  stopHogs();
}
await finish();
