// The 3-D view of 3-D maps. three.js is 1.3 MB of script: it is loaded (view3d_scene.js)
// the first time a 3-D map is shown, so a page on a planar map is ready without it.
let scene = null;

export function makeView3d(el) {
  return { el, renderer: null, ready: false, initialised: false };
}

export async function setMap3d(view, info) {
  const is3d = info?.dimension === 3;
  view.el.hidden = !is3d;
  if (!is3d && !scene) return;
  scene ??= await import('./view3d_scene.js');
  scene.initView3d(view);
  await scene.setMap3d(view, info);
}

export function draw3d(view, scenario, run, comparison = null) {
  if (scene && view.initialised) scene.draw3d(view, scenario, run, comparison);
}
