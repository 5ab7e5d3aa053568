#!/usr/bin/python3
"""proctex.noise from Python against the `noise` package (python3-noise) and the C++ kernel.

  noise_python.py CPP_BENCH_JSON        (bench/python/run makes the JSON with noise_bench)

The same 1024x1024 slice of 3D gradient noise three ways: proctex.noise.grid((1, 1024, 1024),
frequency=8) on one thread and on all; noise.pnoise3 called per point as people use it (the
double loop of its README, filling an array; and the bare calls, its floor), on the first rows
and scaled to the whole grid; and noise::sample_slice in C++ (BM_slice_1024). Medians of repeated runs; prints a Markdown table with the ratios.
"""
import json
import statistics
import sys
import time

import numpy as np

import noise
import proctex

SIZE = 1024
FREQUENCY = 8.0


def median_seconds(run, repeats=7):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    cpp = json.load(open(sys.argv[1]))
    cpp_seconds = {}
    for b in cpp["benchmarks"]:
        if b["name"].startswith("BM_slice_1024") and b.get("aggregate_name", "median") == "median":
            threads = int(b["name"].split("/")[1])
            cpp_seconds[threads] = b["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
    shape = (1, SIZE, SIZE)
    one = median_seconds(lambda: proctex.noise.grid(shape, frequency=FREQUENCY, threads=1))
    everyone = median_seconds(lambda: proctex.noise.grid(shape, frequency=FREQUENCY))
    # pnoise3 as the noise package's users write it (its README's pattern, copied widely): a
    # double loop filling an array, on the first rows, scaled to the whole grid.
    step = FREQUENCY / SIZE
    z = 0.5 * step
    rows = 32
    world = np.zeros((SIZE, SIZE), np.float32)

    def typical():
        for j in range(rows):
            for i in range(SIZE):
                world[j][i] = noise.pnoise3((i + 0.5) * step, (SIZE - j - 0.5) * step, z)
    pnoise = median_seconds(typical, 3) * (SIZE / rows)
    # The floor: nothing but the calls, on precomputed coordinates.
    xs = [((i + 0.5) * step, (SIZE - j - 0.5) * step) for j in range(rows) for i in range(SIZE)]

    def calls_only():
        for x, y in xs:
            noise.pnoise3(x, y, z)
    bare = median_seconds(calls_only, 3) * (SIZE / rows)
    mpts = lambda s: SIZE * SIZE / s / 1e6
    print("| 1024x1024 3D gradient noise | seconds | Mpoints/s | proctex.noise.grid is |")
    print("|---|---:|---:|---:|")
    print(f"| `noise.pnoise3` in a double loop filling an array (python3-noise) | {pnoise:.3f} | {mpts(pnoise):.2f} | {pnoise / one:.0f}x faster (1 thread) |")
    print(f"| `noise.pnoise3`, the calls alone on precomputed points | {bare:.3f} | {mpts(bare):.2f} | {bare / one:.0f}x faster (1 thread) |")
    print(f"| C++ `noise::sample_slice`, 1 thread | {cpp_seconds[1]:.4f} | {mpts(cpp_seconds[1]):.1f} | {cpp_seconds[1] / one:.2f}x its throughput |")
    print(f"| `proctex.noise.grid`, 1 thread | {one:.4f} | {mpts(one):.1f} | |")
    print(f"| C++ `noise::sample_slice`, all threads | {cpp_seconds[0]:.4f} | {mpts(cpp_seconds[0]):.1f} | {cpp_seconds[0] / everyone:.2f}x its throughput |")
    print(f"| `proctex.noise.grid`, all threads | {everyone:.4f} | {mpts(everyone):.1f} | |")


if __name__ == "__main__":
    main()
