// The page the GLSL tools load (run_fragment.mjs, run_points.mjs): WebGL2 in a canvas, drawing
// into an RGBA32F framebuffer that is read back as floats, so values are neither clamped nor
// quantised. The vertex shaders supply the varyings of glsl/emitter.h:
//   renderFragment: a full-screen quad shaded as `proctex bake` shades the plane;
//   runJob: single points, as the conformance suite evaluates programs (P the point,
//           uv = P.xy, derivatives 0 since every pixel of the 2x2 quad shades the same point);
//   renderPasted: a shader as its own tool runs it (glslCanvas: GLSL ES 1.00 or 3.00 with
//           u_resolution, u_time, u_mouse; Shadertoy: mainImage wrapped as Shadertoy wraps it),
//           with the uniform values texture/conventions.cpp binds on the CPU.
import { uploadImageTexture } from '../src/image_textures.js';

export const harnessPage = `<!doctype html><html><body><canvas id="c" width="1" height="1"></canvas><script>
const planeVertex = \`#version 300 es
in vec2 corner;
uniform vec4 ptl_region;
out vec3 P; out vec3 N; out vec2 uv; out vec3 Pref; out vec3 I; out vec4 C; out vec4 Cd;
void main() {
  uv = corner * 0.5 + 0.5;
  P = vec3(ptl_region.xy + uv * (ptl_region.zw - ptl_region.xy), 0.0);
  N = vec3(0.0, 0.0, 1.0); Pref = P; I = vec3(0.0, 0.0, -1.0); C = vec4(0.0); Cd = vec4(1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}\`;
const pointVertex = \`#version 300 es
in vec2 corner;
uniform vec3 ptl_at;
out vec3 P; out vec3 N; out vec2 uv; out vec3 Pref; out vec3 I; out vec4 C; out vec4 Cd;
void main() {
  P = ptl_at; Pref = ptl_at; uv = ptl_at.xy; N = vec3(0.0, 0.0, 1.0); I = vec3(0.0, 0.0, -1.0);
  C = vec4(0.0); Cd = vec4(1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}\`;
const canvas = document.getElementById('c');
const gl = canvas.getContext('webgl2');
const floatTargets = gl && gl.getExtension('EXT_color_buffer_float');
let quad = null;

function compile(type, text) {
  const s = gl.createShader(type);
  gl.shaderSource(s, text);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}

// The program of a vertex and a fragment shader, bound to the quad, or throws the driver's log.
function build(vertex, frag) {
  if (!gl) throw new Error('no WebGL2 context');
  if (!floatTargets) throw new Error('no EXT_color_buffer_float');
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl.VERTEX_SHADER, vertex));
  gl.attachShader(program, compile(gl.FRAGMENT_SHADER, frag));
  gl.bindAttribLocation(program, 0, 'corner');
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  gl.useProgram(program);
  if (!quad) {
    quad = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, quad);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
  }
  gl.bindBuffer(gl.ARRAY_BUFFER, quad);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  return program;
}

// Sets a uniform (any scalar, vector, matrix or array of them) from a flat list of numbers.
function setUniform(program, name, values) {
  const u = gl.getUniformLocation(program, name);
  if (u === null) return;
  let info = null;
  for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS); ++i) {
    const a = gl.getActiveUniform(program, i);
    if (a.name === name || a.name === name + '[0]') info = a;
  }
  const v = [].concat(values).map(Number), t = info.type;
  const f = { [gl.FLOAT]: 'uniform1fv', [gl.FLOAT_VEC2]: 'uniform2fv', [gl.FLOAT_VEC3]: 'uniform3fv', [gl.FLOAT_VEC4]: 'uniform4fv',
              [gl.INT]: 'uniform1iv', [gl.INT_VEC2]: 'uniform2iv', [gl.INT_VEC3]: 'uniform3iv', [gl.INT_VEC4]: 'uniform4iv',
              [gl.BOOL]: 'uniform1iv', [gl.BOOL_VEC2]: 'uniform2iv', [gl.BOOL_VEC3]: 'uniform3iv', [gl.BOOL_VEC4]: 'uniform4iv' }[t];
  if (f) gl[f](u, f.endsWith('iv') ? v.map(Math.round) : v);
  else if (t === gl.FLOAT_MAT2) gl.uniformMatrix2fv(u, false, v);
  else if (t === gl.FLOAT_MAT3) gl.uniformMatrix3fv(u, false, v);
  else if (t === gl.FLOAT_MAT4) gl.uniformMatrix4fv(u, false, v);
}

function floatTarget(width, height) {
  const texture = gl.createTexture();
  // A unit of its own, so that it does not replace the image textures bound from unit 0 up.
  gl.activeTexture(gl.TEXTURE15);
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  const read = () => {
    const out = new Float32Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, out);
    gl.deleteFramebuffer(fb);
    gl.deleteTexture(texture);
    return out;
  };
  return read;
}

function setAll(program, uniforms, time) {
  for (const [name, values] of Object.entries(uniforms || {})) setUniform(program, name, values);
  setUniform(program, 'time', [time || 0]);
}

// Binds the images, draws the full-screen quad into a float target and reads it back in image
// order (GL's rows run from the bottom; images from the top); deletes the program.
async function drawImage(program, textures, width, height) {
  try { await bindTextures(program, textures); } catch (e) { gl.deleteProgram(program); return { error: String(e.message || e) }; }
  const read = floatTarget(width, height);
  gl.viewport(0, 0, width, height);
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  const pixels = read();
  gl.deleteProgram(program);
  const err = gl.getError();
  if (err) return { error: 'WebGL error ' + err };
  const rows = new Float32Array(width * height * 4);
  for (let y = 0; y < height; ++y)
    rows.set(pixels.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  return { pixels: Array.from(rows) };
}

window.renderFragment = async ({ frag, width, height, region, time, uniforms, textures }) => {
  let program;
  try { program = build(planeVertex, frag); } catch (e) { return { error: String(e.message || e) }; }
  canvas.width = width; canvas.height = height;
  gl.uniform4fv(gl.getUniformLocation(program, 'ptl_region'), region);
  setAll(program, uniforms, time);
  return drawImage(program, textures, width, height);
};

// Shadertoy's own wrapping of mainImage (its "Shader Inputs" and main).
const shadertoyHeader = \`#version 300 es
precision highp float; precision highp int;
uniform vec3 iResolution; uniform float iTime; uniform float iTimeDelta; uniform int iFrame;
uniform float iFrameRate; uniform vec4 iMouse; uniform vec4 iDate; uniform float iSampleRate;
uniform float iChannelTime[4]; uniform vec3 iChannelResolution[4];
uniform sampler2D iChannel0; uniform sampler2D iChannel1; uniform sampler2D iChannel2; uniform sampler2D iChannel3;
out vec4 shadertoy_out;
\`;
const shadertoyMain = \`
void main() { vec4 c = vec4(0.0, 0.0, 0.0, 1.0); mainImage(c, gl_FragCoord.xy); shadertoy_out = c; }\`;

// Image textures bound as the editor binds them (web/src/image_textures.js, inlined here).
// textures: [{name, url (a data URL of the file), wrap: repeat|clamp|mirror}].
${uploadImageTexture.toString()}
async function bindTextures(program, textures) {
  for (let unit = 0; unit < (textures || []).length; ++unit) {
    const t = textures[unit];
    const image = new Image();
    await new Promise((done, fail) => { image.onload = done; image.onerror = () => fail(new Error('cannot decode ' + t.name)); image.src = t.url; });
    gl.activeTexture(gl.TEXTURE0 + unit);
    uploadImageTexture(gl, image, t.wrap || 'repeat');
    const loc = gl.getUniformLocation(program, t.name);
    if (loc !== null) gl.uniform1i(loc, unit);
  }
}

window.renderPasted = async ({ source, tool, width, height, time, mouse, textures }) => {
  const es3 = tool === 'shadertoy' || /^\\s*#\\s*version\\s+300\\s+es/m.test(source);
  const vertex = es3 ? '#version 300 es\\nin vec2 corner;\\nvoid main() { gl_Position = vec4(corner, 0.0, 1.0); }'
                     : 'attribute vec2 corner;\\nvoid main() { gl_Position = vec4(corner, 0.0, 1.0); }';
  const frag = tool === 'shadertoy' ? shadertoyHeader + source + shadertoyMain : source;
  let program;
  try { program = build(vertex, frag); } catch (e) { return { error: String(e.message || e) }; }
  canvas.width = width; canvas.height = height;
  const [mx, my] = mouse || [0, 0], t = time || 0, date = [1970, 0, 1, t];
  const values = {
    u_resolution: [width, height], u_time: [t], u_delta: [0], u_mouse: [mx, my], u_date: date,
    iResolution: [width, height, 1], iTime: [t], iTimeDelta: [0], iFrame: [0], iFrameRate: [60],
    iMouse: [mx, my, mx, my], iDate: date, iSampleRate: [44100], iChannelTime: [t, t, t, t],
    iChannelResolution: new Array(12).fill(0) };
  for (const [name, v] of Object.entries(values)) setUniform(program, name, v);
  return drawImage(program, textures, width, height);
};

window.runJob = ({ frag, points, uniforms, time }) => {
  let program;
  try { program = build(pointVertex, frag); } catch (e) { return { error: String(e.message || e) }; }
  setAll(program, uniforms, time);
  const read = floatTarget(points.length, 1);
  points.forEach((p, i) => {
    gl.viewport(i, 0, 1, 1);
    gl.uniform3fv(gl.getUniformLocation(program, 'ptl_at'), p);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  });
  const out = read();
  gl.deleteProgram(program);
  // NaN and infinities survive the float framebuffer; JSON has no words for them.
  return { colors: Array.from(out).map((v) => (Number.isFinite(v) ? v : String(v))) };
};
</script></body></html>`;
