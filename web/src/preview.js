// The WebGL2 preview: the texture's fragment shader (proctex glsl --target webgl2) on a plane,
// sphere or torus. The vertex shader supplies the varyings of glsl/emitter.h in object space:
// P and Pref the position, N the normal, uv the surface parameters, I the view direction. The
// plane is the unit square seen straight on, exactly as `proctex bake` shades it.
import { uploadImageTexture } from './image_textures.js';
import { meshFor } from './shapes.js';

const VERTEX = `#version 300 es
in vec3 position; in vec3 normal; in vec2 texcoord;
uniform mat4 view_projection; uniform mat4 model;
out vec3 P; out vec3 N; out vec2 uv; out vec3 Pref; out vec3 I; out vec4 C; out vec4 Cd;
void main() {
  P = position; Pref = position; N = normal; uv = texcoord;
  vec4 world = model * vec4(position, 1.0);
  I = normalize(world.xyz - vec3(0.0, 0.0, 4.2));
  C = vec4(0.0); Cd = vec4(1.0);
  gl_Position = view_projection * world;
}`;

function compile(gl, type, text) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, text);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(shader);
    gl.deleteShader(shader);
    throw new Error(log);
  }
  return shader;
}

function perspective(aspect) {
  const f = 1 / Math.tan(0.5 * 0.7), near = 0.1, far = 20;
  return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0];
}

function multiply(a, b) {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; ++c) for (let r = 0; r < 4; ++r) for (let k = 0; k < 4; ++k) out[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  return out;
}

function rotation(angle, tilt) {
  const c = Math.cos(angle), s = Math.sin(angle), ct = Math.cos(tilt), st = Math.sin(tilt);
  const spin = [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1];
  const lean = [1, 0, 0, 0, 0, ct, st, 0, 0, -st, ct, 0, 0, 0, 0, 1];
  return multiply(lean, spin);
}

