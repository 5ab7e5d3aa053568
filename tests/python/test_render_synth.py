"""proctex.render and proctex.synth: arrays equal to the command's outputs bit for bit; errors."""
import os

import numpy as np
import pytest

import proctex

OpenImageIO = pytest.importorskip("OpenImageIO")


def read_exr(path):
    image = OpenImageIO.ImageInput.open(str(path))
    pixels = image.read_image("float")
    image.close()
    return pixels


@pytest.fixture(scope="module")
def examples(source_dir):
    return os.path.join(source_dir, "examples")


@pytest.fixture
def command(proctex_binary, tmp_path):
    """Runs `proctex ARGS... -o OUT.exr` and returns the image it wrote."""
    import subprocess

    def run(*args):
        out = tmp_path / "out.exr"
        subprocess.run([proctex_binary, *map(str, args), "-o", str(out)], check=True, capture_output=True)
        return read_exr(out)
    return run


def test_texture_on_an_object_equals_the_command(examples, command):
    marble = os.path.join(examples, "textures", "marble.ptl")
    mine = proctex.render(marble, object="sphere", size=(40, 32), spp=2, Frequency=5, Stone=(1, 0.9, 0.8))
    theirs = command("render", marble, "--object", "sphere", "--size", "40x32", "--spp", 2,
                     "--set", "Frequency=5", "--set", "Stone=1,0.9,0.8")
    assert mine.shape == (32, 40, 3) and mine.dtype == np.float32
    assert np.array_equal(mine, theirs[..., :3])
    # A Texture object renders with its own uniforms, from a file or from source.
    texture = proctex.Texture(marble, Frequency=5, Stone=(1, 0.9, 0.8))
    assert np.array_equal(proctex.render(texture, object="sphere", size=(40, 32), spp=2), mine)
    inline = proctex.Texture(open(marble).read(), Frequency=5, Stone=(1, 0.9, 0.8))
    assert np.array_equal(proctex.render(inline, object="sphere", size=(40, 32), spp=2), mine)


def test_scene_file_equals_the_command_and_display_is_the_png(examples, command, proctex_binary, tmp_path):
    from PIL import Image
    import subprocess
    scene = os.path.join(examples, "scenes", "gallery", "painted_cube.toml")
    mine = proctex.render(scene, size=(48, 36), spp=1, threads=2)
    assert np.array_equal(mine, command("render", scene, "--size", "48x36", "--spp", 1)[..., :3])
    shown = proctex.render(scene, size=(48, 36), spp=1, display=True, exposure=0.5, tone_map="reinhard")
    png = tmp_path / "out.png"
    subprocess.run([proctex_binary, "render", scene, "--size", "48x36", "--spp", "1", "--exposure", "0.5",
                    "--tone-map", "reinhard", "-o", str(png)], check=True, capture_output=True)
    eight_bit = np.asarray(Image.open(png))[..., :3].astype(np.float32)
    assert np.array_equal(np.round(np.clip(shown, 0, 1) * 255), eight_bit)


def test_aovs(examples):
    out = proctex.render(os.path.join(examples, "textures", "wood.ptl"), size=24, aovs=True)
    assert set(out) == {"color", "normal", "depth", "albedo"}
    assert out["depth"].shape == (24, 24, 1) and out["normal"].shape == (24, 24, 3)
    hit = out["depth"][..., 0] > 0
    # Unit normals, shorter only in pixels where the filter blends them across an edge.
    length = np.linalg.norm(out["normal"][hit], axis=1)
    assert hit.mean() > 0.5 and np.median(length) == pytest.approx(1, abs=1e-4) and length.max() < 1 + 1e-4


def test_synth_equals_the_command(examples, command):
    stone = os.path.join(examples, "exemplars", "stone.png")
    mine = proctex.synth(stone, (48, 40), seed=4, threads=2)
    theirs = command("synth", stone, "--size", "48x40", "--seed", 4)
    assert mine.shape == (40, 48, 3) and mine.dtype == np.float32
    assert np.array_equal(mine, theirs.reshape(mine.shape))


def test_synth_from_an_array_with_its_coordinates(examples):
    from PIL import Image
    exemplar = np.asarray(Image.open(os.path.join(examples, "exemplars", "stone.png"))).astype(np.float32) / 255
    out, where = proctex.synth(exemplar, 40, seed=2, coords=True, tileable=True)
    assert out.shape == (40, 40, exemplar.shape[2]) and where.shape == (40, 40, 2) and where.dtype == np.int32
    assert np.array_equal(out, exemplar[where[..., 1], where[..., 0]])  # each pixel copies its exemplar pixel
    grey = proctex.synth(exemplar[..., 0].astype(np.float64), 40, seed=2)  # (h, w), any float dtype
    assert grey.shape == (40, 40, 1)


