"""Reaction-diffusion as in `proctex rd`, with the chemicals returned as NumPy arrays.

    spots = proctex.rd.run(model="turing", size=128, seed=3)          # {"a": (128, 128), "b": ...}
    zebra = proctex.rd.run(model="turing", mesh="examples/meshes/bunny_res3.ply", cells=4000)
    zebra["b"].shape, zebra.positions.shape                            # (4000,), (4000, 3)

The same model, parameters, seed and steps give the same values as the command's .npy output.
"""
from . import _proctex

__all__ = ["Chemicals", "models", "run"]


class Chemicals(dict):
    """The chemicals after a run, {name: float32 array} in the model's order: (h, w) on a grid,
    (cells,) on a mesh. On a mesh, .positions and .normals are the cells' sites and normals
    ((cells, 3)); on a grid they are None. .model is the model's name."""

    def __init__(self, model, names, planes, positions, normals):
        super().__init__(zip(names, planes))
        self.model = model
        self.positions = positions
        self.normals = normals

    def __repr__(self):
        shapes = ", ".join(f"{name}: {plane.shape}" for name, plane in self.items())
        return f"proctex.rd.Chemicals({self.model}; {shapes})"


def models():
    """The model names run() takes: turing, meinhardt, gray-scott, general."""
    return list(_proctex.rd.models())


def run(model="turing", size=256, steps=None, params=None, preset=None, dt=None, seed=1,
        boundary="periodic", init="random", reaction=None, mesh=None, cells=10000, relax=None,
        laplacian="turk", threads=0, strict=False):
    """Runs a reaction-diffusion model and returns its Chemicals.

    model: turing, meinhardt, gray-scott or general; preset: a named parameter set; params:
    {name: value}, applied after the preset; steps and dt: the model's defaults when None;
    boundary: periodic or zero-flux (grids); init: random, spot or an image file (grids);
    reaction: the general model's reaction term (an expression for R such as
    "C.x * C.y - C.x, 0.5 - C.y, 0, 0", PTL source, or a .ptl file); strict: refuse a dt above
    the stability limit instead of taking sub-steps.
    On a mesh's surface (Turk 1991): mesh (a file), cells, relax (passes; None: until settled),
    laplacian (turk or fv); size is then not used.
    """
    names, planes, positions, normals = _proctex.rd.run(
        str(model), size, steps, dict(params or {}), preset or "", dt, int(seed), str(boundary),
        str(init), reaction or "", str(mesh) if mesh is not None else "", int(cells),
        -1 if relax is None else int(relax), str(laplacian), int(threads), bool(strict))
    return Chemicals(str(model), names, planes, positions, normals)
