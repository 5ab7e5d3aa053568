// The page run_fragment.mjs loads: WebGL2 in a canvas, a full-screen quad whose varyings are
// what `proctex bake` supplies, drawn into an RGBA32F framebuffer and read back as floats.
export const renderPage = `<!doctype html><html><body><canvas id="c"></canvas><script>
const vertex = \`#version 300 es
in vec2 corner;
uniform vec4 region;
out vec3 P; out vec3 N; out vec2 uv; out vec3 Pref; out vec3 I; out vec4 C; out vec4 Cd;
void main() {
  uv = corner * 0.5 + 0.5;
  P = vec3(region.xy + uv * (region.zw - region.xy), 0.0);
  N = vec3(0.0, 0.0, 1.0); Pref = P; I = vec3(0.0, 0.0, -1.0); C = vec4(0.0); Cd = vec4(1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}\`;
window.renderFragment = ({ frag, width, height, region, time, uniforms }) => {
  const canvas = document.getElementById('c');
  canvas.width = width; canvas.height = height;
  const gl = canvas.getContext('webgl2');
  if (!gl) return { error: 'no WebGL2 context' };
  if (!gl.getExtension('EXT_color_buffer_float')) return { error: 'no EXT_color_buffer_float' };
  const compile = (type, text) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, text);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
    return s;
  };
  let program;
  try {
    program = gl.createProgram();
    gl.attachShader(program, compile(gl.VERTEX_SHADER, vertex));
    gl.attachShader(program, compile(gl.FRAGMENT_SHADER, frag));
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  } catch (e) {
    return { error: String(e.message || e) };
  }
  gl.useProgram(program);
  const quad = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, quad);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
  const loc = gl.getAttribLocation(program, 'corner');
  gl.enableVertexAttribArray(loc);
  gl.vertexAttribPointer(loc, 2, gl.FLOAT, false, 0, 0);
  gl.uniform4fv(gl.getUniformLocation(program, 'region'), region);
  const set = (name, values) => {
    const u = gl.getUniformLocation(program, name);
    if (u === null) return;
    const info = [...Array(gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS)).keys()]
      .map((i) => gl.getActiveUniform(program, i)).find((a) => a.name === name || a.name === name + '[0]');
    const v = Array.isArray(values) ? values : [values];
    const t = info.type;
    if (t === gl.FLOAT) gl.uniform1fv(u, v); else if (t === gl.FLOAT_VEC2) gl.uniform2fv(u, v);
    else if (t === gl.FLOAT_VEC3) gl.uniform3fv(u, v); else if (t === gl.FLOAT_VEC4) gl.uniform4fv(u, v);
    else if (t === gl.INT || t === gl.BOOL) gl.uniform1iv(u, v); else if (t === gl.INT_VEC2 || t === gl.BOOL_VEC2) gl.uniform2iv(u, v);
    else if (t === gl.INT_VEC3 || t === gl.BOOL_VEC3) gl.uniform3iv(u, v); else if (t === gl.INT_VEC4 || t === gl.BOOL_VEC4) gl.uniform4iv(u, v);
    else if (t === gl.FLOAT_MAT2) gl.uniformMatrix2fv(u, false, v); else if (t === gl.FLOAT_MAT3) gl.uniformMatrix3fv(u, false, v);
    else if (t === gl.FLOAT_MAT4) gl.uniformMatrix4fv(u, false, v);
  };
  set('time', time);
  for (const [name, values] of Object.entries(uniforms)) set(name, values);
  const target = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, target);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
  gl.viewport(0, 0, width, height);
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  const pixels = new Float32Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, pixels);
  const err = gl.getError();
  if (err) return { error: 'WebGL error ' + err };
  // GL's rows run from the bottom; images from the top.
  const rows = new Float32Array(width * height * 4);
  for (let y = 0; y < height; ++y)
    rows.set(pixels.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  return { pixels: Array.from(rows) };
};
</script></body></html>`;
