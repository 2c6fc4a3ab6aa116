// effectc-web.js: replays a draw plan written by `effectc web` with WebGPU. One module, no
// dependencies, no build step.
//
//   import { start } from './effectc-web.js';
//   const player = await start(canvas);          // fetches plan.json and data.bin beside it
//   await start(canvas, { present: '2d' });      // frames read back into a 2D canvas instead
//   player.orbit(0.3, 0.1);                       // turns the camera about its target
//   const rgba = await player.readPixels();       // the frame, RGBA8 (plan.colorFormat), rows top first
//
// The plan holds everything resolved: pipelines in WebGPU's spelling, textures with their mip
// levels, samplers, and per draw its buffers, bindings and uniform bytes. When the camera moves,
// only the uniform members each draw lists under `view.members` are filled again.

const FORMAT = 'effectc-web 2';
const DEPTH_FORMAT = 'depth32float';
// The frame's two views: stored as written, or sRGB-encoded.
const FRAME_FORMATS = ['rgba8unorm', 'rgba8unorm-srgb'];

// ---- small column-major matrix arithmetic ----

function mul4(a, b) {
  const out = new Float32Array(16);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += a[k * 4 + r] * b[c * 4 + k];
      out[c * 4 + r] = sum;
    }
  }
  return out;
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
function normalize(a, fallback = [0, 0, -1]) {
  const l = Math.hypot(a[0], a[1], a[2]);
  return l > 0 ? scale(a, 1 / l) : fallback;
}

// World to view: a right-handed look-at, the camera looking down its -z (glam's look_to_rh, as
// the runtime computes it).
function lookAt(eye, target, up) {
  const f = normalize(sub(target, eye));
  const s = normalize(cross(f, up), [1, 0, 0]);
  const u = cross(s, f);
  return new Float32Array([
    s[0], u[0], -f[0], 0,
    s[1], u[1], -f[1], 0,
    s[2], u[2], -f[2], 0,
    -dot(s, eye), -dot(u, eye), dot(f, eye), 1,
  ]);
}

// The 3×3 product a·b of column-major 3×3 matrices.
function mul3(a, b) {
  const out = new Float32Array(9);
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) {
      let sum = 0;
      for (let k = 0; k < 3; k++) sum += a[k * 3 + r] * b[c * 3 + k];
      out[c * 3 + r] = sum;
    }
  }
  return out;
}

const upper3 = (m) => new Float32Array([m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]);

// Rotates v about the unit axis by angle (Rodrigues).
function rotate(v, axis, angle) {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return add(add(scale(v, c), scale(cross(axis, v), s)), scale(axis, dot(axis, v) * (1 - c)));
}

// ---- loading ----

async function fetchOk(url, kind) {
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new Error(`cannot fetch ${url}: ${e.message} (serve the folder, e.g. python3 -m http.server)`);
  }
  if (!response.ok) throw new Error(`cannot fetch ${url}: HTTP ${response.status}`);
  return kind === 'json' ? response.json() : kind === 'text' ? response.text() : response.arrayBuffer();
}

const STAGES = { vertex: 1, fragment: 2, compute: 4 };

function bindGroupLayout(device, layout) {
  const entries = layout.entries.map((e) => ({
    ...e,
    visibility: e.visibility.reduce((flags, stage) => flags | STAGES[stage], 0),
  }));
  return device.createBindGroupLayout({ entries });
}

// Starts the player on `canvas`: fetches the plan from `base`, makes every GPU object, and draws
// the first frame. Throws an Error whose message says what is missing (WebGPU, a file, …).
//
// `present`: 'webgpu' (the default) draws into the canvas's WebGPU context; '2d' draws into a
// texture, reads it back and puts it into the canvas's 2D context. The second is for headless
// Chromium on SwiftShader, where presenting a WebGPU canvas makes every later promise of the
// device (mapAsync, onSubmittedWorkDone) reject with "A valid external Instance reference no
// longer exists"; the frame is the same.
export async function start(canvas, { base = '.', present = 'webgpu' } = {}) {
  const plan = await fetchOk(`${base}/plan.json`, 'json');
  checkFormat(plan);
  const [data, codes] = await Promise.all([
    fetchOk(`${base}/data.bin`, 'binary'),
    Promise.all(plan.modules.map((m) => fetchOk(`${base}/${m.file}`, 'text'))),
  ]);
  return play(canvas, plan, data, codes, { present });
}

function checkFormat(plan) {
  if (plan.format !== FORMAT) {
    throw new Error(`plan.json is "${plan.format}", not "${FORMAT}": export the scene again with this effectc`);
  }
}