@pytest.mark.parametrize("call,message", [
    (lambda e: proctex.render(e + "/textures/marble.ptl", object="teapot"), "neither a shape"),
    (lambda e: proctex.render(e + "/textures/marble.ptl", size=0), "each side must be from 1 to 16384"),
    (lambda e: proctex.render(e + "/textures/marble.ptl", spp=99), "must be 1 to 64"),
    (lambda e: proctex.render(e + "/textures/marble.ptl", filter="sinc"), "expected gaussian, mitchell or box"),
    (lambda e: proctex.render(e + "/textures/marble.ptl", tone_map="aces"), "expected clamp or reinhard"),
    (lambda e: proctex.render(e + "/textures/marble.ptl", exposure=float("inf")), "finite"),
    (lambda e: proctex.render(e + "/textures/marble.ptl", size=8, Nope=1), "no uniform 'Nope'"),
    (lambda e: proctex.render(e + "/scenes/gallery/wood.toml", object="sphere"), "apply to a texture"),
    (lambda e: proctex.render("/no/such.toml"), "no such file|cannot"),
    (lambda e: proctex.render(e + "/textures/marble.ptl", threads=-1), "threads"),
    (lambda e: proctex.synth(e + "/exemplars/stone.png", 0), "each side must be from 1 to 16384"),
    (lambda e: proctex.synth(e + "/exemplars/stone.png", 32, method="magic"), "unknown; give coherence"),
    (lambda e: proctex.synth(e + "/exemplars/stone.png", 32, neighbourhood=4), "neighbourhood"),
    (lambda e: proctex.synth(np.zeros((8, 8, 3)), 32), "at least|32"),
    (lambda e: proctex.synth(np.zeros((40, 40, 7)), 32), r"\(h, w, 1..4\)"),
    (lambda e: proctex.synth(np.full((40, 40), np.nan), 32), "non-finite"),
    (lambda e: proctex.synth("no such.png", 32), "no such file"),
    (lambda e: proctex.synth(["not", "an", "image"], 32), "expected an image file name or"),
])
def test_errors_are_exceptions(examples, call, message):
    with pytest.raises(proctex.Error, match=message):
        call(examples)


def test_synth_on_a_mesh_equals_the_command(examples, proctex_binary, tmp_path):
    import subprocess
    stone = os.path.join(examples, "exemplars", "stone.png")
    bunny = os.path.join(examples, "meshes", "bunny_res4.ply")
    mine = proctex.synth(stone, mesh=bunny, vertices=1500, seed=3, direction="around-y", threads=2)
    out = tmp_path / "points.ply"
    subprocess.run([proctex_binary, "synth", stone, "--mesh", bunny, "--vertices", "1500", "--seed", "3",
                    "--direction", "around-y", "-o", str(out)], check=True, capture_output=True)
    data = out.read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    count = int(data[:end].split(b"element vertex ")[1].split()[0])
    # x y z nx ny nz (float) red green blue (uchar) area (float): 31 bytes per point.
    rows = np.frombuffer(data, dtype=np.dtype([("p", "<f4", 6), ("rgb", "u1", 3), ("area", "<f4")]),
                         count=count, offset=end)
    assert mine.colours.shape == (count, 3) and mine.positions.shape == (count, 3)
    assert np.array_equal(mine.positions, rows["p"][:, :3]) and np.array_equal(mine.normals, rows["p"][:, 3:])
    assert np.array_equal(np.round(np.clip(mine.colours, 0, 1) * 255).astype(np.uint8), rows["rgb"])
    assert mine.colours.std(axis=0).min() > 0.02  # a texture, not one colour


@pytest.mark.parametrize("kwargs,message", [
    ({"vertices": 10}, "give 64 to 16777216"),
    ({"levels": 0}, "give 1 to 16"),
    ({"neighbourhood": 4}, "odd size from 3 to 15"),
    ({"passes": 9}, "give 1 to 4"),
    ({"direction": "sideways"}, "along-x"),
    ({"size": 64}, "are for images"),
])
def test_mesh_synth_errors(examples, kwargs, message):
    stone = os.path.join(examples, "exemplars", "stone.png")
    bunny = os.path.join(examples, "meshes", "bunny_res4.ply")
    with pytest.raises(proctex.Error, match=message):
        proctex.synth(stone, mesh=bunny, **kwargs)
