// The timeline and replay of a run: the position shown (null: follow the run live, else the
// number of events shown, kept in the scenario as `at` so that a link can point at one moment
// of a deterministic run), stepping event by event, and replay on the run's own clock or at
// a number of events a second (a run of 30 ms holds hundreds of events; a caption needs a
// second or two to be read). A run can be browsed once it is done, or while it is paused.
import { state, saveScenarioToUrl } from './state.js';
import { caption } from './captions.js';

// ui: { $, redraw(), paused() (is the live run paused?), stepPlanner() }
export function makePlayback(ui) {
  const { $ } = ui;
  let cursor = null, timer = 0;
  const browsable = (run) => Boolean(run?.done) || (Boolean(run) && ui.paused());

  const playback = {
    cursor: () => cursor,
    // The run as the timeline shows it: live, or as it stood `cursor` events in.
    setCursor(c, save = true) {
      cursor = c;
      state.scenario.at = c;
      if (save) saveScenarioToUrl();
      ui.redraw();
    },
    rate() {
      const v = $('replay-speed').value;
      return v.startsWith('e') ? { eventsPerS: Number(v.slice(1)) } : { timeScale: Number(v) };
    },
    stop() {
      if (timer) playback.setCursor(cursor);
      clearInterval(timer);
      timer = 0;
      $('replay').textContent = 'Replay';
    },
    toggle() {
      const run = state.run;
      if (!browsable(run)) return;
      if (timer) return playback.stop();
      if (cursor === null || cursor >= run.events.length) cursor = 0;
      const { timeScale, eventsPerS } = playback.rate();
      const t0 = performance.now(), runT0 = run.events[cursor]?.t ?? 0, first = cursor;
      $('replay').textContent = 'Pause replay';
      timer = setInterval(() => {
        const elapsed = (performance.now() - t0) / 1000;
        if (eventsPerS) cursor = Math.max(cursor, Math.min(run.events.length, first + Math.floor(elapsed * eventsPerS)));
        else while (cursor < run.events.length && run.events[cursor].t <= runT0 + elapsed * timeScale) cursor++;
        if (cursor >= run.events.length) {
          cursor = null;
          playback.stop();
        }
        state.scenario.at = cursor;  // saved to the URL when the replay stops
        ui.redraw();
      }, 30);
    },
    // One event back or on; on past the last event of a paused run steps the planner.
    step(delta) {
      const run = state.run;
      if (!browsable(run)) return;
      playback.stop();
      const n = run.events.length;
      if (delta > 0 && cursor === null && !run.done) return ui.stepPlanner();
      const c = Math.min(n, Math.max(0, (cursor === null ? n : cursor) + delta));
      playback.setCursor(c === n ? null : c);
    },
    // Forgets the position (no run, or another one), without touching the URL.
    reset() {
      playback.stop();
      cursor = null;
      state.scenario.at = null;
    },
    // The slider, its label, the caption of the event shown and the buttons, every frame.
    update() {
      const slider = $('scrub'), run = state.run;
      for (const id of ['replay', 'replay-back', 'replay-next']) $(id).disabled = !browsable(run);
      if (!run) {
        slider.disabled = true;
        $('scrub-label').textContent = 'no run';
        return;
      }
      const n = run.events.length, shown = cursor === null ? n : cursor;
      slider.disabled = false;
      $('caption').textContent = caption(run.events[shown - 1]);
      slider.max = String(n);
      slider.value = String(shown);
      const last = run.events[shown - 1];
      $('scrub-label').textContent = `event ${shown} of ${n}, t = ${(last?.t ?? 0).toFixed(3)} s` + (cursor === null ? ' (live)' : '');
    },
    bind() {
      $('replay').onclick = playback.toggle;
      $('replay-back').onclick = () => playback.step(-1);
      $('replay-next').onclick = () => playback.step(1);
      $('scrub').oninput = () => {
        playback.stop();
        const v = Number($('scrub').value);
        playback.setCursor(state.run && v >= state.run.events.length ? null : v);
      };
    },
  };
  return playback;
}
