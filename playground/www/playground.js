// The playground: edit a library effect's RON and its two GLSL stages, and see on every edit
// (debounced) the diagnostics as effectc prints them, marked at their lines, the WGSL, the
// reflection, and the effect drawn on a mesh with the sky box behind it.
//
// The compiler runs in the page (pkg/, effectc's compiler built for wasm32 and bound by
// wasm-bindgen); the drawing is effectc-web.js, the player `effectc web` pages use.
//
// library.json, written by `effectc playground`:
//   { "effects": { NAME: { "effect", "vertex", "fragment": file names, "files": { name: text },
//                          "preset": { "textures": { unit: RON }, "fields": RON } } },
//     "skybox": { name: text }, "meshes": { sphere: RON, … }, "defaults": { kind: RON },
//     "scene": RON with {MESH}, {EFFECT}, {TEXTURES}, {FIELDS} and {TRANSFORM} to fill }

import init, { compile, scene } from './pkg/effectc_playground.js';
import { play, requestDevice } from './effectc-web.js';

const DEBOUNCE_MS = 300;
const $ = (id) => document.getElementById(id);
const editors = {
  effect: { text: $('effect-text'), gutter: $('gutter-effect') },
  vertex: { text: $('vertex-text'), gutter: $('gutter-vertex') },
  fragment: { text: $('fragment-text'), gutter: $('gutter-fragment') },
};

const state = { library: null, name: null, device: null, player: null, wgsl: {}, tab: 'vert', last: null, timer: null, run: 0 };

function status(text, error = false) {
  $('status').textContent = text;
  $('status').style.color = error ? '#ff8a80' : '';
}

// Line numbers beside an editor, each line with a diagnostic marked by its severity.
function drawGutter(editor, marks) {
  const lines = editor.text.value.split('\n').length;
  const rows = [];
  for (let i = 1; i <= lines; i++) {
    const mark = marks.get(i);
    rows.push(mark ? `<span class="${mark.severity}" title="${mark.title.replace(/"/g, '&quot;')}">${i}</span>` : String(i));
  }
  editor.gutter.innerHTML = rows.join('\n');
  editor.gutter.scrollTop = editor.text.scrollTop;
}

function files() {
  const lib = state.library.effects[state.name];
  const all = { ...lib.files };
  all[lib.effect] = editors.effect.text.value;
  all[lib.vertex] = editors.vertex.text.value;
  all[lib.fragment] = editors.fragment.text.value;
  return all;
}

// Which editor a diagnostic's file is.
function editorFor(file) {
  const lib = state.library.effects[state.name];
  const base = file.split('/').pop();
  if (base === lib.effect) return 'effect';
  if (base === lib.vertex) return 'vertex';
  if (base === lib.fragment) return 'fragment';
  return null;
}

function showDiagnostics(result) {
  const marks = { effect: new Map(), vertex: new Map(), fragment: new Map() };
  for (const d of result.diagnostics) {
    for (const label of d.labels.filter((l) => l.primary)) {
      const which = editorFor(label.file);
      if (!which) continue;
      const previous = marks[which].get(label.line);
      if (!previous || d.severity === 'error') {
        marks[which].set(label.line, { severity: d.severity, title: `${d.code}: ${d.message}` });
      }
    }
  }
  for (const [which, editor] of Object.entries(editors)) drawGutter(editor, marks[which]);
  const pre = $('diagnostics');
  pre.textContent = result.rendered || (result.ok ? 'no errors, no warnings' : '');
  pre.className = result.ok ? 'ok' : 'failed';
}

function showWgsl() {
  $('wgsl').textContent = state.wgsl[state.tab] ?? '';
  $('tab-vert').className = state.tab === 'vert' ? 'on' : '';
  $('tab-frag').className = state.tab === 'frag' ? 'on' : '';
}

// The playground's scene for the current effect and mesh, and the files it reads.
function sceneFiles(bundle) {
  const lib = state.library.effects[state.name];
  const textures = { ...lib.preset.textures };
  // Units the effect samples and the preset leaves empty get a library texture of their kind.
  for (const t of bundle.textures) {
    if (!(t.unit in textures) && state.library.defaults[t.kind]) textures[t.unit] = state.library.defaults[t.kind];
  }
  const mesh = $('mesh').value;
  const text = state.library.scene
    .replace('{MESH}', state.library.meshes[mesh])
    .replace('{TRANSFORM}', state.library.transforms[mesh])
    .replace('{EFFECT}', lib.effect)
    .replace('{TEXTURES}', Object.entries(textures).map(([u, t]) => `${u}: ${t}`).join(', '))
    .replace('{FIELDS}', lib.preset.fields);
  return { ...state.library.skybox, ...files(), 'playground.ron': text };
}