// A device on the default adapter, or an Error saying why there is none.
export async function requestDevice() {
  if (!navigator.gpu) {
    throw new Error('This browser has no WebGPU (navigator.gpu is missing): use a recent Chrome, Edge or Firefox, served over http://localhost or https.');
  }
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) throw new Error('WebGPU gives no adapter on this machine.');
  const device = await adapter.requestDevice();
  // Chrome's promises on the device (mapAsync, onSubmittedWorkDone) fail once the adapter is
  // collected: the device keeps it.
  device.effectcAdapter = adapter;
  return device;
}

// Plays a plan already in hand: `data` its data.bin (an ArrayBuffer), `codes` the WGSL of its
// modules in order. `device` is made when not given (the playground shares one).
export async function play(canvas, plan, data, codes, { present = 'webgpu', device = null } = {}) {
  checkFormat(plan);
  if (data.byteLength !== plan.dataBytes) {
    throw new Error(`data.bin holds ${data.byteLength} bytes, the plan ${plan.dataBytes}: export the scene again`);
  }
  device ??= await requestDevice();
  const errors = [];
  device.pushErrorScope('validation');
  const player = new Player(canvas, plan, device, data, codes, errors, present);
  const error = await device.popErrorScope();
  if (error) errors.push(error.message);
  return player;
}

