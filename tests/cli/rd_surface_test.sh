#!/usr/bin/env bash
# proctex rd --mesh and render --field from the outside: the cells PLY (readable by numpy), the
# re-tiled surface, determinism, fields in the renderer, and bad input (a one-line message
# naming the option or file, a non-zero exit, no output file).
set -u
proctex=$1
examples=$2
source "$(dirname "$0")/lib.sh"
bunny="$(cd "$examples" && pwd)/meshes/bunny_res4.ply"

"$proctex" rd --mesh "$bunny" --cells 800 --steps 2000 -o "$dir/cells.ply" --retile "$dir/retile.ply" \
  2>"$dir/log" || fail "rd --mesh: $(cat "$dir/log")"
grep -q "800 cells on .*bunny_res4.ply, relaxed in [0-9]* passes" "$dir/log" || fail "cells line: $(cat "$dir/log")"
grep -q "turing on 800 cells, 2000 steps of 1, .* Mcell-updates/s" "$dir/log" || fail "final line: $(cat "$dir/log")"
grep -q "non-manifold edges are cut" "$dir/log" || fail "the scan's non-manifold edges are not reported"
head -c 600 "$dir/cells.ply" | grep -aq "^element vertex 800$" || fail "cells: vertex count"
for p in "property float nx" "property float a" "property float b" "property float area" \
         "property int vertex1" "property float weight" "format binary_little_endian 1.0"; do
  head -c 600 "$dir/cells.ply" | grep -aq "^$p$" || fail "cells PLY lacks '$p'"
done
head -c 400 "$dir/retile.ply" | grep -aq "^property uchar red$" || fail "retile has no colours"
head -c 400 "$dir/retile.ply" | grep -aq "^element face [1-9]" || fail "retile has no faces"

# numpy opens it as the header says; the areas sum to about the bunny's surface.
/usr/bin/python3 - "$dir/cells.ply" <<'PY' || fail "numpy cannot read the cells PLY"
import sys, numpy as np
data = open(sys.argv[1], 'rb').read()
end = data.index(b'end_header\n') + len(b'end_header\n')
lines = data[:end].decode().splitlines()
names = [l.split()[2] for l in lines if l.startswith('property float') and lines.index(l) < [i for i, x in enumerate(lines) if x.startswith('element edge')][0]]
n = int([l for l in lines if l.startswith('element vertex')][0].split()[2])
v = np.frombuffer(data, dtype=[(k, '<f4') for k in names], count=n, offset=end)
e = np.frombuffer(data, dtype=[('vertex1', '<i4'), ('vertex2', '<i4'), ('weight', '<f4')],
                  offset=end + n * 4 * len(names))
assert names[:6] == ['x', 'y', 'z', 'nx', 'ny', 'nz'] and 'b' in names, names
assert np.all(np.isfinite(v['b'])) and v['b'].std() > 0.1, 'no pattern'
assert e['vertex1'].min() >= 0 and e['vertex2'].max() < n and np.all(e['weight'] > 0)
assert 2.5 * n < len(e) < 3.5 * n, len(e)  # about three pairs per cell
assert abs(v["area"].sum() / 0.0531 - 1) < 0.1, v["area"].sum()  # the scan's 0.0531 (with its folds)
PY

"$proctex" rd --mesh "$bunny" --cells 600 --steps 200 --threads 1 -o "$dir/t1.ply" 2>/dev/null
"$proctex" rd --mesh "$bunny" --cells 600 --steps 200 --threads 2 -o "$dir/t2.ply" 2>/dev/null
cmp -s "$dir/t1.ply" "$dir/t2.ply" || fail "threads change the cells"
"$proctex" rd --mesh "$bunny" --cells 600 --steps 200 --model gray-scott --preset spots --direction around-y \
  --anisotropy 1.5,0.75 --laplacian fv -o "$dir/gs.ply" 2>/dev/null || fail "gray-scott, directed, fv"

