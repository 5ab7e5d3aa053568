// The live editor: CodeMirror 6 on the left; as the text changes (debounced) the server
// compiles it (POST /api/compile), errors become inline markers at their line and column, and
// the GLSL runs in the WebGL2 preview with a widget per uniform. Render and Bake ask the server
// for the CPU's pictures of the same texture and values.
import { EditorView, basicSetup } from 'codemirror';
import { cpp } from '@codemirror/lang-cpp';
import { setDiagnostics } from '@codemirror/lint';
import { Preview } from './preview.js';
import { appendImageWidgets, buildWidgets } from './uniform_widgets.js';

const NEW_TEXTURE = `// A new texture: edit me.
uniform float Frequency = 6.0;  // range 1..20
uniform vec3 Warm = vec3(0.9, 0.5, 0.2);
uniform vec3 Cool = vec3(0.1, 0.2, 0.5);
varying vec3 P;

void main() {
    float n = fbm(P * Frequency);
    gl_FragColor = vec4(mix(Cool, Warm, 0.5 + 0.5 * n), 1.0);
}
`;

const $ = (id) => document.getElementById(id);
const status = $('status');
const preview = new Preview($('preview'));
let values = {};
let uniforms = [];
let uniformKey = '';
let compiled = 0;  // how many compile answers have arrived (for tests)
let current = '';  // the path of the open texture under --root
let images = [];   // the images under --root, for the samplers
const bindings = {};  // sampler name -> { path, wrap }: what the preview and the CPU jobs bind

function say(text, error = false) {
  status.textContent = text;
  status.className = error ? 'error' : '';
}

async function api(path, body, type = 'application/json') {
  const response = await fetch(path, { method: 'POST', headers: { 'Content-Type': type }, body });
  if (!response.ok) {
    let message = response.statusText;
    try { message = (await response.json()).error; } catch { /* not JSON */ }
    throw new Error(message);
  }
  return response;
}

function toDiagnostics(doc, list) {
  return list.map((d) => {
    const line = doc.line(Math.min(Math.max(d.line, 1), doc.lines));
    const from = Math.min(line.from + Math.max(d.column - 1, 0), line.to);
    const to = Math.max(Math.min(line.from + Math.max(d.end_column - 1, 0), line.to), from);
    return { from, to: to === from ? Math.min(from + 1, line.to) : to, severity: d.severity === 'note' ? 'info' : d.severity, message: d.message };
  });
}

async function compileNow() {
  const source = view.state.doc.toString();
  const show = $('show').value.trim();
  let result;
  try {
    // With a variable to show, the server rewrites the texture to put it in place of the colour.
    result = show ? await (await api('/api/compile', JSON.stringify({ source, show }))).json()
                  : await (await api('/api/compile', source, 'text/plain')).json();
  } catch (e) {
    say(`compile request failed: ${e.message}`, true);
    return;
  }
  if (source !== view.state.doc.toString() || show !== $('show').value.trim()) return;  // a newer one will compile
  view.dispatch(setDiagnostics(view.state, toDiagnostics(view.state.doc, result.diagnostics)));
  const errors = result.diagnostics.filter((d) => d.severity === 'error');
  if (!result.glsl) {
    say(`${errors.length} error${errors.length === 1 ? '' : 's'}: ${errors[0]?.message ?? ''}`, true);
  } else {
    try {
      const key = JSON.stringify([result.uniforms.map((u) => [u.name, u.type, u.range]), result.textures]);
      uniforms = result.uniforms;
      if (key !== uniformKey) {
        uniformKey = key;
        buildWidgets($('uniforms'), uniforms, values, (name, value) => { values[name] = value; preview.setValue(name, value); });
        appendImageWidgets($('uniforms'), result.textures, images, bindings, bindImage);
      }
      preview.values = values;
      preview.setShader(result.glsl, uniforms, result.reads_time, result.textures);
      say(show ? `showing ${show} (scalars grey, vectors as RGB)` : 'ok');
    } catch (e) {
      say(`the browser could not compile the GLSL: ${e.message}`, true);
    }
  }
  compiled += 1;
  document.body.dataset.compiled = String(compiled);
}