class Player {
  constructor(canvas, plan, device, data, codes, errors, present) {
    this.plan = plan;
    this.device = device;
    this.errors = errors;
    this.onError = (event) => errors.push(event.error.message);
    device.addEventListener('uncapturederror', this.onError);
    this.canvas = canvas;
    // The frame stores the shaders' output, or encodes it as sRGB where the scene asks.
    this.colorFormat = plan.colorFormat;
    canvas.width = plan.width;
    canvas.height = plan.height;
    if (present === '2d') {
      this.context2d = canvas.getContext('2d');
    } else {
      this.context = canvas.getContext('webgpu');
      // Both views of the canvas: an effect may switch the frame's sRGB encoding for its draws
      // (GL_FRAMEBUFFER_SRGB), and draws through the other view.
      this.context.configure({ device, format: 'rgba8unorm', viewFormats: FRAME_FORMATS, alphaMode: 'opaque' });
    }
    const bytes = (chunk) => new Uint8Array(data, chunk.offset, chunk.size);

    const modules = new Map(plan.modules.map((m, i) => [m.name, device.createShaderModule({ label: m.name, code: codes[i] })]));
    this.pipelines = plan.pipelines.map((p) => {
      const layouts = p.bindGroupLayouts.map((l) => bindGroupLayout(device, l));
      const pipeline = device.createRenderPipeline({
        label: p.name,
        layout: device.createPipelineLayout({ bindGroupLayouts: layouts }),
        vertex: { ...p.vertex, module: modules.get(p.vertex.module) },
        fragment: { ...p.fragment, module: modules.get(p.fragment.module) },
        primitive: p.primitive,
        depthStencil: p.depthStencil,
        multisample: p.multisample,
      });
      return { pipeline, layouts, format: p.fragment.targets[0].format };
    });

    this.textures = plan.textures.map((t) => {
      const texture = device.createTexture({
        label: t.label,
        size: [t.width, t.height, t.layers],
        mipLevelCount: t.mipLevelCount,
        format: t.format,
        usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST,
      });
      for (const l of t.levels) {
        device.queue.writeTexture(
          { texture, mipLevel: l.level, origin: [0, 0, l.layer] },
          bytes(l.data),
          { bytesPerRow: l.bytesPerRow, rowsPerImage: l.height },
          [l.width, l.height, 1],
        );
      }
      return texture.createView({ dimension: t.dimension });
    });
    this.samplers = plan.samplers.map((s) => device.createSampler(s));

    // Vertex and index chunks are shared between draws: one buffer per chunk.
    const buffers = new Map();
    const buffer = (chunk, usage) => {
      const key = `${chunk.offset}:${usage}`;
      if (!buffers.has(key)) {
        const b = device.createBuffer({ size: Math.max(4, Math.ceil(chunk.size / 4) * 4), usage: usage | GPUBufferUsage.COPY_DST });
        device.queue.writeBuffer(b, 0, data, chunk.offset, Math.ceil(chunk.size / 4) * 4);
        buffers.set(key, b);
      }
      return buffers.get(key);
    };
    this.draws = plan.draws.map((d) => {
      const { pipeline, layouts, format } = this.pipelines[d.pipeline];
      let uniformBuffer = null;
      let uniformBytes = null;
      if (d.uniforms) {
        uniformBytes = new Uint8Array(d.uniforms.size);
        uniformBytes.set(bytes(d.uniforms));
        uniformBuffer = device.createBuffer({ label: d.name, size: d.uniforms.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
      }
      const groups = layouts.map((layout, g) => device.createBindGroup({
        label: `${d.name} group ${g}`,
        layout,
        entries: d.bindings.filter((b) => b.group === g).map((b) => ({
          binding: b.binding,
          resource: b.uniforms ? { buffer: uniformBuffer } : b.texture !== undefined ? this.textures[b.texture] : this.samplers[b.sampler],
        })),
      }));
      return {
        plan: d,
        pipeline,
        format,
        groups,
        vertexBuffers: d.vertexBuffers.map((c) => buffer(c, GPUBufferUsage.VERTEX)),
        index: buffer(d.index, GPUBufferUsage.INDEX),
        uniformBuffer,
        uniformBytes,
      };
    });

    const samples = plan.msaa;
    const attachment = (format, usage, sampleCount, viewFormats = []) => device.createTexture({ size: [plan.width, plan.height], format, usage, sampleCount, viewFormats });
    this.depth = attachment(DEPTH_FORMAT, GPUTextureUsage.RENDER_ATTACHMENT, samples).createView();
    this.multisampled = samples > 1 ? attachment(this.colorFormat, GPUTextureUsage.RENDER_ATTACHMENT, samples, FRAME_FORMATS) : null;
    this.camera = { ...plan.camera };
    this.render();
    this.installOrbit();
  }

  // Fills the view-dependent members of every draw's uniforms for the current camera.
  fillView() {
    const cam = this.camera;
    const view = lookAt(cam.position, cam.target, cam.up);
    for (const d of this.draws) {
      if (!d.uniformBytes) continue;
      const v = d.plan.view;
      const w = new Float32Array(view);
      if (v.rotationOnly) w.set([0, 0, 0, 1], 12);
      const floats = new Float32Array(d.uniformBytes.buffer);
      const put = (offset, values) => floats.set(values, offset / 4);
      for (const m of v.members) {
        switch (m.semantic) {
          case 'WorldToView': put(m.offset, w); break;
          case 'ModelToView': put(m.offset, mul4(w, v.model)); break;
          case 'ModelToClip': put(m.offset, mul4(v.viewToClip, mul4(w, v.model))); break;
          case 'WorldToClip': put(m.offset, mul4(v.viewToClip, w)); break;
          case 'ViewNormalMatrix': {
            // The view's rotation times the model's normal matrix (the view is rigid).
            const n = mul3(upper3(w), v.normal);
            for (let c = 0; c < 3; c++) put(m.offset + 16 * c, n.subarray(c * 3, c * 3 + 3));
            break;
          }
          case 'CameraPosition': put(m.offset, cam.position); break;
          case 'GlLightPosition':
          case 'GlLightHalfVector': {
            const light = this.plan.lights[m.light];
            if (!light || light.color.every((c) => c === 0)) break;
            const p = light.position;
            const eye = [0, 1, 2].map((r) => w[r] * p[0] + w[4 + r] * p[1] + w[8 + r] * p[2] + w[12 + r]);
            if (m.semantic === 'GlLightPosition') {
              put(m.offset, [...eye, w[3] * p[0] + w[7] * p[1] + w[11] * p[2] + w[15]]);
            } else {
              put(m.offset, [...normalize(add(normalize(eye, [0, 0, 0]), [0, 0, 1]), [0, 0, 0]), 1]);
            }
            break;
          }
          default: throw new Error(`unknown view semantic ${m.semantic}`);
        }
      }
      this.device.queue.writeBuffer(d.uniformBuffer, 0, d.uniformBytes);
    }
  }

  // Records the frame into `target` (a texture of the frame's size with both views). Draws
  // whose effect switches the sRGB encoding go through the other view, each run of them a
  // pass of its own; the last pass has the frame's own view and resolves an MSAA frame.
  encode(target) {
    this.fillView();
    const c = this.plan.clear;
    const runs = [];
    for (const d of this.draws) {
      const last = runs[runs.length - 1];
      if (last && last.format === d.format) last.draws.push(d);
      else runs.push({ format: d.format, draws: [d] });
    }
    if (runs.length === 0 || runs[runs.length - 1].format !== this.colorFormat) runs.push({ format: this.colorFormat, draws: [] });
    const encoder = this.device.createCommandEncoder();
    runs.forEach((run, i) => {
      const [first, last] = [i === 0, i === runs.length - 1];
      const view = (texture) => texture.createView({ format: run.format });
      const pass = encoder.beginRenderPass({
        colorAttachments: [{
          view: view(this.multisampled ?? target),
          resolveTarget: this.multisampled && last ? view(target) : undefined,
          clearValue: { r: c[0], g: c[1], b: c[2], a: c[3] },
          loadOp: first ? 'clear' : 'load',
          storeOp: this.multisampled && last ? 'discard' : 'store',
        }],
        depthStencilAttachment: { view: this.depth, depthClearValue: 1, depthLoadOp: first ? 'clear' : 'load', depthStoreOp: last ? 'discard' : 'store' },
      });
      for (const d of run.draws) {
        pass.setPipeline(d.pipeline);
        d.groups.forEach((g, i) => pass.setBindGroup(i, g));
        d.vertexBuffers.forEach((b, i) => pass.setVertexBuffer(i, b));
        pass.setIndexBuffer(d.index, 'uint32');
        pass.drawIndexed(d.plan.indexCount);
      }
      pass.end();
    });
    return encoder;
  }

  // Draws a frame into the canvas. Resolves once it is there (at once for a WebGPU canvas).
  render() {
    if (this.context2d) {
      // Frames read back one at a time: an orbit's later frames wait for the earlier.
      this.shown = (this.shown ?? Promise.resolve()).then(async () => {
        const pixels = await this.readPixels();
        const image = new ImageData(new Uint8ClampedArray(pixels.buffer), this.plan.width, this.plan.height);
        this.context2d.putImageData(image, 0, 0);
      }).catch((e) => this.errors.push(e.message));
      return this.shown;
    }
    this.device.queue.submit([this.encode(this.context.getCurrentTexture()).finish()]);
    return Promise.resolve();
  }

  // Turns the camera about its target: `yaw` about its up vector, `pitch` about its right.
  orbit(yaw, pitch) {
    const cam = this.camera;
    const up = normalize(cam.up, [0, 1, 0]);
    let offset = rotate(sub(cam.position, cam.target), up, -yaw);
    const right = normalize(cross(offset, up), [1, 0, 0]);
    const pitched = rotate(offset, right, pitch);
    // Stop short of the poles, where the up vector and the view direction would meet.
    if (Math.abs(dot(normalize(pitched), up)) < 0.99) offset = pitched;
    cam.position = add(cam.target, offset);
    return this.render();
  }

  // Points the camera elsewhere: `{ position, target, up }`, any of them.
  setCamera(camera) {
    Object.assign(this.camera, camera);
    return this.render();
  }

  installOrbit() {
    let last = null;
    this.canvas.addEventListener('pointerdown', (e) => { last = [e.clientX, e.clientY]; this.canvas.setPointerCapture(e.pointerId); });
    this.canvas.addEventListener('pointerup', () => { last = null; });
    this.canvas.addEventListener('pointermove', (e) => {
      if (!last || this.detached) return;
      const [dx, dy] = [e.clientX - last[0], e.clientY - last[1]];
      last = [e.clientX, e.clientY];
      this.orbit(dx * 0.01, dy * 0.01);
    });
    this.canvas.addEventListener('wheel', (e) => {
      if (this.detached) return;
      e.preventDefault();
      const cam = this.camera;
      const k = Math.exp(Math.sign(e.deltaY) * 0.1);
      cam.position = add(cam.target, scale(sub(cam.position, cam.target), k));
      this.render();
    }, { passive: false });
  }

  // Stops listening for the device's errors (a player replaced by another on the same device).
  detach() {
    this.device.removeEventListener('uncapturederror', this.onError);
    this.detached = true;
  }

  // The current frame drawn into a texture and read back: RGBA8 sRGB, rows top first, as the
  // runtime's frames are.
  async readPixels() {
    const { width, height } = this.plan;
    const texture = this.device.createTexture({
      size: [width, height],
      format: this.colorFormat,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
      viewFormats: FRAME_FORMATS,
    });
    const encoder = this.encode(texture);
    const row = Math.ceil((width * 4) / 256) * 256;
    const buffer = this.device.createBuffer({ size: row * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    encoder.copyTextureToBuffer({ texture }, { buffer, bytesPerRow: row }, [width, height]);
    this.device.queue.submit([encoder.finish()]);
    await buffer.mapAsync(GPUMapMode.READ);
    const padded = new Uint8Array(buffer.getMappedRange());
    const pixels = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) pixels.set(padded.subarray(y * row, y * row + width * 4), y * width * 4);
    buffer.unmap();
    texture.destroy();
    return pixels;
  }
}