# A direction field and a diffusion map from PTL textures, evaluated at the cells.
printf 'in vec3 P;\nout vec3 direction;\nvoid main() { direction = vec3(0.0, 1.0, 0.0); gl_FragColor = vec4(1.0); }\n' >"$dir/up.ptl"
"$proctex" rd --mesh "$bunny" --cells 500 --steps 100 --direction "$dir/up.ptl" --anisotropy 2,1 -o "$dir/up.ply" 2>/dev/null ||
  fail "--direction TEX.ptl"
"$proctex" rd --mesh "$bunny" --cells 500 --steps 100 --diffusion-map "$examples/rd/belly.ptl:0.5,2" -o "$dir/belly.ply" \
  2>/dev/null || fail "--diffusion-map TEX.ptl on a mesh"
printf 'void main() { gl_FragColor = vec4(1.0); }\n' >"$dir/plain.ptl"
expect_error 2 "plain.ptl: a direction field needs the texture to write \`out vec3 direction;\`" \
  rd --mesh "$bunny" --cells 100 --steps 1 --direction "$dir/plain.ptl" --anisotropy 2,1 -o "$dir/out/x.ply"

# The renderer reads the cells as a surface field.
"$proctex" render "$examples/textures/rd_spots.ptl" --object "$bunny" --field "$dir/cells.ply:b" --size 64x64 \
  -o "$dir/spots.png" 2>/dev/null || fail "render --field"
[ -s "$dir/spots.png" ] || fail "render --field wrote nothing"
expect_error 2 "the texture reads the surface field 'b', but the object carries none of that name" \
  render "$examples/textures/rd_spots.ptl" --object "$bunny" -o "$dir/out/x.png"
expect_error 2 "cells.ply has no vertex property 'q' (it has a, b, area)" \
  render "$examples/textures/rd_spots.ptl" --object "$bunny" --field "b=$dir/cells.ply:q" -o "$dir/out/x.png"
expect_error 2 "the texture has no surface field input 'a'" \
  render "$examples/textures/rd_spots.ptl" --object "$bunny" --field "$dir/cells.ply:b" --field "$dir/cells.ply:a" \
  -o "$dir/out/x.png"
expect_error 2 "--field nothing: expected CELLS.ply:PROPERTY" \
  render "$examples/textures/rd_spots.ptl" --object "$bunny" --field nothing -o "$dir/out/x.png"

# bake --mesh --field: the cells baked into a UV atlas (a UV sphere written here).
/usr/bin/python3 - "$dir/ball.obj" <<'PY'
import math, sys
rings, segs, out = 16, 32, []
for r in range(rings + 1):
    for s in range(segs + 1):
        t, p = math.pi * r / rings, 2 * math.pi * s / segs
        out.append('v %f %f %f' % (math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)))
        out.append('vt %f %f' % (s / segs, 1 - r / rings))
at = lambda r, s: r * (segs + 1) + s + 1
for r in range(rings):
    for s in range(segs):
        a, b, c, d = at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)
        if r > 0: out.append('f %d/%d %d/%d %d/%d' % (a, a, d, d, c, c))
        if r < rings - 1: out.append('f %d/%d %d/%d %d/%d' % (a, a, c, c, b, b))
open(sys.argv[1], 'w').write('\n'.join(out) + '\n')
PY
"$proctex" rd --mesh "$dir/ball.obj" --cells 1500 --steps 3000 -o "$dir/ball.ply" 2>/dev/null || fail "rd on the ball"
"$proctex" bake "$examples/textures/rd_spots.ptl" --mesh "$dir/ball.obj" --field "$dir/ball.ply:b" --size 128x64 \
  -o "$dir/atlas.npy" 2>/dev/null || fail "bake --mesh --field"
