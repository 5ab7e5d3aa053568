// Browser tests of the live editor, with puppeteer-core driving Debian's Chromium:
//   a typed syntax error shows a marker on its line; fixing it updates the preview;
//   a slider changes the picture; Render returns the CPU's image; images named by a texture's
//   first line are bound, the preview of an image texture matches the CPU's bake, and the
//   sampler's image list rebinds it.
//   node web/tests/editor_test.mjs PROCTEX TEXTURE_DIR
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch } from '../tools/chromium.mjs';
import { startServer } from './start_server.mjs';

const [proctex, textures] = process.argv.slice(2);
const root = fs.mkdtempSync(path.join(os.tmpdir(), 'proctex-editor-test-'));
fs.copyFileSync(path.join(textures, 'marble.ptl'), path.join(root, 'marble.ptl'));
fs.mkdirSync(path.join(root, 'shaders'));
fs.mkdirSync(path.join(root, 'exemplars'));
for (const name of ['bark.png', 'bricks.png'])
  fs.copyFileSync(path.join(textures, '..', 'exemplars', name), path.join(root, 'exemplars', name));
// An image repeated and minified (mip levels), as the CPU and the GPU both filter it.
fs.writeFileSync(path.join(root, 'shaders', 'wrapped.ptl'), `// textures: image=../exemplars/bark.png:mirror
uniform sampler2D image;
varying vec2 uv;
void main() { gl_FragColor = vec4(texture(image, uv * 3.3 - 0.4).rgb, 1.0); }
`);
const server = await startServer(proctex, root);
const browser = await launch();
let failed = false;

async function test(name, body) {
  try {
    await body();
    console.log(`ok ${name}`);
  } catch (e) {
    failed = true;
    console.log(`FAIL ${name}: ${e.stack || e}`);
  }
}