async function render(bundle, run) {
  const out = $('render-status');
  const plan = scene(JSON.stringify(sceneFiles(bundle)), 'playground.ron');
  if (plan.error) {
    out.textContent = `cannot draw the effect: ${plan.error}`;
    out.className = 'error';
    return;
  }
  const parsed = JSON.parse(plan.plan);
  const shaders = JSON.parse(plan.shaders);
  const codes = parsed.modules.map((m) => shaders[m.file]);
  const present = new URLSearchParams(location.search).get('present') ?? 'webgpu';
  state.device ??= await requestDevice();
  const camera = state.player?.camera;
  const player = await play($("frame"), parsed, plan.data.slice().buffer, codes, { present, device: state.device });
  if (run !== state.run) {
    player.detach();
    return;
  }
  state.player?.detach();
  state.player = player;
  if (camera) await player.setCamera(camera);
  await player.shown;
  await state.device.queue.onSubmittedWorkDone().catch(() => {});
  if (player.errors.length) {
    out.textContent = `WebGPU: ${player.errors.join('\n')}`;
    out.className = 'error';
  } else {
    out.textContent = `${state.name} on a ${$('mesh').value}: ${parsed.draws.length} draws`;
    out.className = '';
  }
}

// Compiles what the editors hold and shows everything; draws it when it compiles.
async function update() {
  const run = ++state.run;
  document.body.dataset.state = 'compiling';
  const started = performance.now();
  const lib = state.library.effects[state.name];
  const result = JSON.parse(compile(JSON.stringify(files()), lib.effect, '[]'));
  const ms = performance.now() - started;
  state.last = result;
  showDiagnostics(result);
  state.wgsl = result.ok ? result.wgsl : {};
  showWgsl();
  $('reflection').textContent = result.ok ? result.reflection : '';
  status(`${state.name}: ${result.ok ? 'compiled' : 'does not compile'} in ${ms.toFixed(1)} ms`);
  try {
    if (result.ok) await render(result.bundle, run);
    else $('render-status').textContent = 'the last frame drawn stays until the effect compiles again';
  } catch (e) {
    $('render-status').textContent = `cannot draw the effect: ${e.message}`;
    $('render-status').className = 'error';
  }
  if (run === state.run) document.body.dataset.state = 'ready';
}

function schedule() {
  clearTimeout(state.timer);
  state.timer = setTimeout(update, DEBOUNCE_MS);
  for (const editor of Object.values(editors)) drawGutter(editor, new Map());
}

function choose(name) {
  state.name = name;
  const lib = state.library.effects[name];
  editors.effect.text.value = lib.files[lib.effect];
  editors.vertex.text.value = lib.files[lib.vertex];
  editors.fragment.text.value = lib.files[lib.fragment];
  $('vertex-name').textContent = `vertex stage (${lib.vertex})`;
  $('fragment-name').textContent = `fragment stage (${lib.fragment})`;
  return update();
}

// For tests and tools: the page's state after the last edit has been compiled and drawn.
window.effectcPlayground = {
  choose,
  // Replaces an editor's text ('effect', 'vertex' or 'fragment') and compiles at once.
  async edit(which, text) {
    editors[which].text.value = text;
    clearTimeout(state.timer);
    await update();
    return state.last;
  },
  last: () => state.last,
  player: () => state.player,
  effects: () => Object.keys(state.library.effects),
  compileAll() {
    // Every library effect compiled as it ships, timed: (name → { ok, wgsl, ms }).
    const out = {};
    for (const [name, lib] of Object.entries(state.library.effects)) {
      const started = performance.now();
      const result = JSON.parse(compile(JSON.stringify(lib.files), lib.effect, '[]'));
      out[name] = { ok: result.ok, wgsl: result.wgsl, rendered: result.rendered, ms: performance.now() - started };
    }
    return out;
  },
  timeCompiles(name, count) {
    const lib = state.library.effects[name];
    const json = JSON.stringify(lib.files);
    const times = [];
    for (let i = 0; i < count; i++) {
      const started = performance.now();
      compile(json, lib.effect, '[]');
      times.push(performance.now() - started);
    }
    return times;
  },
};

try {
  await init();
  state.library = await fetch('./library.json').then((r) => {
    if (!r.ok) throw new Error(`cannot fetch library.json: HTTP ${r.status}`);
    return r.json();
  });
  const select = $('effect');
  for (const name of Object.keys(state.library.effects)) select.add(new Option(name, name));
  // `?effect=NAME&mesh=MESH` pick the first effect and mesh; the sky box by default.
  const query = new URLSearchParams(location.search);
  const wanted = query.get('effect') ?? 'skybox';
  select.value = state.library.effects[wanted] ? wanted : select.options[0].value;
  if (state.library.meshes[query.get('mesh')]) $('mesh').value = query.get('mesh');
  select.addEventListener('change', () => choose(select.value));
  $('mesh').addEventListener('change', () => update());
  for (const editor of Object.values(editors)) {
    editor.text.addEventListener('input', schedule);
    editor.text.addEventListener('scroll', () => { editor.gutter.scrollTop = editor.text.scrollTop; });
  }
  $('tab-vert').addEventListener('click', () => { state.tab = 'vert'; showWgsl(); });
  $('tab-frag').addEventListener('click', () => { state.tab = 'frag'; showWgsl(); });
  await choose(select.value);
} catch (e) {
  status(`The playground cannot start: ${e.message}`, true);
  $('render-status').textContent = e.message;
  $('render-status').className = 'error';
  document.body.dataset.state = 'error';
}
