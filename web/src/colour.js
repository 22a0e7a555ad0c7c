// The colour ramp every picture uses (the server's too, render/image.cpp): blue -> cyan ->
// green -> yellow -> red for t in [0, 1], as [r, g, b].
export function ramp(t) {
  const stops = [[40, 70, 200], [30, 170, 210], [60, 180, 75], [240, 200, 40], [215, 40, 40]];
  // NaN (0/0 from a flat range) would index past the stops and throw: draw it as the low end.
  const x = (Number.isNaN(t) ? 0 : Math.min(Math.max(t, 0), 1)) * 4, i = Math.min(3, Math.floor(x)), f = x - i;
  return stops[i].map((a, k) => Math.round(a * (1 - f) + stops[i + 1][k] * f));
}

export const rampCss = (t) => `rgb(${ramp(t).join(',')})`;