export class Preview {
  constructor(canvas) {
    this.canvas = canvas;
    this.gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false });
    this.program = null;
    this.shape = 'plane';
    this.values = {};
    this.uniforms = [];
    this.textures = [];  // the samplers' names, bound to texture units 0, 1, ... in this order
    this.images = {};    // sampler name -> { texture, width, height }, what setImage bound
    this.animated = false;
    this.start = performance.now();
    this.meshes = {};
    this.lost = false;
    this.frames = 0;
    this.mouse = [0, 0];  // canvas pixels from the bottom left, as glslCanvas and Shadertoy give it
    canvas.addEventListener('webglcontextlost', (e) => { e.preventDefault(); this.lost = true; });
    canvas.addEventListener('mousemove', (e) => {
      const r = canvas.getBoundingClientRect();
      this.mouse = [(e.clientX - r.left) * canvas.width / r.width, (r.bottom - e.clientY) * canvas.height / r.height];
      if (this.uniforms.some((u) => u.convention && /mouse/i.test(u.name))) this.draw();
    });
  }

  // Replaces the fragment shader; throws with the driver's log when it does not compile.
  setShader(fragment, uniforms, readsTime, textures = []) {
    const gl = this.gl;
    const program = gl.createProgram();
    gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, VERTEX));
    gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, fragment));
    ['position', 'normal', 'texcoord'].forEach((name, index) => gl.bindAttribLocation(program, index, name));
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
    if (this.program) gl.deleteProgram(this.program);
    this.program = program;
    this.uniforms = uniforms;
    this.textures = textures;
    this.animated = readsTime || uniforms.some((u) => u.convention && /time|delta|frame|date/i.test(u.name));
    this.draw();
  }

  setShape(shape) { this.shape = shape; this.draw(); }

  // A tool's uniform for this frame, with the values texture/conventions.cpp gives the CPU.
  frameValue(name, time) {
    const w = this.canvas.width, h = this.canvas.height, [mx, my] = this.mouse;
    const values = {
      u_resolution: [w, h], u_time: time, u_delta: 1 / 60, u_mouse: [mx, my], u_date: [1970, 0, 1, time],
      iResolution: [w, h, 1], iTime: time, iTimeDelta: 1 / 60, iFrame: this.frames, iFrameRate: 60,
      iMouse: [mx, my, mx, my], iDate: [1970, 0, 1, time], iSampleRate: 44100,
      iChannelTime: [time, time, time, time], iChannelResolution: this.channelResolution(),
    };
    return values[name];
  }
  setValue(name, value) { this.values[name] = value; this.draw(); }

  // Binds a decoded image (an HTMLImageElement; null unbinds) to sampler `name`. `size` is the
  // image's own [width, height] when the server sent a smaller mip level of it.
  setImage(name, image, wrap, size) {
    const gl = this.gl;
    if (this.images[name]) gl.deleteTexture(this.images[name].texture);
    delete this.images[name];
    if (image) {
      gl.activeTexture(gl.TEXTURE0);
      const [width, height] = size ?? [image.naturalWidth, image.naturalHeight];
      this.images[name] = { texture: uploadImageTexture(gl, image, wrap), width, height };
    }
    this.draw();
  }

  // Shadertoy's iChannelResolution: the sizes of the images bound to iChannel0..3.
  channelResolution() {
    return [0, 1, 2, 3].flatMap((i) => {
      const image = this.images[`iChannel${i}`];
      return image ? [image.width, image.height, 1] : [0, 0, 0];
    });
  }

  mesh(shape) {
    if (!this.meshes[shape]) {
      const gl = this.gl, m = meshFor(shape);
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      const buffer = (data, target = gl.ARRAY_BUFFER) => {
        const b = gl.createBuffer();
        gl.bindBuffer(target, b);
        gl.bufferData(target, data, gl.STATIC_DRAW);
      };
      buffer(m.vertices);
      const stride = 8 * 4;
      [['position', 3, 0], ['normal', 3, 12], ['texcoord', 2, 24]].forEach(([, size, offset], index) => {
        gl.enableVertexAttribArray(index);
        gl.vertexAttribPointer(index, size, gl.FLOAT, false, stride, offset);
      });
      buffer(m.indices, gl.ELEMENT_ARRAY_BUFFER);
      this.meshes[shape] = { vao, count: m.indices.length };
    }
    return this.meshes[shape];
  }

  setUniform(program, info, value) {
    const gl = this.gl, loc = gl.getUniformLocation(program, info.name);
    if (loc === null) return;
    const v = (Array.isArray(value) ? value : [value]).flat().map(Number);
    const t = info.type.replace(/\[\d+\]$/, '');  // an array takes its elements' setter
    if (t === 'float') gl.uniform1fv(loc, v);
    else if (/^vec[234]$/.test(t)) gl[`uniform${t[3]}fv`](loc, v);
    else if (t === 'int' || t === 'bool') gl.uniform1iv(loc, v.map(Math.round));
    else if (/^[ib]vec[234]$/.test(t)) gl[`uniform${t[4]}iv`](loc, v.map(Math.round));
    else if (/^mat[234]$/.test(t)) gl[`uniformMatrix${t[3]}fv`](loc, false, v);
  }

  // The point of the solid under pixel (x, y) (from the bottom) of the last frame, in object
  // space as the vertex shader gives it (P, N, uv of shapes.js, on the true sphere or torus), and
  // that frame's time; null off the solid or on the plane.
  surfacePointAt(x, y) {
    if (this.shape === 'plane' || !this.drawn) return null;
    const { model, time } = this.drawn, w = this.canvas.width, h = this.canvas.height;
    const f = 1 / Math.tan(0.5 * 0.7);
    const view = [((2 * (x + 0.5)) / w - 1) * (w / h) / f, ((2 * (y + 0.5)) / h - 1) / f, -1];
    // The model is a rotation (column-major): its transpose takes world to object space.
    const toObject = (v) => [0, 1, 2].map((r) => model[4 * r] * v[0] + model[4 * r + 1] * v[1] + model[4 * r + 2] * v[2]);
    const o = toObject([0, 0, 4.2]), dl = Math.hypot(...view), d = toObject(view.map((c) => c / dl));
    const at = (t) => [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
    const turn = (a) => (a < 0 ? a + 2 * Math.PI : a) / (2 * Math.PI);
    if (this.shape === 'sphere') {
      const b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2], c = o[0] ** 2 + o[1] ** 2 + o[2] ** 2 - 1;
      if (b * b - c < 0) return null;
      const p = at(-b - Math.sqrt(b * b - c));
      return { P: p, N: p, uv: [turn(Math.atan2(p[2], p[0])), Math.asin(Math.max(-1, Math.min(1, p[1]))) / Math.PI + 0.5], time };
    }
    // The torus of radii 1 and 0.4 about y, by sphere tracing its distance function.
    const R = 1, r = 0.4;
    const distance = (p) => Math.hypot(Math.hypot(p[0], p[2]) - R, p[1]) - r;
    let t = 0;
    for (let i = 0; i < 256 && t < 10; ++i) {
      const step = distance(at(t));
      if (step < 1e-6) {
        const p = at(t), around = Math.atan2(p[2], p[0]), ring = [Math.cos(around) * R, 0, Math.sin(around) * R];
        const n = [p[0] - ring[0], p[1], p[2] - ring[2]], nl = Math.hypot(...n);
        const normal = n.map((c) => c / nl);
        const tube = Math.atan2(normal[1], normal[0] * Math.cos(around) + normal[2] * Math.sin(around));  // shapes.js's b
        return { P: ring.map((c, k) => c + r * normal[k]), N: normal, uv: [turn(around), turn(tube)], time };
      }
      t += step;
    }
    return null;
  }

  draw() {
    if (!this.program || this.lost) return;
    const gl = this.gl, program = this.program;
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(0.08, 0.08, 0.09, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.useProgram(program);
    const time = (performance.now() - this.start) / 1000;
    const flat = this.shape === 'plane';
    // The plane fills the view as a bake does; the solids turn slowly when the texture animates.
    const model = flat ? [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, -1, -1, 0, 1] : rotation(this.animated ? 0.3 * time : 0.6, this.shape === 'torus' ? 0.8 : 0.45);
    this.drawn = { model, time };  // what surfacePointAt sees
    const viewProjection = flat ? [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]
                                : multiply(perspective(this.canvas.width / this.canvas.height), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -4.2, 1]);
    gl.uniformMatrix4fv(gl.getUniformLocation(program, 'model'), false, model);
    gl.uniformMatrix4fv(gl.getUniformLocation(program, 'view_projection'), false, viewProjection);
    const timeLoc = gl.getUniformLocation(program, 'time');
    if (timeLoc !== null) gl.uniform1f(timeLoc, time);
    for (const info of this.uniforms)
      this.setUniform(program, info, info.convention ? this.frameValue(info.name, time) : this.values[info.name] ?? info.default);
    this.textures.forEach((name, unit) => {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, this.images[name]?.texture ?? null);  // none: black, as unbound in GL
      const loc = gl.getUniformLocation(program, name);
      if (loc !== null) gl.uniform1i(loc, unit);
    });
    this.frames += 1;
    const mesh = this.mesh(this.shape);
    gl.bindVertexArray(mesh.vao);
    gl.drawElements(gl.TRIANGLES, mesh.count, gl.UNSIGNED_INT, 0);
    if (this.animated && !this.frame) {
      this.frame = requestAnimationFrame(() => { this.frame = 0; this.draw(); });
    }
  }
}
