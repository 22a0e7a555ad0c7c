// The parameters panel, built from GET /api/planners: one input per parameter of the chosen
// planner, showing its default; a value that differs from the default joins the scenario
// (and so the URL). `deterministic` has its own checkbox and is left out here. The panel
// checks what the server would: a parameter is shown only for the models it applies to (its
// applies_to against the model's capabilities), and a number outside its range, or past the
// server's worker cap, is refused with the reason.
// options: { model (GET /api/models entry), maxWorkers (GET /api/config limits), say(text) }
export function appliesTo(spec, model) {
  return Object.entries(spec.applies_to ?? {}).every(([k, v]) => !model?.capabilities || model.capabilities[k] === v);
}

export function rangeOf(spec, { maxWorkers } = {}) {
  return [spec.min, spec.name === 'workers' && maxWorkers ? Math.min(spec.max, maxWorkers) : spec.max];
}

export function buildParamsPanel(container, planner, values, onChange, options = {}) {
  container.replaceChildren();
  for (const spec of planner?.params ?? []) {
    if (spec.name === 'deterministic' || !appliesTo(spec, options.model)) continue;
    const [min, max] = rangeOf(spec, options);
    const label = document.createElement('label');
    label.title = spec.description;
    const input = document.createElement('input');
    input.dataset.param = spec.name;
    if (spec.type === 'boolean') {
      input.type = 'checkbox';
      input.checked = values[spec.name] ?? spec.default;
    } else {
      input.type = 'number';
      input.min = min;
      input.max = max;
      input.step = spec.type === 'integer' ? 1 : 'any';
      input.value = values[spec.name] ?? spec.default;
    }
    input.onchange = () => {
      const v = Number(input.value);
      if (spec.type !== 'boolean' && input.value !== '' && (v < min || v > max || (spec.type === 'integer' && !Number.isInteger(v)))) {
        options.say?.(`${spec.name} must be ${spec.type === 'integer' ? 'a whole number ' : ''}between ${min} and ${max}`);
        input.value = values[spec.name] ?? spec.default;
        return;
      }
      if (!setParam(values, spec, spec.type === 'boolean' ? input.checked : input.value) && spec.type !== 'boolean')
        input.value = spec.default;
      onChange();
    };
    label.append(spec.name, input);
    container.append(label);
  }
}

// Sets parameter `spec` in `values` from an input's checked state or text; returns whether
// it is set (false: back to the default). A number field that is cleared or holds no number
// reads as '' (the browser's sanitising), which must mean the default, not Number('') = 0.
export function setParam(values, spec, raw) {
  const v = spec.type === 'boolean' ? raw : String(raw).trim() === '' ? NaN : Number(raw);
  if (v === spec.default || (spec.type !== 'boolean' && Number.isNaN(v))) {
    delete values[spec.name];
    return false;
  }
  values[spec.name] = v;
  return true;
}
