"""proctex.Texture: compile errors as data, uniforms, bakes equal to the command's, points."""
import os
import sys

import numpy as np
import pytest

import proctex


@pytest.fixture(scope="module")
def marble(source_dir):
    return os.path.join(source_dir, "examples", "textures", "marble.ptl")


def test_bake_equals_the_command_bit_for_bit(marble, run_command):
    t = proctex.Texture(marble, Frequency=5)
    mine = t.bake((48, 32), spp=2)
    theirs = run_command("bake", marble, "--set", "Frequency=5", "--size", "48x32", "--spp", 2)
    assert mine.shape == (32, 48, 4) and mine.dtype == np.float32
    assert np.array_equal(mine, theirs.reshape(mine.shape))


def test_uniforms_read_and_set(marble):
    t = proctex.Texture(marble)
    assert t.uniforms["Frequency"] == 3.0
    assert t.uniforms["Stone"] == pytest.approx([0.93, 0.91, 0.87])
    t.set(Stone=(1, 0, 0))
    assert t.uniforms["Stone"] == [1.0, 0.0, 0.0]
    with pytest.raises(proctex.Error, match="Nope"):
        t.set(Nope=1)
    with pytest.raises(proctex.Error):
        t.set(Stone=(1, 2))


def test_compile_error_carries_diagnostics():
    with pytest.raises(proctex.CompileError) as info:
        proctex.Texture("void main() {\n  gl_FragColor = vec4(x);\n}\n", name="bad.ptl")
    d = info.value.diagnostics
    assert d[0]["file"] == "bad.ptl" and d[0]["line"] == 2 and d[0]["column"] == 23
    assert d[0]["severity"] == "error" and "'x'" in d[0]["message"]
    assert "bad.ptl:2:23: error" in str(info.value)
    assert isinstance(info.value, proctex.Error)


def test_evaluate_points_with_normals_and_uv():
    t = proctex.Texture("varying vec3 N;\nvarying vec2 uv;\nvoid main() { gl_FragColor = vec4(N.x, uv, 1.0); }\n")
    P = np.zeros((3, 3), np.float32)
    rgba = t.evaluate(P, N=np.eye(3, dtype=np.float32), uv=np.array([[1, 2], [3, 4], [5, 6]], np.float32))
    assert rgba.shape == (3, 4)
    assert np.array_equal(rgba[:, 0], [1, 0, 0]) and np.array_equal(rgba[:, 1:3], [[1, 2], [3, 4], [5, 6]])
    default = t.evaluate(np.array([[0.25, 0.5, 0]], np.float32))
    assert np.array_equal(default[0], [0, 0.25, 0.5, 1])  # N = (0, 0, 1), uv = P.xy


@pytest.mark.parametrize("call, message", [
    (lambda t: t.bake(0), "size"),
    (lambda t: t.bake((10**6, 4)), "size"),
    (lambda t: t.bake(4, spp=0), "spp"),
    (lambda t: t.bake(4, region=(0, 0, float("nan"), 1)), "region"),
    (lambda t: t.evaluate(np.zeros((4, 2), np.float32)), "(N, 3)"),
    (lambda t: t.evaluate(np.zeros((4, 3), np.float32), N=np.zeros((3, 3))), "N must be"),
])
def test_bad_arguments_raise(marble, call, message):
    with pytest.raises(proctex.Error) as info:
        call(proctex.Texture(marble))
    assert message in str(info.value)


def test_a_loop_over_its_budget_is_an_error_not_a_hang():
    t = proctex.Texture("void main() { float x = 0.0; for (;;) { x += 1.0; } gl_FragColor = vec4(x); }\n")
    with pytest.raises(proctex.Error, match="loop ran more than"):
        t.bake(2)


def test_threads_give_the_same_bits(marble):
    t = proctex.Texture(marble)
    assert np.array_equal(t.bake(64, threads=1), t.bake(64, threads=3))


def resident_kib():
    with open("/proc/self/status") as f:
        return int(next(line for line in f if line.startswith("VmRSS")).split()[1])


def test_no_leaks_over_10000_calls():
    t = proctex.Texture("uniform float k = 1.0;\nvoid main() { gl_FragColor = vec4(k); }\n")
    P = np.zeros((64, 3), np.float32)
    for _ in range(200):  # warm up the allocator
        t.bake(16), t.evaluate(P)
    before, refs = resident_kib(), sys.getrefcount(P)
    for _ in range(10000):
        t.bake(16)   # 4 KiB each: leaked images would be 40 MiB
        t.evaluate(P)
    assert sys.getrefcount(P) == refs
    assert resident_kib() - before < 8 * 1024
    a = t.bake(4)
    assert a.flags.owndata is False and a.base is not None  # a view of the image, not a copy


SAMPLED = """
uniform sampler2D image;
void main() {
  gl_FragColor = textureLod(image, (floor(gl_FragCoord.xy) + 0.5) / 4.0, 0.0);
}
"""


def test_image_textures_from_arrays_and_files(tmp_path):
    from PIL import Image
    values = np.linspace(0, 1, 4 * 4 * 3, dtype=np.float32).reshape(4, 4, 3)
    t = proctex.Texture(SAMPLED, image=values)  # an array: linear values, row 0 the top
    assert np.allclose(t.bake(4)[..., :3], values, atol=1e-6)
    assert np.all(t.bake(4)[..., 3] == 1)
    png = tmp_path / "image.png"
    Image.fromarray((values * 255).round().astype(np.uint8)).save(png)
    t.set(image=str(png))  # a file: 8-bit colour decoded from sRGB, as --set image=FILE
    srgb = (values * 255).round() / 255
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    assert np.allclose(t.bake(4)[..., :3], linear, atol=1e-5)
    with pytest.raises(proctex.Error, match="no such file"):
        t.set(image=str(tmp_path / "missing.png"))
    with pytest.raises(proctex.Error, match=r"\(h, w\) or \(h, w, 1..4\)"):
        t.set(image=np.zeros((4, 4, 7)))
    with pytest.raises(proctex.Error, match="has no image"):
        proctex.Texture(SAMPLED).bake(4)
