#!/usr/bin/python3
"""The PTL conformance suite (tests/lang) on the GPU: every program that evaluates at points
is turned into GLSL (`proctex glsl --json`), run in headless Chromium at its `// at:` points, and
held to its `// expect:` values (a loop over its budget: the budget colour, magenta), with at least GPU_TOLERANCE of slack for a GPU's
transcendental functions. Programs that must not compile, that expect a run-time error, or that
bake are left to the CPU suite; a program the emitter refuses must be refused with a clear
error (exit 1 and a message), never a crash, and is listed.

  glsl_conformance_test.py PROCTEX CONFORMANCE_DIR
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
RUN_POINTS = os.path.join(os.path.dirname(os.path.dirname(HERE)), "web", "tools", "run_points.mjs")
GPU_TOLERANCE = (2e-4, 2e-4)  # absolute, relative: GLSL ES leaves sin, exp, pow to the GPU
# What cannot run on a GPU, refused with these words; any other refusal fails.
EXPECTED_REFUSALS = {
    "inputs/field.ptl": "surface field",
    "inputs/field_in_control_flow.ptl": "surface field",
    "inputs/field_missing.ptl": "surface field",
    "inputs/field_vector.ptl": "surface field",
    "uniforms/noise_seed_uniform.ptl": "noise seed that is not a constant",
}


def numbers(text):
    return [float(w) for w in text.split()]


def parse(path):
    points, expects, sets, tolerance, time, budget, skip = [], [], [], (1e-5, 1e-5), 0.0, None, False
    over_budget = False
    for line in open(path, encoding="utf-8"):
        m = re.match(r"\s*//\s*([a-z -]+):\s*(.*)", line)
        if not m:
            continue
        key, value = m.group(1).strip(), m.group(2).strip()
        if key == "at":
            points.append(numbers(value))
        elif key == "expect":
            expects.append(numbers(value))
        elif key == "tolerance":
            t = numbers(value)
            tolerance = (t[0], t[1] if len(t) > 1 else t[0])
        elif key == "set":
            sets.append(value)
        elif key == "time":
            time = float(value)
        elif key == "max-iterations":
            budget = value
        elif key == "expect runtime error" and "loop ran more than" in value:
            over_budget = True  # the GPU cannot fail: the pixel shows magenta (glsl/emitter.h)
        elif key in ("expect error", "expect runtime error", "bake", "expect pixel", "expect every pixel"):
            skip = True
    if not points:
        points = [[0.0, 0.0, 0.0]]
    if over_budget:
        expects = [[1.0, 0.0, 1.0, 1.0] for _ in points]
    over = dict(over_budget=over_budget)
    return dict(points=points, expects=expects, sets=sets, tolerance=tolerance, time=time, budget=budget, **over,
                skip=skip or not expects or len(expects) != len(points))


def uniform_values(meta, sets):
    values = {u["name"]: u["default"] for u in meta["uniforms"]}
    for s in sets:
        name, value = s.split("=", 1)
        v = [float(x) for x in value.split(",")]
        values[name] = v if len(v) > 1 else v[0]
    return {k: [float(x) for x in (v if isinstance(v, list) else [v])] for k, v in values.items()}


def close(got, want, tolerance):
    if isinstance(got, str) or math.isnan(want) or math.isinf(want):
        g = float(got)
        return (math.isnan(g) and math.isnan(want)) or g == want
    a = max(tolerance[0], GPU_TOLERANCE[0])
    r = max(tolerance[1], GPU_TOLERANCE[1])
    return abs(got - want) <= a + r * abs(want)


# Values the CPU refuses at run time (noise.cpp's validate) show the error colour on the GPU;
# valid ones the CPU's value. (source, uniforms, want: None for the CPU's value via bake --points)
FBM = "uniform float Octaves = 6.0;\nuniform float Lacunarity = 1.92;\nvarying vec3 P;\n" \
      "void main() { gl_FragColor = vec4(fbm(P * 4.0, Octaves, Lacunarity, 0.5), 0.0, 0.0, 1.0); }\n"
RUNTIME_CASES = [
    ("octaves 6", FBM, {"Octaves": [6.0]}, None),
    ("octaves 40 (the CPU: must be in (0, 32])", FBM, {"Octaves": [40.0]}, [1.0, 0.0, 1.0, 1.0]),
    ("octaves 0", FBM, {"Octaves": [0.0]}, [1.0, 0.0, 1.0, 1.0]),
    ("lacunarity -1 (the CPU: must be a positive number)", FBM, {"Lacunarity": [-1.0]}, [1.0, 0.0, 1.0, 1.0]),
]


def runtime_jobs(proctex, tmp):
    """Jobs and expectations for RUNTIME_CASES."""
    jobs, wants = [], []
    for name, source, uniforms, want in RUNTIME_CASES:
        path = os.path.join(tmp, "case.ptl")
        with open(path, "w") as f:
            f.write(source)
        meta = json.loads(subprocess.run([proctex, "glsl", path, "--json"], check=True, capture_output=True,
                                         text=True).stdout)
        point = [0.3, 0.7, 0.1]
        if want is None:
            sets = [a for k, v in uniforms.items() for a in ("--set", f"{k}={v[0]}")]
            cpu = subprocess.run([proctex, "bake", path, "--points", "-", *sets], input=" ".join(map(str, point)),
                                 check=True, capture_output=True, text=True).stdout
            want = [float(x) for x in cpu.split()]
        jobs.append({"frag": meta["glsl"], "points": [point], "uniforms": {**uniform_values(meta, []), **uniforms},
                     "time": 0})
        wants.append((name, want))
    return jobs, wants


def main():
    proctex, root = sys.argv[1:3]
    files = sorted(os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs if f.endswith(".ptl"))
    jobs, cases, refused, failures = [], [], [], []
    for path in files:
        case = parse(path)
        if case["skip"]:
            continue
        command = [proctex, "glsl", path, "--json"] + (["--max-iterations", case["budget"]] if case["budget"] else [])
        run = subprocess.run(command, capture_output=True, text=True)
        name = os.path.relpath(path, root)
        if run.returncode == 1 and run.stdout:
            meta = json.loads(run.stdout)
            errors = [d["message"] for d in meta["diagnostics"] if d["severity"] == "error"]
            message = errors[0] if errors else run.stderr.strip()
            refused.append(f"{name}: {message}")
            if EXPECTED_REFUSALS.get(name, "\0") not in message:
                failures.append(f"{name}: refused unexpectedly: {message}")
            continue
        if run.returncode != 0:
            failures.append(f"{name}: proctex glsl failed with status {run.returncode}: {run.stderr}")
            continue
        meta = json.loads(run.stdout)
        jobs.append({"frag": meta["glsl"], "points": case["points"], "uniforms": uniform_values(meta, case["sets"]),
                     "time": case["time"]})
        cases.append((name, case))
    with tempfile.TemporaryDirectory() as tmp:
        extra_jobs, extra_wants = runtime_jobs(proctex, tmp)
        jobs += extra_jobs
        jobs_path, results_path = os.path.join(tmp, "jobs.json"), os.path.join(tmp, "results.json")
        with open(jobs_path, "w") as f:
            json.dump(jobs, f)
        subprocess.run(["node", RUN_POINTS, jobs_path, results_path], check=True)
        results = json.load(open(results_path))
    for (name, want), result in zip(extra_wants, results[len(cases):]):
        got = result.get("colors", result)
        ok = "colors" in result and all(close(g, w, (1e-5, 1e-5)) for g, w in zip(got, want))
        print(("ok " if ok else "FAIL ") + f"run-time values, {name}: got {got}, want {want}")
        if not ok:
            failures.append(f"run-time values, {name}")
    passed = 0
    for (name, case), result in zip(cases, results):
        if "error" in result:
            failures.append(f"{name}: the GPU did not compile the shader: {result['error']}")
            continue
        colors = result["colors"]
        bad = []
        if case["over_budget"]:
            # The CPU fails the whole batch when one point's loop does not end; a GPU pixel can
            # only fail itself, so points whose loops end keep their values.
            magenta = [colors[4 * i:4 * i + 4] == [1, 0, 1, 1] for i in range(len(case["points"]))]
            if not any(magenta):
                failures.append(f"{name}: no point shows the budget colour: {colors}")
            else:
                passed += 1
            continue
        for i, (p, want) in enumerate(zip(case["points"], case["expects"])):
            got = colors[4 * i:4 * i + 4]
            if not all(close(g, w, case["tolerance"]) for g, w in zip(got, want)):
                bad.append(f"at {p}: got {got}, want {want}")
        if bad:
            failures.append(f"{name}: " + "; ".join(bad))
        else:
            passed += 1
    print(f"{passed} of {len(cases)} programs agree on the GPU; {len(refused)} refused:")
    for r in refused:
        print("  refused", r)
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
