#!/usr/bin/env bash
# proctex synth from the outside: outputs in each format, the same bits on 1 and 2 threads,
# companion maps that follow the coordinates exactly, a tileable output, the closing line, and
# bad input (exit 2, one line naming the file or option, nothing left behind).
# Usage: synth_test.sh PATH_TO_PROCTEX EXAMPLES_DIR
set -u
proctex=$1
examples=$2
source "$(dirname "$0")/lib.sh"
python=/usr/bin/python3
bricks=$examples/exemplars/bricks.png

"$proctex" synth "$bricks" --size 80x64 --threads 1 -o "$dir/one.npy" --coords "$dir/coords.npy" 2>"$dir/stderr" ||
  fail "synth: $(cat "$dir/stderr")"
grep -q "one.npy: 80x64 from .*bricks.png (96x96) by coherence in .* s, .* Mpixels/s" "$dir/stderr" ||
  fail "closing line: $(cat "$dir/stderr")"
"$proctex" synth "$bricks" --size 80x64 --threads 2 -o "$dir/two.npy" 2>/dev/null || fail "synth on 2 threads"
cmp -s "$dir/one.npy" "$dir/two.npy" || fail "1 and 2 threads differ"
"$proctex" synth "$bricks" --size 80x64 --seed 9 -o "$dir/seed9.npy" 2>/dev/null || fail "synth --seed 9"
cmp -s "$dir/one.npy" "$dir/seed9.npy" && fail "seeds 1 and 9 gave the same output"

# A companion map (here a made-up height map of the exemplar's size) follows the coordinates.
"$python" - "$dir" <<'EOF2' || fail "numpy inputs"
import sys
import numpy as np
d = sys.argv[1]
y, x = np.mgrid[0:96, 0:96]
np.save(f"{d}/height.npy", ((x * 7 + y * 13) % 97 / 97.0).astype(np.float32))
np.save(f"{d}/small.npy", np.zeros((40, 96), np.float32))
np.save(f"{d}/tiny.npy", np.zeros((20, 20, 3), np.float32))
EOF2
"$proctex" synth "$bricks" --size 70x50 --maps "$dir/height.npy" -o "$dir/out.npy" --coords "$dir/c.exr" 2>/dev/null ||
  fail "synth --maps"
[ -f "$dir/out_height.npy" ] || fail "no out_height.npy beside out.npy: $(ls "$dir")"
"$proctex" synth "$bricks" --size 70x50 -o "$dir/coords_of.npy" --coords "$dir/c.npy" 2>/dev/null
"$python" - "$dir" "$bricks" <<'EOF2' || fail "companion map does not follow the coordinates"
import sys
import numpy as np
d = sys.argv[1]
c = np.load(f"{d}/c.npy").astype(int)
h = np.load(f"{d}/height.npy")
m = np.load(f"{d}/out_height.npy")
assert m.shape == (50, 70), m.shape
assert np.array_equal(m, h[c[..., 1], c[..., 0]])
EOF2

