// The panel's own settings (edit tool, brush, replay speed, robot animation, planners to
// compare) kept in the scenario, hence in the URL and in saved scenarios.
import { state, saveScenarioToUrl } from './state.js';

// controls: { tool, brush, speed, animate, compareBoxes: () => [checkbox] }
export function bindPanelSettings(controls) {
  const s = state.scenario;
  const { tool, brush, speed, animate } = controls;
  if (s.tool && [...tool.options].some((o) => o.value === s.tool && !o.disabled)) tool.value = s.tool;  // 3-D maps: no drawing tools
  if (s.brush) brush.value = String(s.brush);
  if (s.speed && [...speed.options].some((o) => o.value === s.speed)) speed.value = s.speed;
  animate.checked = !s.still;
  if (s.compare) {
    const chosen = new Set(s.compare.split(','));
    for (const box of controls.compareBoxes()) box.checked = chosen.has(box.value);
  }
  const save = () => {
    // Defaults stay out of the link.
    s.tool = tool.value === 'place' ? '' : tool.value;
    s.brush = Number(brush.value) === 0.3 ? null : Number(brush.value) || null;
    s.speed = speed.value === '1' ? '' : speed.value;
    s.still = !animate.checked;
    s.compare = controls.compareBoxes().filter((b) => b.checked).map((b) => b.value).join(',');
    saveScenarioToUrl();
  };
  for (const el of [tool, brush, speed, animate]) el.addEventListener('change', save);
  for (const box of controls.compareBoxes()) box.addEventListener('change', save);
}
