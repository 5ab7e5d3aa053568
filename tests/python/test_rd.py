"""proctex.rd.run: the chemicals equal `proctex rd`'s, on grids and on a mesh's surface; errors."""
import os
import subprocess
import sys

import numpy as np
import pytest

import proctex


def read_cells_ply(path):
    """The per-cell properties of a `proctex rd --mesh` output (binary little-endian PLY)."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    count = int(next(l for l in header if l.startswith("element vertex")).split()[2])
    names = []
    for line in header[header.index(next(l for l in header if l.startswith("element vertex"))) + 1:]:
        if not line.startswith("property"):
            break
        names.append(line.split()[2])
    rows = np.frombuffer(data, dtype="<f4", count=count * len(names), offset=end).reshape(count, len(names))
    return {name: rows[:, i] for i, name in enumerate(names)}


@pytest.mark.parametrize("model,args", [
    ("turing", {"params": {"s": 0.02}}),
    ("gray-scott", {"preset": "spots", "boundary": "zero-flux", "init": "spot"}),
    ("meinhardt", {"dt": 0.02}),
])
def test_grid_equals_the_command_bit_for_bit(model, args, run_command):
    mine = proctex.rd.run(model=model, size=(40, 24), steps=150, seed=5, **args)
    command = ["rd", "--model", model, "--size", "40x24", "--steps", 150, "--seed", 5]
    for name, value in args.get("params", {}).items():
        command += ["--param", f"{name}={value}"]
    for key in ("preset", "boundary", "init", "dt"):
        if key in args:
            command += ["--" + key, args[key]]
    theirs = run_command(*command)
    assert list(mine) == list(proctex.rd.run(model=model, size=4, steps=0))  # the model's chemicals, in order
    for c, name in enumerate(mine):
        assert mine[name].shape == (24, 40) and mine[name].dtype == np.float32
        assert np.array_equal(mine[name], theirs[..., c]), name
    assert mine.positions is None and mine.model == model


def test_general_model_with_a_reaction_expression(run_command):
    reaction = "0.5 - C.x, 0.1 * (C.x - C.y), 0, 0"
    mine = proctex.rd.run(model="general", size=16, steps=40, reaction=reaction)
    theirs = run_command("rd", "--model", "general", "--size", "16x16", "--steps", 40, "--reaction", reaction)
    assert np.array_equal(np.stack(list(mine.values()), axis=-1), theirs.reshape(16, 16, -1))


def test_mesh_equals_the_command_bit_for_bit(source_dir, proctex_binary, tmp_path):
    bunny = os.path.join(source_dir, "examples", "meshes", "bunny_res4.ply")
    mine = proctex.rd.run(model="turing", mesh=bunny, cells=600, steps=300, seed=2, threads=2)
    out = tmp_path / "cells.ply"
    subprocess.run([proctex_binary, "rd", "--model", "turing", "--mesh", bunny, "--cells", "600", "--steps", "300",
                    "--seed", "2", "-o", str(out)], check=True, capture_output=True)
    theirs = read_cells_ply(out)
    assert mine["a"].shape == (600,) and mine.positions.shape == (600, 3) and mine.normals.shape == (600, 3)
    for name in ("a", "b"):
        assert np.array_equal(mine[name], theirs[name]), name
    assert np.array_equal(mine.positions, np.column_stack([theirs["x"], theirs["y"], theirs["z"]]))
    assert np.allclose(np.linalg.norm(mine.normals, axis=1), 1, atol=1e-5)
    assert mine["b"].std() > 0.05  # a pattern formed, not a uniform field


def test_threads_do_not_change_the_result():
    one = proctex.rd.run(model="gray-scott", preset="stripes", size=64, steps=200, threads=1)
    two = proctex.rd.run(model="gray-scott", preset="stripes", size=64, steps=200, threads=2)
    for name in one:
        assert np.array_equal(one[name], two[name])


@pytest.mark.parametrize("kwargs,message", [
    ({"model": "nope"}, "unknown model"),
    ({"size": 0}, "each side must be from 1 to 16384"),
    ({"size": (10**6, 3)}, "each side must be from 1 to 16384"),
    ({"size": "big"}, "give an int"),
    ({"params": {"s": "x"}}, r"params\['s'\]: 'x' is not a number"),
    ({"params": {"zz": 1}}, "has no parameter 'zz'"),
    ({"params": {"s": float("nan")}}, "finite"),
    ({"dt": float("nan")}, "positive number"),
    ({"dt": 1e6, "strict": True}, "stability"),
    ({"steps": -1}, "must not be negative"),
    ({"boundary": "open"}, "expected periodic or zero-flux"),
    ({"init": "/no/such.png"}, "no such file"),
    ({"mesh": "/no/such.ply"}, "no such file"),
    ({"mesh": "x.ply", "cells": 2}, "give 4 to"),
    ({"reaction": "C.x"}, "the general model's reaction term"),
    ({"threads": -2}, "threads"),
])
def test_errors_are_exceptions_with_the_commands_messages(kwargs, message):
    kwargs.setdefault("steps", 1)
    kwargs.setdefault("size", kwargs.pop("size", 8))
    with pytest.raises(proctex.Error, match=message):
        proctex.rd.run(**kwargs)


def test_a_bad_reaction_is_a_compile_error_with_its_position():
    with pytest.raises(proctex.CompileError) as info:
        proctex.rd.run(model="general", size=8, steps=1, reaction="C.x +")
    assert info.value.diagnostics[0]["line"] == 2


def test_no_reference_leak_over_many_runs():
    proctex.rd.run(model="turing", size=4, steps=1)
    before = sys.gettotalrefcount() if hasattr(sys, "gettotalrefcount") else None
    result = proctex.rd.run(model="turing", size=4, steps=1)
    refs = [sys.getrefcount(result["a"])]
    for _ in range(2000):
        r = proctex.rd.run(model="turing", size=4, steps=1)
    refs.append(sys.getrefcount(r["a"]))
    assert refs[0] == refs[1]
    assert before is None or sys.gettotalrefcount() - before < 1000