# Exemplars with alpha (RGBA .npy) and 16-bit PNG are read and synthesised in all their channels.
"$python" - "$dir" <<'EOF2' || fail "numpy inputs"
import struct, sys, zlib
import numpy as np
d = sys.argv[1]
y, x = np.mgrid[0:40, 0:48]
rgba = np.stack([x / 47, y / 39, (x + y) % 7 / 6, (x % 5 == 0) * 1.0], axis=-1).astype(np.float32)
np.save(f"{d}/rgba.npy", rgba)
grey16 = ((np.sin(x * 0.7) * np.cos(y * 0.5) + 1) * 32767).astype(">u2")
raw = b"".join(b"\0" + grey16[r].tobytes() for r in range(40))
chunk = lambda t, b: struct.pack(">I", len(b)) + t + b + struct.pack(">I", zlib.crc32(t + b))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 48, 40, 16, 0, 0, 0, 0))
open(f"{d}/grey16.png", "wb").write(png + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
EOF2
"$proctex" synth "$dir/rgba.npy" --size 60x50 -o "$dir/rgba_out.npy" 2>/dev/null || fail "synth an RGBA exemplar"
"$python" -c 'import numpy as np, sys; a = np.load(sys.argv[1]); assert a.shape == (50, 60, 4), a.shape' \
  "$dir/rgba_out.npy" || fail "RGBA output is not 60x50x4"
"$proctex" synth "$dir/grey16.png" --size 64x64 -o "$dir/grey_out.npy" 2>/dev/null || fail "synth a 16-bit PNG"

# PNG and EXR outputs; a tileable one.
"$proctex" synth "$bricks" --size 64x64 --tileable -o "$dir/tile.png" 2>/dev/null || fail "synth --tileable .png"
"$proctex" synth "$bricks" --size 64x64 -o "$dir/out.exr" 2>/dev/null || fail "synth .exr"
"$proctex" synth "$bricks" --size 48x40 --method wei-levoy --levels 2 -o "$dir/wl.png" 2>/dev/null ||
  fail "synth --method wei-levoy"

synth_error() { local pattern=$1; shift; expect_error 2 "$pattern" synth "$@"; }
synth_error "missing.png: no such file" "$dir/missing.png" --size 64x64 -o "$dir/out/x.png"
synth_error "tiny.npy: the exemplar is 20x20; it must be at least 32x32 pixels" "$dir/tiny.npy" --size 64x64 \
  -o "$dir/out/x.png"
synth_error "\-\-size '0x64': width and height must be between 1 and 16384" "$bricks" --size 0x64 -o "$dir/out/x.png"
synth_error "\-\-size '20000x64': width and height must be between 1 and 16384" "$bricks" --size 20000x64 -o "$dir/out/x.png"
synth_error "\-\-method magic: unknown; give coherence or wei-levoy" "$bricks" --size 64x64 --method magic \
  -o "$dir/out/x.png"
synth_error "\-\-search fast: unknown" "$bricks" --size 64x64 --search fast -o "$dir/out/x.png"
synth_error "small.npy: a companion map must be the exemplar's size, 96x96; this one is 96x40" "$bricks" \
  --size 64x64 --maps "$dir/small.npy" -o "$dir/out/x.png"
synth_error "x.jpg: cannot write" "$bricks" --size 64x64 -o "$dir/out/x.jpg"
synth_error "\-\-neighbourhood 4: give an odd size" "$bricks" --size 64x64 --neighbourhood 4 -o "$dir/out/x.png"
synth_error "\-\-jitter 3: give 0 to 1" "$bricks" --size 64x64 --jitter 3 -o "$dir/out/x.png"

# On a mesh (Turk 2001): coloured points with their graph, a PLY numpy can read; bad input.
ball=$examples/meshes/ball.obj
"$proctex" synth "$bricks" --mesh "$ball" --vertices 2000 --levels 3 --direction around-y --threads 2 -o "$dir/ball.ply" \
  2>"$dir/stderr" || fail "synth --mesh: $(cat "$dir/stderr")"
grep -q "ball.ply: 2000 points on .*ball.obj in 3 levels .*coherence on flattened neighbourhoods, per level [-0-9. ]*; colour histogram distance [0-9.]*; .* s in all" "$dir/stderr" ||
  fail "synth --mesh closing line: $(cat "$dir/stderr")"
"$python" - "$dir/ball.ply" <<'EOF2' || fail "the coloured points PLY"
import sys
data = open(sys.argv[1], "rb").read()
header = data[:data.index(b"end_header\n")].decode()
assert "element vertex 2000" in header, header
for p in ("property uchar red", "property uchar green", "property uchar blue", "element edge", "property int vertex1"):
    assert p in header, p
EOF2
"$proctex" synth "$bricks" --mesh "$ball" --vertices 640 --levels 2 --stages "$dir/stages" -o "$dir/staged.ply" \
  2>/dev/null || fail "synth --mesh --stages"
for f in level_1_160.ply level_1_160.png level_2_640.ply level_2_640.png; do
  [ -s "$dir/stages/$f" ] || fail "--stages wrote no $f: $(ls "$dir/stages" 2>&1)"
done
synth_error "\-\-stages shows the levels of a synthesis on a mesh" "$bricks" --size 64x64 --stages "$dir/out/s" \
  -o "$dir/out/x.png"
# The same bits on 1 and 2 threads, and on a scanned mesh with holes and thin ears.
"$proctex" synth "$bricks" --mesh "$ball" --vertices 2000 --levels 3 --direction around-y --threads 1 \
  -o "$dir/ball_1.ply" 2>/dev/null || fail "synth --mesh --threads 1"
cmp -s "$dir/ball.ply" "$dir/ball_1.ply" || fail "synth --mesh: 1 and 2 threads differ"
"$proctex" synth "$bricks" --mesh "$examples/meshes/bunny_res4.ply" --vertices 3000 --levels 3 -o "$dir/bunny.ply" \
  2>"$dir/stderr" || fail "synth on the scanned bunny: $(cat "$dir/stderr")"

# The points' colours reach a UV atlas and the renderer as one vector surface field. Each
# covered texel of the atlas is Turk's weighted sum of the points' colours (decoded from sRGB)
# at the texel's point on the mesh, worked out here independently (uv triangle, barycentric
# point, cubic weight over two spacings); --srgb stores the same encoded.
"$proctex" bake "$examples/textures/surface_colour.ptl" --mesh "$ball" --field "$dir/ball.ply:color" --size 128x64 \
  --gutter 0 -o "$dir/ball_atlas.npy" 2>/dev/null || fail "bake the synthesised colours into the ball's atlas"
"$proctex" bake "$examples/textures/surface_colour.ptl" --mesh "$ball" --field "$dir/ball.ply:color" --size 128x64 \
  --gutter 0 --srgb -o "$dir/ball_atlas_srgb.npy" 2>/dev/null || fail "bake --srgb"
"$python" - "$ball" "$dir/ball.ply" "$dir/ball_atlas.npy" "$dir/ball_atlas_srgb.npy" <<'EOF2' ||
import sys
import numpy as np
obj, ply, atlas, atlas_srgb = sys.argv[1:]
def decode(x): return np.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)
def encode(x): return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.clip(x, 0, 1) ** (1 / 2.4) - 0.055)
v, vt, faces = [], [], []
for line in open(obj):
    w = line.split()
    if w and w[0] == "v": v.append([float(x) for x in w[1:4]])
    if w and w[0] == "vt": vt.append([float(x) for x in w[1:3]])
    if w and w[0] == "f": faces.append([[int(i) - 1 for i in c.split("/")[:2]] for c in w[1:4]])
