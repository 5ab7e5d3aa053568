"""The SciPy baseline for reaction-diffusion on a mesh's cells (run with Debian's /usr/bin/python3,
python3-numpy and python3-scipy, one thread): a straightforward version of the same Turing and
Gray-Scott steps as proctex's cell solver (rd/cell_solver.h, the reactions of
rd/detail/kernels_isa.inc), on the cell graph that `surface_bench --export DIR` writes: its
Turk weights as a scipy.sparse CSR Laplacian L = W - diag(W 1) in float32, and explicit Euler
    turing:      a += dt (s (alpha - a b) + Da L a),  b = max(0, b + dt (s (a b - b - beta) + Db L b))
    gray-scott:  u += dt (Du L u - u v^2 + F (1 - u)), v += dt (Dv L v + u v^2 - (F + k) v)
with the sub-step dt of proctex's plan, from proctex's start (and Turing's per-cell beta).

First it checks that it computes the same thing: `check_steps` steps from the start against the
state proctex reached (max abs difference, beside the state's range and the largest change
from the start, which the difference must be far below). Then it
times `steps` steps, best of 3. Prints JSON: per model, Mcell-updates/s (cells x sub-steps per
second) and the check.

Usage: rd_surface_scipy.py DIR [steps]"""
import json
import os
import sys

# One thread, whatever BLAS or OpenMP NumPy and SciPy were built with (before importing them).
for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import time  # noqa: E402

import numpy as np  # noqa: E402
import scipy  # noqa: E402
import scipy.sparse as sp  # noqa: E402


def laplacian(offsets, neighbours, weights):
    n = len(offsets) - 1
    w = sp.csr_matrix((weights, neighbours, offsets), shape=(n, n), dtype=np.float32)
    degree = np.asarray(w.sum(axis=1), dtype=np.float32).ravel()
    return (w - sp.diags(degree, format="csr", dtype=np.float32)).tocsr().astype(np.float32)


def turing_steps(L, state, beta, p, dt, count):
    a, b = state
    s, alpha, da, db = (np.float32(p[k]) for k in ("s", "alpha", "Da", "Db"))
    for _ in range(count):
        ab = a * b
        a, b = (a + dt * (s * (alpha - ab) + da * (L @ a)),
                np.maximum(b + dt * (s * (ab - b - beta) + db * (L @ b)), np.float32(0)))
    return a, b


def gray_scott_steps(L, state, beta, p, dt, count):
    u, v = state
    f, k, du, dv = (np.float32(p[x]) for x in ("F", "k", "Du", "Dv"))
    one = np.float32(1)
    for _ in range(count):
        uvv = u * v * v
        u, v = (u + dt * (du * (L @ u) - uvv + f * (one - u)),
                v + dt * (dv * (L @ v) + uvv - (f + k) * v))
    return u, v


STEPS = {"turing": turing_steps, "gray-scott": gray_scott_steps}


def main():
    directory = sys.argv[1]
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    meta = json.load(open(os.path.join(directory, "meta.json")))
    n = meta["cells"]
    offsets = np.fromfile(os.path.join(directory, "offsets.u32"), np.uint32).astype(np.int32)
    neighbours = np.fromfile(os.path.join(directory, "neighbours.u32"), np.uint32).astype(np.int32)
    out = {"scipy": scipy.__version__, "numpy": np.__version__, "cells": n}
    for name, m in meta["models"].items():
        def load(what, name=name):
            return np.fromfile(os.path.join(directory, f"{name}.{what}.f32"), np.float32)
        L = laplacian(offsets, neighbours, load("weights"))
        species = m["species"]
        initial = list(load("initial").reshape(species, n))
        beta = load("cell").reshape(m["cell_planes"], n)[0] if m["cell_planes"] else None
        expected = load("after").reshape(species, n)
        dt = np.float32(m["dt"])
        substeps = m["substeps"]
        step = STEPS[name]

        got = np.array(step(L, [c.copy() for c in initial], beta, m["params"], dt,
                            meta["check_steps"] * substeps))
        difference = float(np.max(np.abs(got - expected)))
        scale = float(np.max(expected) - np.min(expected))
        moved = float(np.max(np.abs(expected - np.array(initial))))

        best = 0.0
        for _ in range(3):
            state = [c.copy() for c in initial]
            start = time.perf_counter()
            step(L, state, beta, m["params"], dt, steps * substeps)
            best = max(best, n * steps * substeps / (time.perf_counter() - start) / 1e6)
        out[name] = {"mcells": best, "steps": steps, "substeps": substeps,
                     "check_steps": meta["check_steps"], "max_abs_difference": difference,
                     "range": scale, "largest_change": moved, "max_abs_value": float(np.max(np.abs(expected)))}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
