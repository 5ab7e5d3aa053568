"""proctex for Python: procedural noise and PTL textures as NumPy arrays.

    import proctex
    clouds = proctex.noise.grid((256, 256), fractal="fbm", frequency=4)   # (256, 256) float32
    marble = proctex.Texture("examples/textures/marble.ptl")
    marble.set(Frequency=5)
    rgba = marble.bake(512)                                              # (512, 512, 4) float32
    spots = proctex.rd.run(model="turing", size=128)                     # {"a": (128, 128), "b": ...}
    torus = proctex.render(marble, object="torus", size=256)             # (256, 256, 3) linear RGB
    more = proctex.synth("examples/exemplars/stone.png", size=256)       # (256, 256, channels)

Errors are proctex.Error (a ValueError) with the messages of the `proctex` command; a texture
that does not compile raises proctex.CompileError, whose .diagnostics lists each problem as a
dict (file, line, column, severity, message).
"""
import os as _os
import tempfile as _tempfile

from . import _proctex
from . import rd
from ._proctex import CompileError, Error, noise

__all__ = ["CompileError", "Error", "SurfaceTexture", "Texture", "noise", "rd", "render", "synth"]


class Texture:
    """A compiled PTL texture: Texture(source) or Texture(path), then uniforms, bake, evaluate.

    A string naming an existing file (no newline in it) is read as one; anything else is the
    program's source. Uniforms may be given as keywords: Texture(path, Frequency=5).
    """

    def __init__(self, source_or_path, name=None, **uniforms):
        text = str(source_or_path)
        if "\n" not in text and _os.path.isfile(text):
            self._native = _proctex._Texture.load(text)
            self._path, self._source = text, None
        else:
            self._native = _proctex._Texture.compile(text, name or "<string>")
            self._path, self._source = None, text
        if uniforms:
            self.set(**uniforms)

    @property
    def uniforms(self):
        """The uniforms' current values, {name: value}; vectors and arrays as lists."""
        return self._native.uniforms

    def set(self, **values):
        """Sets uniforms by name: set(Frequency=5, Color=(1, 0.5, 0.2)). Returns the texture."""
        self._native.set(**values)
        return self

    def bake(self, size, region=(0.0, 0.0, 1.0, 1.0), spp=1, tileable=False, time=0.0, threads=0):
        """The texture over the plane z = 0 as an (h, w, 4) float32 RGBA array, as `proctex bake`:
        size is an int (square) or (width, height); region (x0, y0, x1, y1); spp n gives n x n
        samples per pixel; row 0 is the top of the image."""
        return self._native.bake(size, tuple(float(r) for r in region), int(spp), bool(tileable), float(time),
                                 int(threads))

    def evaluate(self, P, N=None, uv=None, time=0.0, threads=0):
        """RGBA at points: P an (N, 3) array, N (normals, (N, 3)) and uv ((N, 2)) optional
        (default (0, 0, 1) and P.xy). Derivatives are 0 at isolated points."""
        return self._native.evaluate(P, N, uv, float(time), int(threads))

    def __repr__(self):
        return f"proctex.Texture({self._native.file_name!r})"


def _setting_text(name, value):
    """NAME=VALUE as `--set` takes it; floats written so that they read back exactly."""
    items = value if isinstance(value, (list, tuple)) else [value]
    return name + "=" + ",".join(repr(float(v)) if not isinstance(v, bool) else str(int(v)) for v in items)