try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 900 });
  page.on('pageerror', (e) => console.log('page error:', e.message));
  const compiles = () => page.evaluate(() => Number(document.body.dataset.compiled || 0));
  const afterCompile = async (before) => page.waitForFunction((n) => Number(document.body.dataset.compiled || 0) > n, { timeout: 20000 }, before);
  // The preview's pixels (its drawing buffer is preserved), as a short digest and a sample.
  const pixels = () => page.evaluate(() => {
    const gl = window.proctexEditor.preview.gl;
    const data = new Uint8Array(64 * 64 * 4);
    gl.readPixels(160, 160, 64, 64, gl.RGBA, gl.UNSIGNED_BYTE, data);
    return Array.from(data);
  });
  const difference = (a, b) => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;
  const lineOf = (text) => page.evaluate((t) => {
    const doc = window.proctexEditor.view.state.doc;
    for (let i = 1; i <= doc.lines; ++i) if (doc.line(i).text.includes(t)) return i;
    return 0;
  }, text);
  // Puts the cursor at the end of the first line containing `text`, in the editor itself.
  const cursorAfter = (text) => page.evaluate((t) => {
    const view = window.proctexEditor.view, doc = view.state.doc;
    for (let i = 1; i <= doc.lines; ++i) {
      const line = doc.line(i), at = line.text.indexOf(t);
      if (at >= 0) { view.focus(); view.dispatch({ selection: { anchor: line.from + at + t.length } }); return; }
    }
    throw new Error(`no line with ${t}`);
  }, text);

  await page.goto(`${server.url}/?texture=marble.ptl`);
  await page.waitForFunction(() => Number(document.body.dataset.compiled || 0) >= 1, { timeout: 20000 });
  await page.waitForSelector('#status:not(.error)');
  const initial = await pixels();

  await test('a typed syntax error shows a marker on its line', async () => {
    const line = await lineOf('float m = sin(');
    await cursorAfter('float m = sin(');
    const n = await compiles();
    await page.keyboard.type(' @');
    await afterCompile(n);
    await page.waitForSelector('.cm-lintRange-error', { timeout: 10000 });
    const marked = await page.evaluate(() => {
      const mark = document.querySelector('.cm-lintRange-error');
      const view = window.proctexEditor.view;
      return view.state.doc.lineAt(view.posAtDOM(mark)).number;
    });
    assert.equal(marked, line, `the marker is on line ${marked}, the error on line ${line}`);
    assert.match(await page.$eval('#status', (e) => e.textContent), /error/);
  });

  await test('fixing it updates the preview', async () => {
    let n = await compiles();
    await page.keyboard.press('Backspace');
    await page.keyboard.press('Backspace');
    await afterCompile(n);
    assert.equal(await page.$('.cm-lintRange-error'), null, 'the marker is gone');
    await cursorAfter('Amplitude * t');
    n = await compiles();
    await page.keyboard.type(' * 3.0');
    await afterCompile(n);
    await page.waitForSelector('#status:not(.error)');
    const after = await pixels();
    assert.ok(difference(initial, after) > 2, `the preview changed by ${difference(initial, after)} per channel`);
  });

  await test('a slider changes the picture', async () => {
    const before = await pixels();
    await page.$eval('input[type=range][data-uniform="Frequency"]', (s) => {
      s.value = String(Number(s.max) * 0.9);
      s.dispatchEvent(new Event('input', { bubbles: true }));
    });
    const after = await pixels();
    assert.ok(difference(before, after) > 2, `the picture changed by ${difference(before, after)} per channel`);
  });

  await test('Render returns the CPU image', async () => {
    await page.click('#render');
    await page.waitForFunction(() => document.getElementById('cpu').naturalWidth > 0, { timeout: 60000 });
    const size = await page.$eval('#cpu', (img) => [img.naturalWidth, img.naturalHeight]);
    assert.deepEqual(size, [384, 384]);
    // The marble on a sphere: many distinct colours, not a blank frame.
    const colours = await page.$eval('#cpu', (img) => {
      const c = document.createElement('canvas');
      c.width = img.naturalWidth; c.height = img.naturalHeight;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data, seen = new Set();
      for (let i = 0; i < d.length; i += 4) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      return seen.size;
    });
    assert.ok(colours > 100, `the render has only ${colours} colours`);
    assert.match(await page.$eval('#status', (e) => e.textContent), /rendered/);
  });

  await test('showing a variable previews it, and hovering gives its exact value from the CPU', async () => {
    await page.goto(`${server.url}/?texture=marble.ptl`);
    await page.waitForFunction(() => Number(document.body.dataset.compiled || 0) >= 1, { timeout: 20000 });
    const n = await compiles();
    await page.$eval('#show', (e) => { e.value = 't'; e.dispatchEvent(new Event('change')); });
    await afterCompile(n);
    assert.match(await page.$eval('#status', (e) => e.textContent), /showing t/);
    const grey = await pixels();
    for (let i = 0; i < grey.length; i += 4) assert.ok(grey[i] === grey[i + 1] && grey[i] === grey[i + 2], 'a scalar is grey');
    await page.evaluate(() => window.proctexEditor.probeAt(100, 200));
    await page.waitForFunction(() => /^t = /.test(document.getElementById('probe').textContent), { timeout: 20000 });
    const text = await page.$eval('#probe', (e) => e.textContent);
    const match = /^t = ([-\d.e]+) at \(100, 200\)$/.exec(text);
    assert.ok(match, `the readout says '${text}'`);
    const gpu = await page.evaluate(() => {
      const gl = window.proctexEditor.preview.gl, data = new Uint8Array(4);
      window.proctexEditor.preview.draw();
      gl.readPixels(100, 200, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, data);
      return data[0] / 255;
    });
    const cpu = Number(match[1]);
    console.log(`  t at (100, 200): CPU ${cpu}, GPU ${gpu.toFixed(4)}`);
    assert.ok(Math.abs(cpu - gpu) <= 2 / 255, `the CPU's t ${cpu} and the preview's ${gpu} differ`);
    // On the sphere and the torus: the value at the surface point under the cursor. The preview
    // shades the tessellated solid, so its point is a little inside the true one.
    for (const shape of ['sphere', 'torus']) {
      await page.$eval('#shape', (e, s) => { e.value = s; e.dispatchEvent(new Event('change')); }, shape);
      const { w, h } = await page.evaluate(() => ({ w: window.proctexEditor.preview.canvas.width, h: window.proctexEditor.preview.canvas.height }));
      const spots = shape === 'sphere' ? [[w / 2, h / 2], [w / 2 + w / 8, h / 2 - h / 10]] : [[w / 2 + w / 3, h / 2], [w / 2, h / 2 - h / 4]];
      for (const [x, y] of spots.map(([a, b]) => [Math.round(a), Math.round(b)])) {
        await page.$eval('#probe', (e) => { e.textContent = ''; });
        await page.evaluate(([px, py]) => window.proctexEditor.probeAt(px, py), [x, y]);
        await page.waitForFunction(() => /^t = /.test(document.getElementById('probe').textContent), { timeout: 20000 });
        const said = await page.$eval('#probe', (e) => e.textContent);
        const value = Number(/^t = ([-\d.e]+) at/.exec(said)[1]);
        const seen = await page.evaluate(([px, py]) => {
          const gl = window.proctexEditor.preview.gl, data = new Uint8Array(4);
          window.proctexEditor.preview.draw();
          gl.readPixels(px, py, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, data);
          return data[0] / 255;
        }, [x, y]);
        console.log(`  t on the ${shape} at (${x}, ${y}): CPU ${value}, GPU ${seen.toFixed(4)}`);
        assert.ok(Math.abs(value - seen) <= 6 / 255, `on the ${shape}, the CPU's t ${value} and the preview's ${seen} differ`);
      }
      await page.evaluate(() => window.proctexEditor.probeAt(0, 0));
      assert.match(await page.$eval('#probe', (e) => e.textContent), new RegExp(`is off the ${shape}`));
    }
    await page.$eval('#shape', (e) => { e.value = 'plane'; e.dispatchEvent(new Event('change')); });
    await page.$eval('#show', (e) => { e.value = ''; e.dispatchEvent(new Event('change')); });
  });

  await test('a texture binds the images its first line names, and the preview matches the bake', async () => {
    await page.goto(`${server.url}/?texture=shaders/wrapped.ptl`);
    await page.waitForFunction(() => Number(document.body.dataset.images || 0) >= 1 && Number(document.body.dataset.compiled || 0) >= 1,
                               { timeout: 20000 });
    await page.waitForSelector('select[data-sampler="image"]');
    assert.equal(await page.$eval('select[data-sampler="image"]', (s) => s.value), 'exemplars/bark.png');
    assert.equal(await page.$eval('select[data-wrap="image"]', (s) => s.value), 'mirror');
    const [gpu, cpu] = await page.evaluate(async () => {
      const { preview, view, bindings } = window.proctexEditor;
      preview.draw();
      const gl = preview.gl, w = preview.canvas.width, h = preview.canvas.height;
      const data = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);
      const rows = [];  // top row first, as the bake's PNG
      for (let y = h - 1; y >= 0; --y) rows.push(...data.subarray(y * w * 4, (y + 1) * w * 4));
      const response = await fetch('/api/bake', { method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ source: view.state.doc.toString(), textures: bindings, width: w, height: h }) });
      if (!response.ok) throw new Error(`bake: ${(await response.json()).error}`);
      const image = await createImageBitmap(await response.blob(), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
      const c = new OffscreenCanvas(w, h), g = c.getContext('2d');
      g.drawImage(image, 0, 0);
      return [rows, Array.from(g.getImageData(0, 0, w, h).data)];
    });
    let close = 0;
    for (let i = 0; i < gpu.length; i += 4)
      if ([0, 1, 2].every((k) => Math.abs(gpu[i + k] - cpu[i + k]) <= 8)) close += 1;
    const share = close / (gpu.length / 4);
    console.log(`  preview against bake: ${(100 * share).toFixed(1)}% of pixels within 8/255`);
    assert.ok(share >= 0.95, `only ${(100 * share).toFixed(1)}% of the preview's pixels are within 8/255 of the bake`);
  });

  await test('the image list rebinds a sampler, and Render uses it', async () => {
    const before = await pixels();
    const n = await page.evaluate(() => Number(document.body.dataset.images || 0));
    await page.select('select[data-sampler="image"]', 'exemplars/bricks.png');
    await page.waitForFunction((k) => Number(document.body.dataset.images || 0) > k, { timeout: 20000 }, n);
    const after = await pixels();
    assert.ok(difference(before, after) > 2, `the picture changed by ${difference(before, after)} per channel`);
    await page.click('#render');
    await page.waitForFunction(() => /rendered|failed/.test(document.getElementById('status').textContent), { timeout: 60000 });
    assert.match(await page.$eval('#status', (e) => e.textContent), /rendered/);
    await page.select('select[data-sampler="image"]', '');
    await page.click('#render');
    await page.waitForFunction(() => /failed/.test(document.getElementById('status').textContent), { timeout: 60000 });
    assert.match(await page.$eval('#status', (e) => e.textContent), /sampler2D 'image' \(line 2\) has no image/);
  });
} finally {
  await browser.close();
  await server.stop();
  fs.rmSync(root, { recursive: true, force: true });
}
process.exitCode = failed ? 1 : 0;
