// Evaluates fragment shaders at points in headless Chromium, many jobs in one browser:
//   node web/tools/run_points.mjs JOBS.json RESULTS.json
// JOBS.json: [{"frag": GLSL ES 3.00 from proctex glsl, "points": [[x, y, z], ...],
// "uniforms": {NAME: [values]}, "time": T}]; RESULTS.json: one {"colors": [r, g, b, a, ...]}
// (NaN and infinities as strings) or {"error": the compile log} per job.
import fs from 'node:fs';
import { launch } from './chromium.mjs';
import { harnessPage } from './harness_page.mjs';

const [jobsPath, resultsPath] = process.argv.slice(2);
const jobs = JSON.parse(fs.readFileSync(jobsPath, 'utf8'));
const browser = await launch();
try {
  const page = await browser.newPage();
  await page.setContent(harnessPage);
  const results = [];
  for (const job of jobs) results.push(await page.evaluate((j) => window.runJob(j), job));
  fs.writeFileSync(resultsPath + '.tmp', JSON.stringify(results));
  fs.renameSync(resultsPath + '.tmp', resultsPath);
} finally {
  await browser.close();
}
