// One sentence per event, for a class watching the run: what happened and why it matters.
export function caption(m) {
  if (!m) return '';
  const who = (w, d) => `worker ${w} (${d === 'forward' ? 'forward, from the start' : 'backward, from the goal'})`;
  switch (m.type) {
    case 'run':
      return `The run starts: ${m.planner} with the ${m.model} model, seed ${m.seed}, ${m.time_limit_s} s allowed.`;
    case 'tree': {
      // "states": how many the chain holds (its points are thinned for the stream).
      const states = m.edges.reduce((n, e) => n + (e.states ?? e.points.length), 0);
      return `${who(m.worker, m.direction)} adds ${states} states to its tree: the committed start of the best rollout.`;
    }
    case 'window': {
      const feasible = m.candidates.filter((c) => c.feasible).length;
      const acquired = m.candidates.filter((c) => c.acquired).length;
      const aimed = m.candidates.some((c) => c.aimed);
      const unseen = m.skipped ? ` (${m.skipped} windows since the last one shown are not drawn)` : '';
      if (aimed && m.candidates.length === 1 && m.chosen === 0) {
        return `${who(m.worker, m.direction)} plans a window${unseen}: the control aimed straight along the cost-to-go ` +
          'field stays clear and gains enough, so it is committed at once, without the GPs.';
      }
      return `${who(m.worker, m.direction)} plans a window${unseen}: ${m.candidates.length} controls rolled out ` +
        `(${aimed ? 'the first aimed along the field, ' : ''}${acquired} chosen by the acquisition, the rest at random), ${feasible} stay clear of obstacles; ` +
        (m.chosen < 0 ? 'none is feasible, so nothing is added.' :
          `#${m.chosen} makes the most progress among them. The constraint GP's P(feasible) steers the next samples away from walls.`);
    }
    case 'connection':
      return m.accepted
        ? `A bridge joins forward worker ${m.forward_worker} and backward worker ${m.backward_worker}: the trees meet.`
        : `Forward worker ${m.forward_worker} and backward worker ${m.backward_worker} come close; ` +
          (m.bridge_error === null ? 'no bridge between them could be solved.' : 'the bridge was solved but collides or was refused.');
    case 'solution':
      return `A solution: ${m.positions.length} states, replayed from the start and checked before it is returned.`;
    case 'notice':
      return m.message;
    case 'error':
      return `The run failed: ${m.message}`;
    case 'done':
      return m.solved ? `Done: solved in ${m.planning_time_s.toFixed(3)} s.` : `Done without a solution: ${m.message}`;
    default:
      return '';
  }
}
