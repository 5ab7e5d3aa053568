// The page run_points.mjs loads: each job's fragment shader evaluated at single points, as the
// conformance suite evaluates PTL programs (P the point, uv = P.xy, N = (0, 0, 1),
// I = (0, 0, -1); derivatives 0, since every pixel of the 2x2 quad shades the same point).
export const pointPage = `<!doctype html><html><body><canvas id="c" width="1" height="1"></canvas><script>
const vertex = \`#version 300 es
in vec2 corner;
uniform vec3 ptl_at;
out vec3 P; out vec3 N; out vec2 uv; out vec3 Pref; out vec3 I; out vec4 C; out vec4 Cd;
void main() {
  P = ptl_at; Pref = ptl_at; uv = ptl_at.xy; N = vec3(0.0, 0.0, 1.0); I = vec3(0.0, 0.0, -1.0);
  C = vec4(0.0); Cd = vec4(1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}\`;
const gl = document.getElementById('c').getContext('webgl2');
gl.getExtension('EXT_color_buffer_float');
const quad = gl.createBuffer();
gl.bindBuffer(gl.ARRAY_BUFFER, quad);
gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
function compile(type, text) {
  const s = gl.createShader(type);
  gl.shaderSource(s, text);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}
function setUniform(program, name, values) {
  const u = gl.getUniformLocation(program, name);
  if (u === null) return;
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
  let info = null;
  for (let i = 0; i < count; ++i) { const a = gl.getActiveUniform(program, i); if (a.name === name || a.name === name + '[0]') info = a; }
  const v = values, t = info.type;
  const f = { [gl.FLOAT]: 'uniform1fv', [gl.FLOAT_VEC2]: 'uniform2fv', [gl.FLOAT_VEC3]: 'uniform3fv', [gl.FLOAT_VEC4]: 'uniform4fv',
              [gl.INT]: 'uniform1iv', [gl.INT_VEC2]: 'uniform2iv', [gl.INT_VEC3]: 'uniform3iv', [gl.INT_VEC4]: 'uniform4iv',
              [gl.BOOL]: 'uniform1iv', [gl.BOOL_VEC2]: 'uniform2iv', [gl.BOOL_VEC3]: 'uniform3iv', [gl.BOOL_VEC4]: 'uniform4iv' }[t];
  if (f) gl[f](u, f.endsWith('iv') ? v.map(Math.round) : v);
  else if (t === gl.FLOAT_MAT2) gl.uniformMatrix2fv(u, false, v);
  else if (t === gl.FLOAT_MAT3) gl.uniformMatrix3fv(u, false, v);
  else if (t === gl.FLOAT_MAT4) gl.uniformMatrix4fv(u, false, v);
}
window.runJob = ({ frag, points, uniforms, time }) => {
  let program;
  try {
    program = gl.createProgram();
    gl.attachShader(program, compile(gl.VERTEX_SHADER, vertex));
    gl.attachShader(program, compile(gl.FRAGMENT_SHADER, frag));
    gl.bindAttribLocation(program, 0, 'corner');
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  } catch (e) {
    return { error: String(e.message || e) };
  }
  gl.useProgram(program);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  for (const [name, values] of Object.entries(uniforms)) setUniform(program, name, values);
  setUniform(program, 'time', [time]);
  const target = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, target);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, points.length, 1);
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
  points.forEach((p, i) => {
    gl.viewport(i, 0, 1, 1);
    gl.uniform3fv(gl.getUniformLocation(program, 'ptl_at'), p);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  });
  const out = new Float32Array(points.length * 4);
  gl.readPixels(0, 0, points.length, 1, gl.RGBA, gl.FLOAT, out);
  gl.deleteFramebuffer(fb);
  gl.deleteTexture(target);
  gl.deleteProgram(program);
  // NaN and infinities survive the float framebuffer; JSON has no words for them.
  return { colors: Array.from(out).map((v) => (Number.isFinite(v) ? v : String(v))) };
};
</script></body></html>`;
