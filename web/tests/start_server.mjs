// Starts `proctex serve --port 0` on a root directory for a test and resolves with its URL once
// it prints it; stop() ends it.
import { spawn } from 'node:child_process';

export function startServer(proctex, root, extra = []) {
  return new Promise((resolve, reject) => {
    const child = spawn(proctex, ['serve', '--port', '0', '--root', root, ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '', err = '';
    const timer = setTimeout(() => { child.kill(); reject(new Error(`proctex serve did not start: ${err}`)); }, 20000);
    child.stderr.on('data', (d) => { err += d; });
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) {
        clearTimeout(timer);
        resolve({ url: `http://127.0.0.1:${m[1]}`, child, stop: () => new Promise((done) => { child.on('exit', done); child.kill('SIGTERM'); }) });
      }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`proctex serve exited (${code}): ${err}`)); });
  });
}