def render(scene_or_texture, object=None, size=None, spp=None, filter=None, max_depth=None, exposure=None,
           tone_map=None, time=0.0, threads=0, aovs=False, display=False, **uniforms):
    """Renders as `proctex render` does and returns the image as an (h, w, 3) float32 array.

    scene_or_texture: a scene file (.toml), a texture file (.ptl), or a proctex.Texture (its
    current uniforms are used). A texture is shown on `object` (torus, sphere, plane, box,
    cylinder, vase or a mesh file) under the command's camera and light; uniforms may also be
    given as keywords. size, spp, filter, max_depth, exposure and tone_map override the scene's
    settings. The colour is linear (what .exr output holds); display=True applies the exposure,
    the tone map and the sRGB encoding (what .png output holds, before rounding to 8 bits).
    aovs=True returns {"color", "normal", "depth", "albedo"} instead.
    """
    settings = []
    temporary = None
    if isinstance(scene_or_texture, Texture):
        texture = scene_or_texture
        settings = [_setting_text(k, v) for k, v in texture.uniforms.items()]
        if texture._path is not None:
            path = texture._path
        else:  # compiled from source: the renderer reads textures from files
            temporary = _tempfile.NamedTemporaryFile("w", suffix=".ptl", delete=False)
            temporary.write(texture._source)
            temporary.close()
            path = temporary.name
    else:
        path = _os.fspath(scene_or_texture)
    settings += [_setting_text(k, v) for k, v in uniforms.items()]
    try:
        return _proctex._render(path, object if object is None else _os.fspath(object), settings, size, spp,
                                filter, max_depth, exposure, tone_map, float(time), int(threads), bool(aovs),
                                bool(display))
    finally:
        if temporary is not None:
            _os.unlink(temporary.name)


class SurfaceTexture:
    """A texture synthesised on a mesh's surface: .colours (n, channels) float32 at .positions
    (n, 3), the finest level's points, with their .normals (n, 3)."""

    def __init__(self, colours, positions, normals):
        self.colours, self.positions, self.normals = colours, positions, normals

    def __repr__(self):
        return f"proctex.SurfaceTexture({self.colours.shape[0]} points, {self.colours.shape[1]} channels)"


def synth(exemplar, size=None, method="coherence", levels=None, neighbourhood=None, search="tree", jitter=0.0,
          passes=None, similar=None, tileable=False, seed=1, threads=0, coords=False, mesh=None, vertices=64000,
          direction="along-y"):
    """Example-based texture synthesis, as `proctex synth EXEMPLAR --size WxH`.

    exemplar: an image file or an (h, w) or (h, w, channels) array (at least 32x32); size: an int
    (square) or (width, height). Returns the new texture as an (h, w, channels) float32 array;
    with coords=True also the (h, w, 2) int32 map of the exemplar pixel (x, y) each output pixel
    shows (apply it to a companion map: companion[map[..., 1], map[..., 0]]).
    With mesh= (a file), the texture grows on the mesh's surface instead (Turk 2001, as
    `proctex synth --mesh`): vertices points on the finest level, the exemplar's x following
    direction (along-x|y|z or around-x|y|z); returns a SurfaceTexture.
    Defaults of levels, neighbourhood, passes and similar are the command's for each case.
    The same options and seed give the command's output, for any number of threads.
    """
    if not isinstance(exemplar, str) and hasattr(exemplar, "__fspath__"):
        exemplar = _os.fspath(exemplar)
    if mesh is not None:
        if size is not None or coords or tileable or method != "coherence":
            raise Error("size, coords, tileable and method are for images; on a mesh give vertices=")
        return SurfaceTexture(*_proctex._synth_mesh(
            exemplar, _os.fspath(mesh), int(vertices), str(direction), 4 if levels is None else int(levels),
            5 if neighbourhood is None else int(neighbourhood), str(search), 1 if passes is None else int(passes),
            8 if similar is None else int(similar), int(seed), int(threads)))
    if size is None:
        raise Error("give size= (or mesh= to grow the texture on a surface)")
    image, where = _proctex._synth(exemplar, size, str(method), int(levels or 0), int(neighbourhood or 0),
                                   str(search), float(jitter), 2 if passes is None else int(passes),
                                   2 if similar is None else int(similar), bool(tileable), int(seed), int(threads))
    return (image, where) if coords else image
