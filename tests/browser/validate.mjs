// Validates WGSL modules and render pipelines in headless Chromium's WebGPU (tint on SwiftShader),
// as a second validator beside naga. Driven by tests/suite/browser.rs.
//
// Usage: node tests/browser/validate.mjs MANIFEST.json
//
// Consumes a manifest:
//   { "modules":   [{ "name", "code" }],
//     "pipelines": [{ "name", "bindGroupLayouts": [{ "entries": [GPUBindGroupLayoutEntry] }],
//                     "vertex":   { "module": MODULE NAME, "entryPoint", "buffers" },
//                     "fragment": { "module": MODULE NAME, "entryPoint", "targets" },
//                     "primitive", "depthStencil", "multisample" }] }
// where an entry's `visibility` is a list of stage names ("vertex", "fragment") and everything
// else is spelled as in WebGPU's JavaScript API.
//
// Produces on stdout:
//   { "adapter": { vendor, architecture, device, description },
//     "modules":   [{ "name", "errors": [{ line, column, message }], "warnings", "notes" }],
//     "pipelines": [{ "name", "errors": [{ message }] }],
//     "uncaptured": [message], "deviceLost": null | message }
//
// Exit status: 0 when the browser ran the checks (whatever tint said about the shaders);
// 1 a bad manifest or another failure; 2 Chromium cannot be started; 3 Chromium started and
// WebGPU has no adapter. Chromium is /usr/bin/chromium unless $CHROMIUM names another.

import fs from 'node:fs';

import { EXIT_FAILED, EXIT_NO_ADAPTER, Exit, run, withBrowser, withTimeout } from './chromium.mjs';

// Browser start plus validation; SwiftShader compiles a pipeline in well under a second.
const TIMEOUT_MS = 180_000;

function readManifest(file) {
  if (!file) {
    throw new Exit(EXIT_FAILED, 'usage: node tests/browser/validate.mjs MANIFEST.json');
  }
  let manifest;
  try {
    manifest = JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch (e) {
    throw new Exit(EXIT_FAILED, `cannot read the manifest ${file}: ${e.message}`);
  }
  if (!Array.isArray(manifest.modules) || !Array.isArray(manifest.pipelines)) {
    throw new Exit(EXIT_FAILED, `${file} is not a manifest: it needs "modules" and "pipelines" lists`);
  }
  return manifest;
}

// Runs in the page: every module and every pipeline, all in flight at once on one device.
async function validateInPage({ modules, pipelines }) {
  if (!navigator.gpu) {
    return { noAdapter: 'navigator.gpu is undefined (WebGPU is disabled in this browser)' };
  }
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) {
    return { noAdapter: 'navigator.gpu.requestAdapter() gave no adapter' };
  }
  const { vendor, architecture, device: deviceName, description } = adapter.info;
  const device = await adapter.requestDevice();
  let deviceLost = null;
  device.lost.then((info) => {
    deviceLost = `${info.reason}: ${info.message}`;
  });
  const uncaptured = [];
  device.addEventListener('uncapturederror', (event) => uncaptured.push(event.error.message));

  const messages = (info, type) =>
    info.messages
      .filter((m) => m.type === type)
      .map((m) => ({ line: m.lineNum, column: m.linePos, message: m.message }));

  const shaderModules = new Map();
  const moduleChecks = modules.map(({ name, code }) => {
    device.pushErrorScope('validation');
    const module = device.createShaderModule({ label: name, code });
    const scope = device.popErrorScope();
    shaderModules.set(name, module);
    return Promise.all([module.getCompilationInfo(), scope]).then(([info, error]) => {
      const errors = messages(info, 'error');
      if (errors.length === 0 && error) {
        errors.push({ line: 0, column: 0, message: error.message });
      }
      return {
        name,
        errors,
        warnings: messages(info, 'warning'),
        // tint explains an error in info messages (where a non-uniform value comes from).
        notes: messages(info, 'info'),
      };
    });
  });

  const visibility = (stages) =>
    stages.reduce(
      (bits, stage) => bits | { vertex: GPUShaderStage.VERTEX, fragment: GPUShaderStage.FRAGMENT }[stage],
      0,
    );
  const pipelineChecks = pipelines.map(async (p) => {
    const errors = [];
    const module = (name) => {
      const m = shaderModules.get(name);
      if (!m) {
        errors.push({ message: `the manifest names no module \`${name}\`` });
      }
      return m;
    };
    device.pushErrorScope('validation');
    const bindGroupLayouts = p.bindGroupLayouts.map((group, i) =>
      device.createBindGroupLayout({
        label: `${p.name} group ${i}`,
        entries: group.entries.map((e) => ({ ...e, visibility: visibility(e.visibility) })),
      }),
    );
    const layout = device.createPipelineLayout({ label: p.name, bindGroupLayouts });
    const vertex = { ...p.vertex, module: module(p.vertex.module) };
    const fragment = { ...p.fragment, module: module(p.fragment.module) };
    if (vertex.module && fragment.module) {
      try {
        await device.createRenderPipelineAsync({
          label: p.name,
          layout,
          vertex,
          fragment,
          primitive: p.primitive,
          depthStencil: p.depthStencil,
          multisample: p.multisample,
        });
      } catch (e) {
        errors.push({ message: e.message });
      }
    }
    const error = await device.popErrorScope();
    if (error) {
      errors.push({ message: error.message });
    }
    return { name: p.name, errors };
  });

  const result = {
    adapter: { vendor, architecture, device: deviceName, description },
    modules: await Promise.all(moduleChecks),
    pipelines: await Promise.all(pipelineChecks),
  };
  result.uncaptured = uncaptured;
  result.deviceLost = deviceLost;
  device.destroy();
  return result;
}

async function main() {
  const manifest = readManifest(process.argv[2]);
  await withBrowser([null], async (browser, [url]) => {
    const page = await browser.newPage();
    await page.goto(`${url}/`);
    const result = await withTimeout(
      page.evaluate(validateInPage, manifest),
      TIMEOUT_MS,
      'validating in Chromium',
    );
    if (result.noAdapter) {
      throw new Exit(EXIT_NO_ADAPTER, `no WebGPU adapter in Chromium: ${result.noAdapter}`);
    }
    process.stdout.write(`${JSON.stringify(result, null, 2)}\n`);
  });
}

await run('validate.mjs', main);
