// Shared by the browser scripts: starting Debian's Chromium headless with WebGPU on
// SwiftShader (through playwright-core), serving a folder on 127.0.0.1 (a secure context, where
// WebGPU is exposed), and the scripts' exit statuses.

import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

import { chromium } from 'playwright-core';

export const EXIT_FAILED = 1;
export const EXIT_NO_BROWSER = 2;
export const EXIT_NO_ADAPTER = 3;

// Debian's chromium has WebGPU on the CPU through its bundled SwiftShader with these; the rest
// keep a fresh profile from reaching the network.
export const CHROMIUM_ARGS = [
  '--headless=new',
  '--no-sandbox',
  '--enable-unsafe-webgpu',
  '--use-webgpu-adapter=swiftshader',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export class Exit extends Error {
  constructor(code, message) {
    super(message);
    this.code = code;
  }
}

export async function launch(executablePath, userDataDir) {
  if (!fs.existsSync(executablePath)) {
    throw new Exit(
      EXIT_NO_BROWSER,
      `no Chromium at ${executablePath} (install it with \`apt-get install -y chromium\`, or set $CHROMIUM)`,
    );
  }
  try {
    // Playwright's own switches stay out (ignoreDefaultArgs), so Chromium runs with exactly
    // CHROMIUM_ARGS, the fresh profile, and the pipe Playwright talks over.
    return await chromium.launch({
      executablePath,
      ignoreDefaultArgs: true,
      args: [
        ...CHROMIUM_ARGS,
        `--user-data-dir=${userDataDir}`,
        '--remote-debugging-pipe',
        '--no-startup-window',
      ],
      timeout: 60_000,
    });
  } catch (e) {
    const version = spawnSync(executablePath, ['--version'], { encoding: 'utf8' });
    const about = version.stdout ? ` (${version.stdout.split('\n')[0].trim()})` : '';
    // Playwright colours its call log.
    const message = e.message.replace(/\x1b\[[0-9;]*m/g, '');
    throw new Exit(EXIT_NO_BROWSER, `cannot start Chromium at ${executablePath}${about}: ${message}`);
  }
}

export function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Exit(EXIT_FAILED, `${what} took longer than ${ms / 1000} s`)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.json': 'application/json',
  '.wgsl': 'text/plain; charset=utf-8',
  '.wasm': 'application/wasm',
  '.bin': 'application/octet-stream',
  '.png': 'image/png',
  '.css': 'text/css',
};

// Serves `root` (or, without one, a blank page) on 127.0.0.1 at a free port.
export function serve(root) {
  const server = http.createServer((request, response) => {
    if (!root) {
      response.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
      response.end('<!doctype html><title>effectc WebGPU</title>');
      return;
    }
    const url = new URL(request.url, 'http://127.0.0.1');
    const base = path.resolve(root);
    let file = path.join(base, decodeURIComponent(url.pathname));
    if (!file.startsWith(base)) {
      response.writeHead(403);
      response.end();
      return;
    }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    fs.readFile(file, (error, body) => {
      if (error) {
        response.writeHead(404);
        response.end(`no ${url.pathname}`);
        return;
      }
      response.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' });
      response.end(body);
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}

// Serves each of `roots` (null: a blank page), starts Chromium with a fresh profile, and runs
// `f(browser, urls)` with each root's address; everything is stopped and removed afterwards.
export async function withBrowser(roots, f) {
  const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'effectc-chromium-'));
  const servers = [];
  let browser;
  try {
    for (const root of roots) servers.push(await serve(root));
    browser = await launch(executablePath, userDataDir);
    return await f(browser, servers.map((s) => `http://127.0.0.1:${s.address().port}`));
  } finally {
    await browser?.close();
    for (const s of servers) s.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
}

// Runs a script's `main`, turning an Exit into its status and anything else into EXIT_FAILED,
// with the message on stderr.
export async function run(name, main) {
  try {
    await main();
  } catch (e) {
    process.stderr.write(`${name}: ${e.message}\n`);
    process.exitCode = e instanceof Exit ? e.code : EXIT_FAILED;
  }
}