v, vt, faces = np.array(v), np.array(vt), np.array(faces)
data = open(ply, "rb").read()
end = data.index(b"end_header\n") + len(b"end_header\n")
header = data[:end].decode().split("\n")
types = {"float": "<f4", "uchar": "u1", "int": "<i4"}
elements = []  # (name, count, numpy dtype) in file order
for l in header:
    if l.startswith("element"): elements.append((l.split()[1], int(l.split()[2]), []))
    if l.startswith("property"): elements[-1][2].append((l.split()[2], types[l.split()[1]]))
offset, tables = end, {}
for name, count, fields in elements:
    tables[name] = np.frombuffer(data, np.dtype(fields), count, offset)
    offset += count * np.dtype(fields).itemsize
points = tables["vertex"]
pos = np.stack([points["x"], points["y"], points["z"]], axis=1).astype(np.float64)
rgb = decode(np.stack([points["red"], points["green"], points["blue"]], axis=1) / 255.0)
spacing = np.sqrt(points["area"].mean())  # as the PLY reader: the square root of the mean cell area
a = np.load(atlas)
h, w = a.shape[:2]
j, i = np.nonzero(a[..., 3] > 0)
uv = np.stack([(i + 0.5) / w, 1 - (j + 0.5) / h], axis=1)
t = vt[faces[:, :, 1]]  # triangles' uv corners
d = (t[:, 1, 1] - t[:, 2, 1]) * (t[:, 0, 0] - t[:, 2, 0]) + (t[:, 2, 0] - t[:, 1, 0]) * (t[:, 0, 1] - t[:, 2, 1])
keep = np.abs(d) > 1e-12
t, d, tri = t[keep], d[keep], faces[keep]
expected = []
for q in uv:
    b0 = ((t[:, 1, 1] - t[:, 2, 1]) * (q[0] - t[:, 2, 0]) + (t[:, 2, 0] - t[:, 1, 0]) * (q[1] - t[:, 2, 1])) / d
    b1 = ((t[:, 2, 1] - t[:, 0, 1]) * (q[0] - t[:, 2, 0]) + (t[:, 0, 0] - t[:, 2, 0]) * (q[1] - t[:, 2, 1])) / d
    b2 = 1 - b0 - b1
    k = np.argmax(np.minimum(np.minimum(b0, b1), b2))
    p = b0[k] * v[tri[k, 0, 0]] + b1[k] * v[tri[k, 1, 0]] + b2[k] * v[tri[k, 2, 0]]
    r = np.linalg.norm(pos - p, axis=1) / (2 * spacing)
    weight = np.where(r < 1, 1 - 3 * r**2 + 2 * r**3, 0)
    expected.append(weight @ rgb / weight.sum())
error = np.abs(a[j, i, :3] - np.array(expected))
assert len(uv) > 0.9 * w * h, len(uv)
assert error.max() < 1e-3, (error.max(), error.mean())
assert a[j, i, :3].std() > 0.02, "a flat atlas"  # the bricks' texture, not one colour
s = np.load(atlas_srgb)
assert np.abs(s[..., :3] - encode(a[..., :3])).max() < 1e-5 and (s[..., 3] == a[..., 3]).all()
EOF2
  fail "the baked atlas is not the points' colours"
