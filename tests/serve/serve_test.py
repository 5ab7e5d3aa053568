#!/usr/bin/python3
"""`proctex serve`'s security rules and its behaviour under load, against the real server.

  serve_test.py PROCTEX TEXTURE_DIR [security|load]

security: Host and Origin checks (DNS rebinding, cross-origin posts), the body cap, paths
confined to --root (.., absolute, a symlink out), --allow-write, malformed JSON and hostile
programs answered with a 4xx, never a crash (the server must still answer afterwards).
load: 800 compile requests from 200 concurrent clients on loopback: none fails, all within a
time bound, and the server's resident memory stays bounded.
"""
import concurrent.futures
import http.client
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

FAILURES = []


def check(condition, what):
    print(("ok " if condition else "FAIL ") + what)
    if not condition:
        FAILURES.append(what)


# Under AddressSanitizer (scripts/test-asan sets ASAN_OPTIONS) freed memory waits in a
# quarantine, 256 MiB by default, which would read as growth: the server gets a small one, and
# the bound allows for the sanitizer's own redzones and shadow.
SANITIZED = "ASAN_OPTIONS" in os.environ
MEMORY_BOUND_MIB = 512 if SANITIZED else 256


def server_environment():
    env = dict(os.environ)
    if SANITIZED:
        env["ASAN_OPTIONS"] = env["ASAN_OPTIONS"] + ":quarantine_size_mb=16:thread_local_quarantine_size_kb=256"
    return env


class Server:
    def __init__(self, proctex, root, *extra):
        self.process = subprocess.Popen([proctex, "serve", "--port", "0", "--root", root, *extra],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                        env=server_environment())
        line = self.process.stdout.readline()
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        if not m:
            raise RuntimeError("proctex serve did not start: " + line + self.process.stderr.read())
        self.port = int(m.group(1))

    def request(self, method, path, body=None, headers=None, host=None):
        connection = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
        h = {"Host": host or f"127.0.0.1:{self.port}"}
        h.update(headers or {})
        connection.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
        if body is not None and isinstance(body, str):
            body = body.encode()
        for k, v in h.items():
            connection.putheader(k, v)
        if body is not None:
            connection.putheader("Content-Length", str(len(body)))
        connection.endheaders(body)
        response = connection.getresponse()
        data = response.read()
        connection.close()
        return response.status, data

    def json(self, method, path, body=None, headers=None, host=None):
        status, data = self.request(method, path, body, headers, host)
        try:
            return status, json.loads(data)
        except ValueError:
            return status, data

    def rss_kib(self):
        with open(f"/proc/{self.process.pid}/status") as f:
            return int(re.search(r"VmRSS:\s+(\d+)", f.read()).group(1))

    def alive(self):
        return self.process.poll() is None and self.request("GET", "/api/textures")[0] == 200

    def stop(self):
        self.process.terminate()
        self.process.wait(timeout=20)


