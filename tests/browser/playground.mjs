// Drives the playground (`effectc playground -o ROOT`) in headless Chromium's WebGPU.
// Driven by tests/suite/playground.rs.
//
// Usage: node tests/browser/playground.mjs ROOT PLANT.json
//
// PLANT.json: { "effect": NAME, "editor": "vertex" | "fragment" | "effect", "text": TEXT }, a
// mistake to plant. Produces on stdout:
//   { "startMs",                       load to the first effect drawn
//     "compiled": { NAME: { ok, wgsl: { vert, frag }, rendered, ms } },   every effect as shipped
//     "drawn": { NAME: { state, message, nonBackground, errors } },       each chosen and drawn
//     "planted": the compile result of the mistake (diagnostics, rendered),
//     "times": [ms, …],                 100 in-page compiles of the `texture` effect
//     "edited": { changed, pixels, ok } } the sky box's frame after swapping its colours in
//                                         skybox.frag: how many pixels changed
// Frames are written to ROOT/frames/NAME.rgba (RGBA8, rows top first).
//
// Exit status as validate.mjs.

import fs from 'node:fs';
import path from 'node:path';

import { EXIT_FAILED, EXIT_NO_ADAPTER, Exit, run, withBrowser, withTimeout } from './chromium.mjs';

const TIMEOUT_MS = 240_000;

async function main() {
  const [root, plantFile] = process.argv.slice(2);
  if (!root || !plantFile) throw new Exit(EXIT_FAILED, 'usage: node tests/browser/playground.mjs ROOT PLANT.json');
  const plant = JSON.parse(fs.readFileSync(plantFile, 'utf8'));
  await withBrowser([root], async (browser, [url]) => {
    const page = await browser.newPage();
    const started = Date.now();
    await page.goto(`${url}/?present=2d`);
    await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: TIMEOUT_MS });
    const startMs = Date.now() - started;
    const startState = await page.evaluate(() => ({ state: document.body.dataset.state, status: document.getElementById('status').textContent }));
    if (startState.state !== 'ready') {
      const adapter = await page.evaluate(async () => Boolean(await navigator.gpu?.requestAdapter()));
      if (!adapter) throw new Exit(EXIT_NO_ADAPTER, 'no WebGPU adapter in Chromium');
      throw new Exit(EXIT_FAILED, `the playground did not start: ${startState.status}`);
    }
    const result = await withTimeout(page.evaluate(async (plant) => {
      const p = window.effectcPlayground;
      const compiled = p.compileAll();
      const drawn = {};
      const frames = {};
      for (const name of p.effects()) {
        await p.choose(name);
        const player = p.player();
        const status = document.getElementById('render-status');
        const entry = { message: status.textContent, error: status.className === 'error' };
        if (player && !entry.error) {
          const pixels = await player.readPixels();
          let binary = '';
          for (let i = 0; i < pixels.length; i += 0x8000) binary += String.fromCharCode(...pixels.subarray(i, i + 0x8000));
          frames[name] = { rgba: btoa(binary), width: player.plan.width, height: player.plan.height };
        }
        drawn[name] = entry;
      }
      // An edit that compiles (the sky box's colours swapped) must change the frame.
      await p.choose('skybox');
      const before = await p.player().readPixels();
      const original = document.getElementById('fragment-text').value;
      await p.edit('fragment', original.replace('texture(skybox, direction).rgb', 'texture(skybox, direction).bgr'));
      const after = await p.player().readPixels();
      let changed = 0;
      for (let i = 0; i < before.length; i += 4) {
        if (before[i] !== after[i] || before[i + 2] !== after[i + 2]) changed++;
      }
      const edited = { changed, pixels: before.length / 4, ok: p.last().ok };
      await p.choose(plant.effect);
      const planted = await p.edit(plant.editor, plant.text);
      const marked = [...document.querySelectorAll('.gutter .error')].map((e) => Number(e.textContent));
      const times = p.timeCompiles('texture', 100);
      return { compiled, drawn, frames, planted, marked, times, edited };
    }, plant), TIMEOUT_MS, 'the playground run');
    fs.mkdirSync(path.join(root, 'frames'), { recursive: true });
    for (const [name, f] of Object.entries(result.frames)) {
      fs.writeFileSync(path.join(root, 'frames', `${name}.rgba`), Buffer.from(f.rgba, 'base64'));
      result.drawn[name].width = f.width;
      result.drawn[name].height = f.height;
    }
    delete result.frames;
    process.stdout.write(`${JSON.stringify({ startMs, ...result })}\n`);
  });
}

await run('playground.mjs', main);
