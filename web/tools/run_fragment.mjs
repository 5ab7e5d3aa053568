// Renders a `proctex glsl --target webgl2` fragment shader as `proctex bake` shades the plane:
//   node web/tools/run_fragment.mjs --frag F.frag --size WxH [--region x0,y0,x1,y1]
//        [--time T] [--uniforms '{"name": [values]}'] [--textures '[{"name", "file", "wrap"}]']
//        --out OUT.f32
// OUT.f32 holds W*H RGBA float32 values, rows from the top (image order), little-endian. The
// vertex shader supplies the varyings of glsl/emitter.h: pixel (i, j) has uv = ((i + 0.5) / W,
// 1 - (j + 0.5) / H) and P = (x0 + u (x1 - x0), y0 + v (y1 - y0), 0), N = (0, 0, 1), Pref = P,
// I = (0, 0, -1), C = 0, Cd = 1. The frame is drawn into an RGBA32F target, so values are not
// clamped or quantised. Exit status 1 with the compile log when the shader does not compile.
import fs from 'node:fs';
import { launch } from './chromium.mjs';
import { harnessPage } from './harness_page.mjs';

function parseArgs(argv) {
  const args = { region: '0,0,1,1', time: '0', uniforms: '{}', textures: '[]' };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '');
    if (!['frag', 'size', 'region', 'time', 'uniforms', 'textures', 'out'].includes(key) || i + 1 >= argv.length)
      throw new Error(`unknown or incomplete option ${argv[i]}`);
    args[key] = argv[i + 1];
  }
  if (!args.frag || !args.size || !args.out) throw new Error('--frag, --size and --out are required');
  const [w, h] = args.size.split('x').map(Number);
  if (!(w > 0 && h > 0)) throw new Error(`--size ${args.size}: expected WxH`);
  return { frag: fs.readFileSync(args.frag, 'utf8'), width: w, height: h,
           region: args.region.split(',').map(Number), time: Number(args.time),
           uniforms: JSON.parse(args.uniforms), out: args.out,
           // Image files as data URLs, which the page decodes (harness_page.mjs bindTextures).
           textures: JSON.parse(args.textures).map((t) => ({ name: t.name, wrap: t.wrap || 'repeat',
             url: 'data:image/' + t.file.split('.').pop().toLowerCase() + ';base64,' + fs.readFileSync(t.file).toString('base64') })) };
}

const args = parseArgs(process.argv.slice(2));
const browser = await launch();
try {
  const page = await browser.newPage();
  await page.setContent(harnessPage);
  const result = await page.evaluate((a) => window.renderFragment(a), {
    frag: args.frag, width: args.width, height: args.height, region: args.region,
    time: args.time, uniforms: args.uniforms, textures: args.textures });
  if (result.error) {
    process.stderr.write(result.error + '\n');
    process.exitCode = 1;
  } else {
    const floats = Float32Array.from(result.pixels);
    fs.writeFileSync(args.out + '.tmp', Buffer.from(floats.buffer));
    fs.renameSync(args.out + '.tmp', args.out);
  }
} finally {
  await browser.close();
}
