// Renders shaders as their own tools run them (harness_page.mjs renderPasted), all in one browser:
//   node web/tools/run_pasted.mjs JOBS.json OUT_DIR
// JOBS.json: [{"name", "source", "tool": "glslcanvas"|"shadertoy", "width", "height", "time",
// "mouse": [x, y], "textures": [{"name", "file", "wrap"}]}] (the image files are read here). Writes OUT_DIR/NAME.f32: width*height RGBA float32, rows from the top; a
// shader the browser refuses writes NAME.error with the driver's log.
import fs from 'node:fs';
import path from 'node:path';
import { launch } from './chromium.mjs';
import { harnessPage } from './harness_page.mjs';

const [jobsFile, outDir] = process.argv.slice(2);
if (!jobsFile || !outDir) throw new Error('usage: run_pasted.mjs JOBS.json OUT_DIR');
const jobs = JSON.parse(fs.readFileSync(jobsFile, 'utf8'));
const browser = await launch();
try {
  const page = await browser.newPage();
  await page.setContent(harnessPage);
  for (const job of jobs) {
    job.textures = (job.textures || []).map((t) => ({ name: t.name, wrap: t.wrap,
      url: 'data:image/' + path.extname(t.file).slice(1).toLowerCase() + ';base64,' + fs.readFileSync(t.file).toString('base64') }));
    const result = await page.evaluate((j) => window.renderPasted(j), job);
    const target = path.join(outDir, job.name);
    if (result.error) {
      fs.writeFileSync(target + '.error', result.error);
    } else {
      fs.writeFileSync(target + '.f32.tmp', Buffer.from(Float32Array.from(result.pixels).buffer));
      fs.renameSync(target + '.f32.tmp', target + '.f32');
    }
  }
} finally {
  await browser.close();
}
