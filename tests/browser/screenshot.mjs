// Screenshots of a page served from a folder, for the README's figures:
//
//   node tests/browser/screenshot.mjs ROOT PAGE OUT.png [WIDTH HEIGHT]
//
// serves ROOT, opens PAGE (e.g. `/?present=2d`), waits for `<body data-state="ready">` and
// writes a screenshot of the viewport.

import { EXIT_FAILED, Exit, run, withBrowser } from './chromium.mjs';

async function main() {
  const [root, page, out, width = '1280', height = '900'] = process.argv.slice(2);
  if (!root || !page || !out) throw new Exit(EXIT_FAILED, 'usage: node tests/browser/screenshot.mjs ROOT PAGE OUT.png [WIDTH HEIGHT]');
  await withBrowser([root], async (browser, [url]) => {
    const tab = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
    await tab.goto(`${url}${page}`);
    await tab.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 120_000 });
    await tab.screenshot({ path: out });
  });
}

await run('screenshot.mjs', main);
