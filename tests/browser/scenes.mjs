// Opens scenes exported by `effectc web` in headless Chromium's WebGPU and reads their first
// frames back. Driven by tests/suite/web.rs.
//
// Usage: node tests/browser/scenes.mjs [--orbit YAW,PITCH] ROOT NAME...
//
// Frames are written beside each page: ROOT/NAME/frame.rgba (and orbited.rgba), raw RGBA8.
//
// Serves ROOT on 127.0.0.1 and opens ROOT/NAME/index.html?present=2d (see effectc-web.js's
// `present`) for each NAME, one page after the
// other, waiting for the page to say it is ready (`<body data-state="ready">`) or failed
// ("error", with its message shown in the page). Produces on stdout:
//   { "adapter", "scenes": [{ "name", "state", "message", "width", "height", "loadMs" }],
//     "withoutWebgpu": { "state", "message" } }   the first page where navigator.gpu is missing
// where a frame is RGBA8 sRGB, rows top first, and `loadMs` the time from the start of
// navigation to the page being ready. With --orbit, orbited.rgba is the frame after
// `player.orbit(YAW, PITCH)`, which fills the view-dependent uniforms again in the page.
//
// Exit status as validate.mjs: 0 ran (whatever the pages said), 1 failed, 2 no Chromium,
// 3 no WebGPU adapter.

import fs from 'node:fs';
import path from 'node:path';

import { EXIT_FAILED, EXIT_NO_ADAPTER, Exit, run, withBrowser, withTimeout } from './chromium.mjs';

// One scene: page load, pipeline compiles on SwiftShader, the readback.
const SCENE_TIMEOUT_MS = 120_000;

async function readScene(page, url, orbit) {
  const started = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout: SCENE_TIMEOUT_MS });
  const loadMs = Date.now() - started;
  return page.evaluate(async ([loadMs, orbit]) => {
    const state = document.body.dataset.state;
    const message = document.getElementById('status')?.textContent ?? '';
    const player = window.effectcPlayer;
    const gpu = await navigator.gpu?.requestAdapter();
    const adapter = gpu ? { vendor: gpu.info.vendor, architecture: gpu.info.architecture } : null;
    if (state !== 'ready' || !player) return { state, message, loadMs, adapter };
    const base64 = (pixels) => {
      let binary = '';
      for (let i = 0; i < pixels.length; i += 0x8000) {
        binary += String.fromCharCode(...pixels.subarray(i, i + 0x8000));
      }
      return btoa(binary);
    };
    const rgba = base64(await player.readPixels());
    let orbited = null;
    if (orbit) {
      await player.orbit(orbit[0], orbit[1]);
      orbited = base64(await player.readPixels());
    }
    const errors = player.errors.join('\n');
    return {
      state: errors ? 'error' : state,
      message: errors || message,
      width: player.plan.width,
      height: player.plan.height,
      rgba,
      orbited,
      loadMs,
      adapter,
    };
  }, [loadMs, orbit]);
}

async function main() {
  const args = process.argv.slice(2);
  let orbit = null;
  if (args[0] === '--orbit') {
    orbit = (args[1] ?? '').split(',').map(Number);
    if (orbit.length !== 2 || orbit.some(Number.isNaN)) throw new Exit(EXIT_FAILED, '--orbit takes YAW,PITCH in radians');
    args.splice(0, 2);
  }
  const [root, ...names] = args;
  if (!root || names.length === 0) {
    throw new Exit(EXIT_FAILED, 'usage: node tests/browser/scenes.mjs [--orbit YAW,PITCH] ROOT NAME...');
  }
  await withBrowser([root], async (browser, [url]) => {
    const page = await browser.newPage();
    const scenes = [];
    let adapter = null;
    for (const name of names) {
      const result = await withTimeout(readScene(page, `${url}/${name}/?present=2d`, orbit), SCENE_TIMEOUT_MS, `scene ${name}`);
      adapter ??= result.adapter;
      if (!result.adapter) throw new Exit(EXIT_NO_ADAPTER, `no WebGPU adapter in Chromium (${result.message})`);
      delete result.adapter;
      for (const frame of ['rgba', 'orbited']) {
        if (result[frame]) {
          const file = frame === 'rgba' ? 'frame.rgba' : 'orbited.rgba';
          fs.writeFileSync(path.join(root, name, file), Buffer.from(result[frame], 'base64'));
        }
        delete result[frame];
      }
      scenes.push({ name, ...result });
    }
    // The first page again, in a browser without WebGPU: it must say so, not stay blank.
    const bare = await browser.newPage();
    await bare.addInitScript(() => Object.defineProperty(navigator, 'gpu', { value: undefined }));
    await bare.goto(`${url}/${names[0]}/`);
    await bare.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout: SCENE_TIMEOUT_MS });
    const withoutWebgpu = await bare.evaluate(() => ({
      state: document.body.dataset.state,
      message: document.getElementById('status').textContent,
    }));
    process.stdout.write(`${JSON.stringify({ adapter, scenes, withoutWebgpu })}\n`);
  });
}

await run('scenes.mjs', main);
