// In-page timings for bench/in-page.py, in headless Chromium:
//   node bench/in-page.mjs PLAYGROUND_DIR SHOWCASE_DIR COUNT
// prints { "compile": { NAME: [ms, …] }, "firstFrame": [ms, …] }: COUNT in-page compiles of
// every library effect, and the showcase export's time from navigation to its first frame
// (five page loads).
import { withBrowser } from '../tests/browser/chromium.mjs';

const [playground, showcase, count = '100'] = process.argv.slice(2);
await withBrowser([playground, showcase], async (browser, [play, scene]) => {
  const page = await browser.newPage();
  await page.goto(`${play}/?present=2d`);
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 120_000 });
  const compile = await page.evaluate((n) => {
    const p = window.effectcPlayground;
    // Warm-up: V8 compiles the wasm in tiers; the first calls run the baseline code.
    for (let i = 0; i < 3; i++) p.compileAll();
    const out = {};
    for (const name of p.effects()) out[name] = p.timeCompiles(name, n);
    return out;
  }, Number(count));
  const firstFrame = [];
  for (let i = 0; i < 5; i++) {
    const tab = await browser.newPage();
    const started = Date.now();
    await tab.goto(`${scene}/?present=2d`);
    await tab.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout: 120_000 });
    firstFrame.push(Date.now() - started);
    await tab.close();
  }
  process.stdout.write(`${JSON.stringify({ compile, firstFrame })}\n`);
});
