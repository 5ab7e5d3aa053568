"""proctex for Python: procedural noise and PTL textures as NumPy arrays.

    import proctex
    clouds = proctex.noise.grid((256, 256), fractal="fbm", frequency=4)   # (256, 256) float32
    marble = proctex.Texture("examples/textures/marble.ptl")
    marble.set(Frequency=5)
    rgba = marble.bake(512)                                              # (512, 512, 4) float32
    spots = proctex.rd.run(model="turing", size=128)                     # {"a": (128, 128), "b": ...}

Errors are proctex.Error (a ValueError) with the messages of the `proctex` command; a texture
that does not compile raises proctex.CompileError, whose .diagnostics lists each problem as a
dict (file, line, column, severity, message).
"""
import os as _os

from . import _proctex
from . import rd
from ._proctex import CompileError, Error, noise

__all__ = ["CompileError", "Error", "Texture", "noise", "rd"]


class Texture:
    """A compiled PTL texture: Texture(source) or Texture(path), then uniforms, bake, evaluate.

    A string naming an existing file (no newline in it) is read as one; anything else is the
    program's source. Uniforms may be given as keywords: Texture(path, Frequency=5).
    """

    def __init__(self, source_or_path, name=None, **uniforms):
        text = str(source_or_path)
        if "\n" not in text and _os.path.isfile(text):
            self._native = _proctex._Texture.load(text)
        else:
            self._native = _proctex._Texture.compile(text, name or "<string>")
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