def security(proctex, textures):
    work = tempfile.mkdtemp(prefix="proctex-serve-test-")
    root = os.path.join(work, "root")
    os.makedirs(os.path.join(root, "sub"))
    shutil.copy(os.path.join(textures, "marble.ptl"), root)
    with open(os.path.join(work, "secret.ptl"), "w") as f:
        f.write("// outside the root\n")
    os.symlink(os.path.join(work, "secret.ptl"), os.path.join(root, "escape.ptl"))
    shutil.copy(os.path.join(textures, "..", "exemplars", "bark.png"), os.path.join(root, "sub"))
    shutil.copy(os.path.join(textures, "..", "exemplars", "bark.png"), os.path.join(work, "outside.png"))
    os.symlink(os.path.join(work, "outside.png"), os.path.join(root, "escape.png"))
    with open(os.path.join(root, "broken.png"), "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + b"\0" * 40)
    server = Server(proctex, root)
    try:
        p = server.port
        status, body = server.json("GET", "/api/textures", host="attacker.example:%d" % p)
        check(status == 403 and "host" in body["error"], "a rebinding Host is refused")
        check(server.json("GET", "/api/textures", host=f"localhost:{p}")[0] == 200, "Host localhost:PORT is served")
        status, body = server.json("POST", "/api/compile", "void main(){}", {"Origin": "http://attacker.example"})
        check(status == 403 and "cross-origin" in body["error"], "a cross-origin POST is refused")
        status, _ = server.json("POST", "/api/compile", "void main(){}", {"Origin": f"http://127.0.0.1:{p}"})
        check(status == 200, "a POST from the page's own origin is served")
        status, _ = server.request("POST", "/api/compile", "x" * (2 << 20), {"Content-Type": "text/plain"})
        check(status == 413, f"a 2 MiB body is refused with 413 (got {status})")
        status, body = server.json("GET", "/api/textures")
        check(status == 200 and [t["path"] for t in body] == ["marble.ptl"], f"the texture list names marble.ptl alone ({body})")
        for path, what in [("../secret.ptl", "'..'"), ("/etc/passwd", "relative"), ("escape.ptl", "outside"),
                           ("sub/../../secret.ptl", "'..'")]:
            status, body = server.json("GET", "/api/texture?path=" + path)
            check(status == 400 and what in body["error"], f"GET {path} is refused ({body})")
        status, data = server.request("GET", "/api/texture?path=marble.ptl")
        check(status == 200 and b"Marble" in data, "GET marble.ptl returns its source")
        status, body = server.json("POST", "/api/save", json.dumps({"path": "new.ptl", "source": "void main(){}"}),
                                   {"Content-Type": "application/json"})
        check(status == 403 and "--allow-write" in body["error"], "saving without --allow-write is refused")
        for body, what in [("{not json", "malformed JSON"), ('{"source": 3}', "a source that is not a string"),
                           ("[]", "a JSON array")]:
            status, _ = server.json("POST", "/api/compile", body, {"Content-Type": "application/json"})
            check(status == 400, f"compile of {what} is a 400 (got {status})")
        status, body = server.json("POST", "/api/compile", "void main() { gl_FragColor = vec4(1.0) }")
        d = body["diagnostics"][0]
        check(status == 200 and body["glsl"] is None and d["line"] == 1 and d["column"] == 40 and d["severity"] == "error",
              f"a syntax error is a diagnostic at line 1, column 40 ({d})")
        hostile = "varying vec3 P;\nvoid main() { float x = 0.0; for (;;) { x += 1.0; } gl_FragColor = vec4(x); }\n"
        status, body = server.json("POST", "/api/compile", hostile)
        check(status == 200 and "ptl_over_budget" in (body["glsl"] or ""), "an endless loop compiles with the GPU's loop budget")
        status, body = server.json("POST", "/api/bake", json.dumps({"source": hostile, "width": 8, "height": 8}))
        check(status == 422 and "loop ran more than" in body["error"], f"baking an endless loop is a 422 naming the budget ({body})")
        status, body = server.json("POST", "/api/render", json.dumps({"source": "void main(){}", "width": 100000}))
        check(status == 400 and "width" in body["error"], "a huge render is refused")
        status, body = server.json("POST", "/api/render", json.dumps({"source": "void main(){}", "uniforms": {"a; rm": 1}}))
        check(status == 400, "a uniform name that is not an identifier is refused")
        status, data = server.request("POST", "/api/bake", json.dumps({"source": open(os.path.join(textures, "marble.ptl")).read(),
                                                                       "width": 32, "height": 16}))
        check(status == 200 and data[:8] == b"\x89PNG\r\n\x1a\n", "a bake returns a PNG")
        # Images: listed, served as a sampler reads them, confined to the root like textures.
        status, body = server.json("GET", "/api/images")
        check(status == 200 and [i["path"] for i in body] == ["broken.png", "sub/bark.png"],
              f"the image list names the images under the root, not a link out of it ({body})")
        status, data = server.request("GET", "/api/image?path=sub/bark.png")
        check(status == 200 and data[:8] == b"\x89PNG\r\n\x1a\n", "GET an image returns a PNG")
        for path, what in [("../outside.png", "'..'"), ("escape.png", "outside"), ("marble.ptl", "no such image")]:
            status, body = server.json("GET", "/api/image?path=" + path)
            check(status in (400, 404) and what in body["error"], f"GET image {path} is refused ({body})")
        status, body = server.json("GET", "/api/image?path=broken.png")
        check(status == 422 and body["error"].startswith("broken.png: cannot read image"), f"a broken image is a 422 naming it ({body})")
        sampled = "uniform sampler2D image;\nvarying vec2 uv;\nvoid main() { gl_FragColor = texture(image, uv); }\n"
        for binding, what in [({"path": "escape.png"}, "outside"), ({"path": "sub/bark.png", "wrap": "tile"}, "wrap"),
                              ("sub/bark.png", "expected"), ({"path": "../outside.png"}, "'..'")]:
            status, body = server.json("POST", "/api/bake", json.dumps({"source": sampled, "textures": {"image": binding}}))
            check(status == 400 and what in body["error"], f"a bake binding {binding} is refused ({body})")
        status, body = server.json("POST", "/api/bake", json.dumps({"source": sampled, "textures": {"image": {"path": "broken.png"}}}))
        check(status == 422 and "broken.png: cannot read image" in body["error"] and work not in body["error"],
              f"a bake of a broken image is a 422 naming it under the root ({body})")
        status, data = server.request("POST", "/api/bake", json.dumps({"source": sampled, "width": 16, "height": 16,
                                                                       "textures": {"image": {"path": "sub/bark.png", "wrap": "clamp"}}}))
        check(status == 200 and data[:8] == b"\x89PNG\r\n\x1a\n", "a bake with a bound image returns a PNG")
        # Debugging: a shown variable compiles into the preview's colour; its value at a pixel.
        marble = open(os.path.join(textures, "marble.ptl")).read()
        status, body = server.json("POST", "/api/compile", json.dumps({"source": marble, "show": "t"}),
                                   {"Content-Type": "application/json"})
        check(status == 200 and body["glsl"] and body["show"] == "t", f"compile showing t ({status})")
        status, body = server.json("POST", "/api/compile", json.dumps({"source": marble, "show": "nope@18"}),
                                   {"Content-Type": "application/json"})
        d = body["diagnostics"][0] if status == 200 and body["diagnostics"] else {}
        check(d.get("line") == 18 and "nope" in d.get("message", ""), f"showing an unknown name is a diagnostic at its line ({d})")
        status, body = server.json("POST", "/api/compile", json.dumps({"source": marble, "show": "t@x"}),
                                   {"Content-Type": "application/json"})
        check(status == 400 and "EXPRESSION@LINE" in body["error"], f"a malformed show is a 400 ({body})")
        status, body = server.json("POST", "/api/value", json.dumps({"source": marble, "show": "P.xy", "x": 3, "y": 5,
                                                                     "width": 8, "height": 8}))
        check(status == 200 and body["components"] == 2 and abs(body["value"][0] - 3.5 / 8) < 1e-6
              and abs(body["value"][1] - 5.5 / 8) < 1e-6, f"the value of P.xy at pixel (3, 5) of 8x8 is its centre ({body})")
        # On a solid: the point the editor found under the cursor, with its normal, uv and time.
        solid = "varying vec3 P;\nvarying vec3 N;\nvarying vec2 uv;\nvoid main() { vec3 v = P + 2.0 * N + vec3(uv, 0.0) * 10.0; gl_FragColor = vec4(v, 1.0); }\n"
        status, body = server.json("POST", "/api/value", json.dumps({
            "source": solid, "show": "v", "x": 0, "y": 0, "width": 8, "height": 8,
            "point": {"P": [0.6, 0.0, 0.8], "N": [0.6, 0.0, 0.8], "uv": [0.25, 0.5]}, "time": 1.5}))
        check(status == 200 and body["components"] == 3
              and all(abs(a - b) < 1e-5 for a, b in zip(body["value"], [0.6 * 3 + 2.5, 5.0, 0.8 * 3])),
              f"the value at a point of a solid is P + 2 N + 10 uv there ({body})")
        for bad, what in [({"source": marble, "show": "t", "x": 0, "y": 0, "width": 8, "height": 8,
                            "point": {"P": [0, 0], "N": [0, 0, 1], "uv": [0, 0]}}, "'point.P'"),
                          ({"source": marble, "show": "t", "x": 0, "y": 0, "width": 8, "height": 8,
                            "point": {"P": [0, 0, 1], "N": [0, 0, 1], "uv": [0, 0]}, "time": "soon"}, "'time'"),
                          ({"source": marble, "show": "t", "x": 9, "y": 0, "width": 8, "height": 8}, "'x'"),
                          ({"source": marble, "show": "t", "x": 0, "y": 0, "width": 100000, "height": 8}, "'width'"),
                          ({"source": marble, "x": 0, "y": 0, "width": 8, "height": 8}, "show")]:
            status, body = server.json("POST", "/api/value", json.dumps(bad))
            check(status == 400 and what in body["error"], f"a bad value request is a 400 naming {what} ({body})")
        status, body = server.json("POST", "/api/value", json.dumps({"source": hostile, "show": "x", "x": 0, "y": 0,
                                                                     "width": 8, "height": 8}))
        check(status == 422 and "loop ran more than" in body["error"], f"the value of an endless loop is a 422 ({body})")
        check(server.alive(), "the server still answers after every hostile request")
    finally:
        server.stop()
    writer = Server(proctex, root, "--allow-write")
    try:
        status, body = writer.json("POST", "/api/save", json.dumps({"path": "sub/new.ptl", "source": "void main(){}\n"}),
                                   {"Content-Type": "application/json"})
        check(status == 200 and open(os.path.join(root, "sub", "new.ptl")).read() == "void main(){}\n",
              "with --allow-write, save writes under the root")
        for path in ["../evil.ptl", "escape.ptl", "sub/x.txt", "nodir/x.ptl"]:
            status, body = writer.json("POST", "/api/save", json.dumps({"path": path, "source": "x"}),
                                       {"Content-Type": "application/json"})
            check(status == 400, f"save to {path} is refused ({body})")
        check(open(os.path.join(work, "secret.ptl")).read() == "// outside the root\n", "the file outside the root is untouched")
    finally:
        writer.stop()
        shutil.rmtree(work)


def load(proctex, textures):
    server = Server(proctex, textures)
    try:
        sources = [open(os.path.join(textures, f)).read() for f in sorted(os.listdir(textures)) if f.endswith(".ptl")]
        server.request("POST", "/api/compile", sources[0])
        before = server.rss_kib()
        start = time.monotonic()

        def one(i):
            status, data = server.request("POST", "/api/compile", sources[i % len(sources)], {"Content-Type": "text/plain"})
            return status, len(data)

        with concurrent.futures.ThreadPoolExecutor(max_workers=200) as pool:
            results = list(pool.map(one, range(800)))
        elapsed = time.monotonic() - start
        after = server.rss_kib()
        failed = [r for r in results if r[0] != 200 or r[1] == 0]
        print(f"800 compiles, 200 at a time: {elapsed:.1f} s, resident memory {before // 1024} -> {after // 1024} MiB")
        check(not failed, f"no request failed ({len(failed)} did)")
        check(elapsed < 120, f"they finished within 120 s ({elapsed:.1f} s)")
        check(after - before < MEMORY_BOUND_MIB * 1024,
              f"memory grew by {(after - before) // 1024} MiB (bound {MEMORY_BOUND_MIB} MiB)")
        check(server.alive(), "the server answers after the load")
    finally:
        server.stop()


def main():
    proctex, textures = sys.argv[1:3]
    modes = sys.argv[3:] or ["security", "load"]
    if "security" in modes:
        security(proctex, textures)
    if "load" in modes:
        load(proctex, textures)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