/usr/bin/python3 - "$dir/atlas.npy" <<'PY' || fail "the baked atlas shows no spots"
import sys, numpy as np
a = np.load(sys.argv[1])
assert a.shape == (64, 128, 4), a.shape
lum = a[..., :3].mean(axis=2)[a[..., 3] > 0]
assert (lum < 0.2).mean() > 0.03 and (lum > 0.6).mean() > 0.3, ((lum < 0.2).mean(), (lum > 0.6).mean())
PY
expect_error 2 "rd_spots.ptl: the texture reads the surface field 'b'; give --field CELLS.ply:b" \
  bake "$examples/textures/rd_spots.ptl" --mesh "$dir/ball.obj" --size 16x16 -o "$dir/out/x.png"

# A cascade from a job file: on a grid, and on the bunny; -o and --threads may be added.
cat >"$dir/grid.toml" <<'TOML'
model = "turing"
size = "48x48"
output = "cascade.png"
[[stages]]
steps = 600
params = { s = 0.0125 }
[[stages]]
steps = 300
params = { s = 0.05 }
freeze = { species = "b", below = 2.0 }
TOML
"$proctex" rd "$dir/grid.toml" 2>"$dir/log" || fail "grid job: $(cat "$dir/log")"
[ -s "$dir/cascade.png" ] || fail "the job's output is relative to the job file"
grep -q "turing 48x48, 900 steps" "$dir/log" || fail "grid job steps: $(cat "$dir/log")"
sed -e "s|size = \"48x48\"|mesh = \"$bunny\"\ncells = 500|" "$dir/grid.toml" >"$dir/mesh.toml"
"$proctex" rd "$dir/mesh.toml" -o "$dir/cascade.ply" --threads 1 2>"$dir/log" || fail "mesh job: $(cat "$dir/log")"
grep -q "turing on 500 cells, 900 steps" "$dir/log" || fail "mesh job steps: $(cat "$dir/log")"
printf 'model = "turing"\noutput = "x.png"\nsteps = 5\n' >"$dir/bad.toml"
expect_error 2 "bad.toml:3:1: steps: unknown key (known: model, preset," rd "$dir/bad.toml"
printf 'output = "x.png"\n[[stages]]\nfreeze = { species = "b", above = 1, below = 2 }\n' >"$dir/bad2.toml"
expect_error 2 "bad2.toml:3:10: stages\[0\].freeze: give one of above = VALUE or below = VALUE" rd "$dir/bad2.toml"
printf 'output = "x.png"\n[[stages]]\nfreeze = { species = "q", above = 1 }\n' >"$dir/bad3.toml"
expect_error 2 "stage 1: freeze: the turing model has no chemical 'q'" rd "$dir/bad3.toml" -o "$dir/out/x.png"
# A value the job file gave is named by its key and line, not by a command-line flag.
printf 'model = "gray-scott"\nsize = "16x16"\ndt = -1\noutput = "x.npy"\n' >"$dir/bad4.toml"
expect_error 2 "bad4.toml:3:1: dt = -1: the time step must be a positive number" rd "$dir/bad4.toml" -o "$dir/out/x.npy"
printf 'model = "grey-scott"\noutput = "x.npy"\n' >"$dir/bad5.toml"
expect_error 2 "bad5.toml:1:1: model = grey-scott: unknown model (known: turing" rd "$dir/bad5.toml" -o "$dir/out/x.npy"
printf 'model = "gray-scott"\nsize = "16x16"\noutput = "x.npy"\n[[stages]]\nsteps = 2\nparams = { q = 1 }\n' >"$dir/bad6.toml"
expect_error 2 "bad6.toml:6:12: stages\[0\].params.q: the gray-scott model has no parameter 'q'" rd "$dir/bad6.toml" -o "$dir/out/x.npy"
expect_error 2 "only --threads, -o and --compression may be added; --size was given" rd "$dir/grid.toml" --size 8
printf 'model = "turing\n' >"$dir/broken.toml"
expect_error 2 "broken.toml:1:" rd "$dir/broken.toml"

# Bad input.
expect_error 2 "on a mesh the output is the cells as a PLY file" rd --mesh "$bunny" -o "$dir/out/x.png"
expect_error 2 "give --direction too" rd --mesh "$bunny" --anisotropy 2,1 -o "$dir/out/x.ply"
expect_error 2 "--direction sideways: give along-x|y|z, around-x|y|z or a PTL texture" \
  rd --mesh "$bunny" --direction sideways --anisotropy 2,1 --cells 100 --steps 1 -o "$dir/out/x.ply"