let timer = 0;
const view = new EditorView({
  doc: NEW_TEXTURE,
  parent: $('editor'),
  extensions: [basicSetup, cpp(), EditorView.updateListener.of((u) => {
    if (!u.docChanged) return;
    clearTimeout(timer);
    timer = setTimeout(compileNow, 250);
  })],
});

function cpuRequest(extra) {
  const sent = {};
  // The tools' uniforms are left to the command, which binds them for its own image.
  for (const u of uniforms) if (!u.convention) sent[u.name] = values[u.name] ?? u.default;
  return JSON.stringify({ source: view.state.doc.toString(), uniforms: sent, textures: bindings, ...extra });
}

// Binds an image of the served directory to a sampler, in the preview (as the server decodes
// it, a smaller mip level for images over 2048 texels a side) and for Render and Bake.
let imagesLoaded = 0;  // how many images the preview has bound (for tests)
async function bindImage(name, path, wrap) {
  if (!path) {
    delete bindings[name];
    preview.setImage(name, null);
    return;
  }
  bindings[name] = { path, wrap };
  try {
    const response = await fetch(`/api/image?path=${encodeURIComponent(path)}`);
    if (!response.ok) throw new Error((await response.json()).error);
    const size = (response.headers.get('X-Image-Size') || '').split('x').map(Number);
    const url = URL.createObjectURL(await response.blob());
    const image = new Image();
    await new Promise((done, fail) => { image.onload = done; image.onerror = () => fail(new Error('cannot decode it')); image.src = url; });
    URL.revokeObjectURL(url);
    if (bindings[name]?.path !== path) return;  // another choice came meanwhile
    preview.setImage(name, image, wrap, size.length === 2 && size.every((v) => v > 0) ? size : undefined);
    imagesLoaded += 1;
    document.body.dataset.images = String(imagesLoaded);
    say(`${name}: ${path}`);
  } catch (e) {
    say(`image ${path}: ${e.message}`, true);
  }
}

// A texture's first line may name its images, relative to its own file, as the examples'
// shaders do: "// ...; textures: NAME=IMAGE[:WRAP] NAME=IMAGE...".
function bindNamedImages(source, path) {
  const line = source.split('\n', 1)[0];
  const listed = /^\/\/.*\btextures:\s*([^;]+)/.exec(line);
  if (!listed) return;
  const base = path.includes('/') ? path.slice(0, path.lastIndexOf('/') + 1) : '';
  for (const entry of listed[1].trim().split(/[\s,]+/)) {
    const [name, file] = entry.split('=');
    if (!name || !file) continue;
    const wrapped = /^(.*):(repeat|clamp|mirror)$/.exec(file);
    const parts = (base + (wrapped ? wrapped[1] : file)).split('/');
    const resolved = [];
    for (const part of parts) {
      if (part === '..') resolved.pop();
      else if (part !== '.' && part !== '') resolved.push(part);
    }
    bindImage(name, resolved.join('/'), wrapped ? wrapped[2] : 'repeat');
  }
}

$('shape').addEventListener('change', () => preview.setShape($('shape').value));
$('show').addEventListener('change', () => { $('probe').textContent = ''; compileNow(); });

