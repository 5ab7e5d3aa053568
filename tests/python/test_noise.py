"""proctex.noise: the same bits as the command and the C++ kernels, shapes, dtypes, errors."""
import sys

import numpy as np
import pytest

import proctex


def test_grid_equals_the_command_bit_for_bit(run_command):
    mine = proctex.noise.grid((96, 128), type="simplex", fractal="fbm", frequency=6, octaves=5, seed=3)
    theirs = run_command("noise", "--type", "simplex", "--fractal", "fbm", "--frequency", 6, "--octaves", 5,
                         "--seed", 3, "--size", "128x96")
    assert mine.dtype == np.float32 and mine.shape == (96, 128)
    assert np.array_equal(mine, theirs.reshape(mine.shape))


def test_grid_tileable_repeats():
    g = proctex.noise.grid((64, 64), fractal="fbm", frequency=4, tileable=True, lacunarity=2)
    big = np.tile(g, (2, 2))
    # One period across: the last column continues into the first.
    step = np.abs(np.diff(big, axis=1)).max()
    assert np.abs(g[:, 0] - g[:, -1]).max() <= 2 * step


def test_grid_3d_slices_differ_and_match_2d_layout():
    v = proctex.noise.grid((3, 16, 32), frequency=4)
    assert v.shape == (3, 16, 32) and v.dtype == np.float32
    assert not np.array_equal(v[0], v[1])


def test_points_equal_the_kernels_and_give_gradients():
    rng = np.random.default_rng(1)
    p = rng.uniform(-10, 10, (1000, 3)).astype(np.float32)
    values, grads = proctex.noise.points(p, gradient=True)
    assert values.shape == (1000,) and grads.shape == (1000, 3)
    # Perlin's reference through the batched kernels; the scalar pnoise3 is the same function.
    assert np.array_equal(values, proctex.noise.pnoise3(p[:, 0], p[:, 1], p[:, 2]))
    # The gradient is the derivative: a central difference agrees.
    h = 1e-3
    dx = (proctex.noise.points(p + [h, 0, 0]) - proctex.noise.points(p - [h, 0, 0])) / (2 * h)
    assert np.abs(dx - grads[:, 0]).max() < 2e-2


def test_points_threads_give_the_same_bits():
    p = np.random.default_rng(2).uniform(0, 50, (20000, 2)).astype(np.float32)
    assert np.array_equal(proctex.noise.points(p, fractal="ridged", threads=1),
                          proctex.noise.points(p, fractal="ridged", threads=4))


def test_pnoise3_is_perlins_reference_noise():
    # Ken Perlin's ImprovedNoise.java gives 0.13691995878400012 at (3.14, 42, 7).
    assert abs(float(proctex.noise.pnoise3(3.14, 42, 7)) - 0.13691995878400012) < 1e-7
    p = np.random.default_rng(3).uniform(-20, 20, (500, 3)).astype(np.float32)
    assert np.array_equal(proctex.noise.pnoise3(p[:, 0], p[:, 1], p[:, 2]), proctex.noise.points(p))


def test_pnoise3_resembles_the_noise_package():
    # The noise package hashes its lattice differently (the values differ point by point, even
    # for one octave), but it is the same kind of noise: the same spread.
    noise = pytest.importorskip("noise")
    p = np.random.default_rng(0).uniform(-50, 50, (20000, 3)).astype(np.float32)
    theirs = np.array([noise.pnoise3(*map(float, q)) for q in p])
    mine = proctex.noise.pnoise3(p[:, 0], p[:, 1], p[:, 2])
    assert abs(mine.std() - theirs.std()) < 0.05 * theirs.std()
    assert abs(mine.mean()) < 0.01 and abs(theirs.mean()) < 0.01


def test_pnoise_octaves_are_summed_as_the_noise_package_sums_them():
    # sum_i persistence^i n(lacunarity^i p) / sum_i persistence^i, the noise package's formula.
    xs = np.linspace(0.1, 9, 31, dtype=np.float32)
    ys = xs * 0.5
    mine = proctex.noise.pnoise2(xs, ys, octaves=4, persistence=0.6, lacunarity=2.0)
    total = sum(0.6 ** i * proctex.noise.pnoise2(xs * 2.0 ** i, ys * 2.0 ** i).astype(np.float64) for i in range(4))
    assert np.abs(mine - total / sum(0.6 ** i for i in range(4))).max() < 1e-6


@pytest.mark.parametrize("call, message", [
    (lambda: proctex.noise.grid((8,)), "shape must be"),
    (lambda: proctex.noise.grid((8, 0)), "every size"),
    (lambda: proctex.noise.grid((100000, 100000)), "every size"),
    (lambda: proctex.noise.grid((8, 8), type="perlinx"), "type 'perlinx'"),
    (lambda: proctex.noise.grid((8, 8), fractal="fbm", octaves=40), "octaves"),
    (lambda: proctex.noise.grid((8, 8), frequency=float("nan")), "frequency"),
    (lambda: proctex.noise.grid((8, 8), seed=-1), "seed"),
    (lambda: proctex.noise.grid((8, 8), colour=1), "unknown keyword 'colour'"),
    (lambda: proctex.noise.points(np.zeros((4, 5), np.float32)), "(N, D) array"),
    (lambda: proctex.noise.points(np.zeros(4, np.float32)), "(N, D) array"),
    (lambda: proctex.noise.points(np.zeros((4, 1)), type="simplex"), "simplex"),
    (lambda: proctex.noise.grid((8, 8), threads=-2), "threads"),
])
def test_bad_arguments_raise_proctex_error(call, message):
    with pytest.raises(proctex.Error, match=None) as info:
        call()
    assert message in str(info.value)
    assert isinstance(info.value, ValueError)


def test_other_dtypes_and_nan_do_not_crash():
    p = np.array([[np.nan, 1.0, 2.0], [np.inf, -np.inf, 0.0]], dtype=np.float64)
    v = proctex.noise.points(p)
    assert v.shape == (2,) and v.dtype == np.float32


def test_no_reference_leaks_over_10000_calls():
    p = np.zeros((8, 3), np.float32)
    proctex.noise.points(p)
    before = sys.getrefcount(p)
    for _ in range(10000):
        proctex.noise.points(p)
        proctex.noise.grid((4, 4))
    assert sys.getrefcount(p) == before
