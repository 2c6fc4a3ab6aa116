// Screenshots of a page served from a folder, for the README's figures:
//
//   node tests/browser/screenshot.mjs ROOT PAGE OUT.png [WIDTH HEIGHT]
//
// serves ROOT, opens PAGE (e.g. `/?present=2d`), waits for `<body data-state="ready">` and
// writes a screenshot of the viewport.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { EXIT_FAILED, Exit, launch, serve } from './chromium.mjs';

async function main() {
  const [root, page, out, width = '1280', height = '900'] = process.argv.slice(2);
  if (!root || !page || !out) throw new Exit(EXIT_FAILED, 'usage: node tests/browser/screenshot.mjs ROOT PAGE OUT.png [WIDTH HEIGHT]');
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'effectc-chromium-'));
  const server = await serve(root);
  let browser;
  try {
    browser = await launch(process.env.CHROMIUM || '/usr/bin/chromium', userDataDir);
    const tab = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
    await tab.goto(`http://127.0.0.1:${server.address().port}${page}`);
    await tab.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.state), null, { timeout: 120_000 });
    await tab.screenshot({ path: out });
  } finally {
    await browser?.close();
    server.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
}

try {
  await main();
} catch (e) {
  process.stderr.write(`screenshot.mjs: ${e.message}\n`);
  process.exitCode = e instanceof Exit ? e.code : EXIT_FAILED;
}