// The shown value under the cursor, exactly, from the CPU: on the plane, pixel (x, y) of the
// preview is the bake's; on the sphere and torus, the surface point under it.
let probing = false, probeAgain = null;
async function probeAt(x, y) {
  const show = $('show').value.trim();
  if (!show) return;
  const point = $('shape').value === 'plane' ? null : preview.surfacePointAt(x, y);
  if ($('shape').value !== 'plane' && !point) { $('probe').textContent = `(${x}, ${y}) is off the ${$('shape').value}`; return; }
  if (probing) { probeAgain = [x, y]; return; }
  probing = true;
  try {
    const canvas = $('preview'), sent = {};
    for (const u of uniforms) if (!u.convention) sent[u.name] = values[u.name] ?? u.default;
    const request = { source: view.state.doc.toString(), show, uniforms: sent, textures: bindings,
                      x, y, width: canvas.width, height: canvas.height };
    if (point) Object.assign(request, { point: { P: point.P, N: point.N, uv: point.uv }, time: point.time });
    const body = JSON.stringify(request);
    const result = await (await api('/api/value', body)).json();
    const shown = result.value.map((v) => Number(v.toPrecision(6)));
    $('probe').textContent = result.components === 0 ? `${show} not reached at (${x}, ${y})`
      : `${show} = ${shown.length === 1 ? shown[0] : `(${shown.join(', ')})`} at (${x}, ${y})`;
  } catch (e) {
    $('probe').textContent = e.message.split('\n')[0];
  }
  probing = false;
  if (probeAgain) { const [px, py] = probeAgain; probeAgain = null; probeAt(px, py); }
}
$('preview').addEventListener('mousemove', (e) => {
  const canvas = $('preview'), r = canvas.getBoundingClientRect();
  const x = Math.floor((e.clientX - r.left) * canvas.width / r.width);
  const y = Math.floor((r.bottom - e.clientY) * canvas.height / r.height);
  if (x >= 0 && y >= 0 && x < canvas.width && y < canvas.height) probeAt(x, y);
});
$('render').addEventListener('click', async () => {
  say('rendering on the CPU...');
  try {
    const blob = await (await api('/api/render', cpuRequest({ object: $('shape').value, width: 384, height: 384 }))).blob();
    $('cpu').src = URL.createObjectURL(blob);
    say('rendered');
  } catch (e) {
    say(`render failed: ${e.message}`, true);
  }
});
$('bake').addEventListener('click', async () => {
  say('baking...');
  try {
    const blob = await (await api('/api/bake', cpuRequest({ width: 512, height: 512 }))).blob();
    const link = document.createElement('a');
    link.href = URL.createObjectURL(blob);
    link.download = (current.split('/').pop() || 'texture.ptl').replace(/\.ptl$/, '') + '.png';
    link.click();
    say('baked');
  } catch (e) {
    say(`bake failed: ${e.message}`, true);
  }
});
$('save').addEventListener('click', async () => {
  const path = current || prompt('Save as (a .ptl path under the served directory):', 'texture.ptl');
  if (!path) return;
  try {
    await api('/api/save', JSON.stringify({ path, source: view.state.doc.toString() }));
    current = path;
    say(`saved ${path}`);
  } catch (e) {
    say(`save failed: ${e.message}`, true);
  }
});

async function open(path) {
  const response = await fetch(`/api/texture?path=${encodeURIComponent(path)}`);
  if (!response.ok) return say(`cannot open ${path}`, true);
  current = path;
  values = {};
  uniformKey = '';
  const source = await response.text();
  view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: source } });
  bindNamedImages(source, path);
}

$('textures').addEventListener('change', () => {
  const path = $('textures').value;
  if (path) open(path);
  else { current = ''; view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: NEW_TEXTURE } }); }
});

(async () => {
  try {
    const list = await (await fetch('/api/textures')).json();
    for (const t of list) $('textures').append(new Option(t.path, t.path));
    images = (await (await fetch('/api/images')).json()).map((i) => i.path);
  } catch { /* the lists stay empty */ }
  const wanted = new URLSearchParams(location.search).get('texture');
  if (wanted) { $('textures').value = wanted; await open(wanted); } else compileNow();
})();

// For the browser tests and the curious: the editor's parts.
window.proctexEditor = { view, preview, bindImage, probeAt, get values() { return values; }, get bindings() { return bindings; } };
