// How the studio answers a user while a run streams, in chromium against a real server: the
// main thread's frame intervals (requestAnimationFrame) during a live run, and how long Pause
// and Cancel take to show (click to the button or status saying so; for Cancel, when it is said
// and when the server confirms the planner stopped). The run cannot solve
// (its goal is walled in), so it streams for its whole time limit.
//
//   node bench/studio_responsiveness.mjs build/server/bowconnect-server . [REPEATS]   (prints Markdown)
//
// For a busy machine, run it beside two CPU hogs (e.g. `yes > /dev/null &` twice).
//
// Each repeat is a fresh page: 4 s of frames from 1 s into the run, then Pause, Resume and
// Cancel. Medians and p95 over all frames of all repeats; latencies are medians and maxima.
import { startServer, launchBrowser, waitStatus } from '../tests/web/support/harness.mjs';

const [serverBin, src, repeatsArg] = process.argv.slice(2);
const repeats = Number(repeatsArg ?? 5);
const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser();

const walled = {
  dimension: 2, bounds: { min: [0, 0], max: [30, 30] },
  obstacles: [{ type: 'rect', min: [20, 12], max: [30, 12.5] }, { type: 'rect', min: [20, 17.5], max: [30, 18] },
              { type: 'rect', min: [20, 12], max: [20.5, 18] }],
};
// Free-running (the stream sampled to the browser's budget) and deterministic (every window
// streamed by count, so that the stream is the same every time: the heavier one).
const urlOf = (deterministic) => `${base}/?map=forest&model=unicycle&start=3,15,0&goal=26,15&timeLimit=30&deterministic=${deterministic}` +
            `&custom=${encodeURIComponent(JSON.stringify(walled))}`;

const rows = [];
for (const deterministic of [false, true]) {
const frames = [], pause = [], cancel = [], cancelSaid = [], events = [];
for (let r = 0; r < repeats; r++) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  await page.goto(urlOf(deterministic));
  await waitStatus(page, /^ready$/);
  await page.click('#plan');
  await waitStatus(page, /running, \d+ events/);
  await page.waitForTimeout(1000);
  const f = await page.evaluate(() => new Promise((resolve) => {
    const out = [];
    let last = performance.now();
    const t0 = last;
    const tick = (now) => {
      out.push(now - last);
      last = now;
      if (now - t0 < 4000) requestAnimationFrame(tick);
      else resolve(out);
    };
    requestAnimationFrame(tick);
  }));
  frames.push(...f);
  // Click to shown, timed in the page: the click's handler runs on the main thread too.
  // Times to each of `tests` (regular expressions, in order) holding for the text shown.
  const shown = (button, ...tests) => page.evaluate(({ button, tests }) => new Promise((resolve) => {
    const t0 = performance.now(), times = [];
    const text = () => document.getElementById(button === 'cancel' ? 'status' : 'play-pause').textContent;
    const poll = () => {
      while (times.length < tests.length && new RegExp(tests[times.length]).test(text())) times.push(performance.now() - t0);
      if (times.length === tests.length) resolve(times);
      else setTimeout(poll, 2);
    };
    document.getElementById(button).click();
    poll();
  }), { button, tests });
  pause.push((await shown('play-pause', '^Resume$'))[0]);
  await shown('play-pause', '^Pause$');
  await page.waitForTimeout(500);
  events.push(Number(/(\d+) events/.exec(await page.locator('#status').textContent())?.[1] ?? NaN));
  const [said, confirmed] = await shown('cancel', 'cancel(ling|led)', 'cancelled');
  cancelSaid.push(said);
  cancel.push(confirmed);
  await page.close();
}
rows.push({ deterministic, frames, pause, cancel, cancelSaid, events });
}
await browser.close();
server.kill('SIGTERM');

const q = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; };
const ms = (x) => `${x.toFixed(0)} ms`;
console.log(`| run | what | median | p95 | max |\n|---|---|---|---|---|`);
for (const { deterministic, frames, pause, cancel, cancelSaid, events } of rows) {
  const run = deterministic ? 'deterministic' : 'free-running';
  console.log(`| ${run} | frame interval (${frames.length} frames) | ${ms(q(frames, 0.5))} | ${ms(q(frames, 0.95))} | ${ms(Math.max(...frames))} |`);
  console.log(`| ${run} | Pause shown after the click (${pause.length}) | ${ms(q(pause, 0.5))} | | ${ms(Math.max(...pause))} |`);
  console.log(`| ${run} | Cancel said ("cancelling") after the click (${cancelSaid.length}) | ${ms(q(cancelSaid, 0.5))} | | ${ms(Math.max(...cancelSaid))} |`);
  console.log(`| ${run} | Cancel confirmed ("cancelled", the planner stopped) (${cancel.length}) | ${ms(q(cancel, 0.5))} | | ${ms(Math.max(...cancel))} |`);
  console.log(`| ${run} | events received before the cancel | ${q(events, 0.5)} | | ${Math.max(...events)} |`);
}
console.log(`\n${repeats} runs of each, on a fresh page each`);