"$proctex" render "$examples/textures/surface_colour.ptl" --object "$ball" --field "$dir/ball.ply:color" --size 64x64 \
  -o "$dir/ball.png" 2>/dev/null || fail "render the synthesised colours"
expect_error 2 "ball.ply:red: the surface field 'color' has 3 components, but 1 property is given" \
  render "$examples/textures/surface_colour.ptl" --object "$ball" --field "color=$dir/ball.ply:red" --size 8x8 \
  -o "$dir/out/x.png"
printf '[[key]]\nposition = [1, 0, 0]\ndirection = [0, 1, 0]\n' >"$dir/keys.toml"
"$proctex" synth "$bricks" --mesh "$ball" --vertices 1000 --levels 2 --direction "$dir/keys.toml" -o "$dir/keys.ply" \
  2>/dev/null || fail "synth --mesh --direction KEYS.toml"
printf '[[key]]\nposition = [1, 0]\n' >"$dir/bad_keys.toml"
synth_error "bad_keys.toml: key 1.position must be an array of 3 numbers" "$bricks" --mesh "$ball" \
  --vertices 1000 --direction "$dir/bad_keys.toml" -o "$dir/out/x.ply"
synth_error "x.png: on a mesh the output is the coloured points as a PLY file" "$bricks" --mesh "$ball" \
  -o "$dir/out/x.png"
synth_error "\-\-direction sideways: give along-x|y|z" "$bricks" --mesh "$ball" --direction sideways -o "$dir/out/x.ply"
synth_error "\-\-vertices 200 over 4 levels leaves 3 points" "$bricks" --mesh "$ball" --vertices 200 -o "$dir/out/x.ply"
synth_error "missing.obj" "$bricks" --mesh "$dir/missing.obj" -o "$dir/out/x.ply"
synth_error "marble.ptl: a direction field needs the texture to write" "$bricks" --mesh "$ball" \
  --direction "$examples/textures/marble.ptl" -o "$dir/out/x.ply"
# A direction texture that reads the geodesic distance and the curvature: it needs the sources,
# and with them (a point, or a region texture) the field turns where the distance passes 1.
printf 'in float geodesic;\nin float curvature;\nout vec3 direction;\nvoid main() { direction = geodesic < 1.0 ? vec3(curvature, 0.0, 0.0) : vec3(0.0, 1.0, 0.0); }\n' \
  >"$dir/geodesic_dir.ptl"
synth_error "the texture reads the geodesic distance; give its sources with --geodesic-from X,Y,Z" "$bricks" --mesh "$ball" \
  --vertices 1000 --levels 2 --direction "$dir/geodesic_dir.ptl" -o "$dir/out/x.ply"
synth_error "\-\-curvature-scale: expected a distance >= 0, got -1" "$bricks" --mesh "$ball" --curvature-scale -1 \
  --direction "$dir/geodesic_dir.ptl" -o "$dir/out/x.ply"
synth_error "\-\-curvature-scale and \-\-geodesic-from are for a \-\-direction texture on a mesh" "$bricks" --size 64x64 \
  --geodesic-from 0,1,0 -o "$dir/out/x.png"
"$proctex" synth "$bricks" --mesh "$ball" --vertices 1000 --levels 2 --direction "$dir/geodesic_dir.ptl" --geodesic-from 0,1,0 \
  -o "$dir/from_point.ply" 2>"$dir/stderr" || fail "synth --mesh with a geodesic direction texture: $(cat "$dir/stderr")"
printf 'varying vec3 P;\nvoid main() { gl_FragColor = vec4(vec3(step(0.99, P.y)), 1.0); }\n' >"$dir/pole.ptl"
"$proctex" synth "$bricks" --mesh "$ball" --vertices 1000 --levels 2 --direction "$dir/geodesic_dir.ptl" --geodesic-from "$dir/pole.ptl" \
  --curvature-scale 0.2 -o "$dir/from_region.ply" 2>"$dir/stderr" || fail "synth --mesh --geodesic-from REGION.ptl: $(cat "$dir/stderr")"
"$proctex" synth "$bricks" --mesh "$ball" --vertices 1000 --levels 2 --direction along-y -o "$dir/along_y.ply" 2>/dev/null
cmp -s "$dir/from_point.ply" "$dir/along_y.ply" && fail "the geodesic direction texture changed nothing"
synth_error "\-\-neighbourhood 4: give an odd size from 3 to 15 on a surface" "$bricks" --mesh "$ball" \
  --neighbourhood 4 -o "$dir/out/x.ply"
synth_error "give \-\-size WxH" "$bricks" -o "$dir/out/x.png"

[ "$failures" -eq 0 ] || exit 1
echo "synth: all checks passed"