expect_error 2 "on a mesh the map is a PTL texture" rd --mesh "$bunny" --diffusion-map map.png -o "$dir/out/x.ply"
expect_error 2 "a start from an image needs a grid" rd --mesh "$bunny" --init "$bunny" --cells 100 -o "$dir/out/x.ply"
expect_error 2 "--laplacian cot: unknown Laplacian (use turk or fv)" rd --mesh "$bunny" --laplacian cot -o "$dir/out/x.ply"
expect_error 2 "--cells 2: give 4 to" rd --mesh "$bunny" --cells 2 -o "$dir/out/x.ply"
expect_error 2 "nothing.ply" rd --mesh "$dir/nothing.ply" -o "$dir/out/x.ply"
# Three triangles on one edge, of five edges: not a surface.
printf 'OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n' >"$dir/fin.off"
expect_error 2 "fin.off: not a surface: 1 of its 7 edges are shared by three or more triangles" \
  rd --mesh "$dir/fin.off" -o "$dir/out/x.ply"

# Curvature and geodesic inputs in the textures rd reads at the cells: a principal-direction
# field steers the anisotropy (the pattern differs from the isotropic one), a curvature map
# scales the diffusion, and a geodesic input without sources is an error saying so.
rd_dir="$(cd "$examples" && pwd)/rd"
"$proctex" rd --model meinhardt --mesh "$bunny" --cells 600 --steps 1500 -o "$dir/iso.ply" 2>/dev/null
"$proctex" rd --model meinhardt --mesh "$bunny" --cells 600 --steps 1500 --direction "$rd_dir/principal_direction.ptl" \
  --anisotropy 1.6,0.4 --curvature-scale 0.01 -o "$dir/principal.ply" 2>"$dir/log" || fail "rd --direction principal_direction.ptl: $(cat "$dir/log")"
"$proctex" rd --mesh "$bunny" --cells 600 --steps 1500 --diffusion-map "$rd_dir/curvature_map.ptl:0.4,1.6" \
  -o "$dir/curvature.ply" 2>"$dir/log" || fail "rd --diffusion-map curvature_map.ptl: $(cat "$dir/log")"
cmp -s "$dir/iso.ply" "$dir/principal.ply" && fail "the principal-direction field changed nothing"
"$proctex" rd --model meinhardt --mesh "$bunny" --cells 600 --steps 1500 --direction "$rd_dir/from_source.ptl" \
  --anisotropy 1.6,0.4 --geodesic-from -0.03,0.16,0 -o "$dir/from_source.ply" 2>"$dir/log" || fail "rd --direction from_source.ptl: $(cat "$dir/log")"
cmp -s "$dir/iso.ply" "$dir/from_source.ply" && fail "the direction from the source changed nothing"
cmp -s "$dir/principal.ply" "$dir/from_source.ply" && fail "the direction from the source is the principal direction"
printf 'in float geodesic;\nout vec3 direction;\nvoid main() { direction = vec3(geodesic); }\n' >"$dir/geodesic_dir.ptl"
expect_failure 2 "the texture reads the geodesic distance; give its sources with --geodesic-from X,Y,Z" \
  rd --mesh "$bunny" --cells 200 --steps 10 --direction "$dir/geodesic_dir.ptl" --anisotropy 1.6,0.4 -o "$dir/out/x.ply"
"$proctex" rd --mesh "$bunny" --cells 200 --steps 10 --direction "$dir/geodesic_dir.ptl" --anisotropy 1.6,0.4 \
  --geodesic-from 0,0.1,0 -o "$dir/geodesic.ply" 2>"$dir/log" || fail "rd with a geodesic direction texture: $(cat "$dir/log")"

[ "$failures" -eq 0 ] || exit 1
echo "rd_surface_test: all passed"
