// The parameters panel, built from GET /api/planners: one input per parameter of the chosen
// planner, showing its default; a value that differs from the default joins the scenario
// (and so the URL). `deterministic` has its own checkbox and is left out here.
export function buildParamsPanel(container, planner, values, onChange) {
  container.replaceChildren();
  for (const spec of planner?.params ?? []) {
    if (spec.name === 'deterministic') continue;
    const label = document.createElement('label');
    label.title = spec.description;
    const input = document.createElement('input');
    input.dataset.param = spec.name;
    if (spec.type === 'boolean') {
      input.type = 'checkbox';
      input.checked = values[spec.name] ?? spec.default;
    } else {
      input.type = 'number';
      input.min = spec.min;
      input.max = spec.max;
      input.step = spec.type === 'integer' ? 1 : 'any';
      input.value = values[spec.name] ?? spec.default;
    }
    input.onchange = () => {
      const v = spec.type === 'boolean' ? input.checked : Number(input.value);
      if (v === spec.default || (spec.type !== 'boolean' && Number.isNaN(v))) delete values[spec.name];
      else values[spec.name] = v;
      onChange();
    };
    label.append(spec.name, input);
    container.append(label);
  }
}
