#!/usr/bin/env bash
# proctex bake, run-ir, check, info and ir from the outside: outputs, point values, IR round
# trips, and bad input (a message with the position, a non-zero exit, no output file).
set -u
proctex=$1
examples=$2
source "$(dirname "$0")/lib.sh"

brick_sets=(--set BrickColor=1,0.3,0.2 --set MortarColor=0.8,0.8,0.8 --set BrickSize=0.3,0.15 --set BrickPct=0.9,0.85)

# Each output format.
"$proctex" bake "$examples/brick.ptl" "${brick_sets[@]}" --size 64x32 -o "$dir/b.png" 2>/dev/null || fail "png"
head -c 8 "$dir/b.png" | od -An -tx1 | grep -q '89 50 4e 47' || fail "not a PNG"
"$proctex" bake "$examples/marble.ptl" --size 16x8 -o "$dir/m.npy" 2>/dev/null || fail "npy"
head -c 6 "$dir/m.npy" | grep -q NUMPY || fail "not .npy"
"$proctex" bake "$examples/cells.ptl" --size 16x16 --spp 3 -o "$dir/c.exr" 2>/dev/null || fail "exr"
# EXR compressions (image_test checks that each reads back): bad names and other formats are
# refused before any work.
for c in none rle zips piz; do
  "$proctex" bake "$examples/cells.ptl" --size 16x16 --spp 3 --compression $c -o "$dir/c_$c.exr" 2>/dev/null ||
    fail "exr --compression $c"
done
[ "$(stat -c %s "$dir/c_none.exr")" -gt "$(stat -c %s "$dir/c_piz.exr")" ] || fail "piz no smaller than none"
expect_error 2 "\-\-compression zstd: give zip|none|rle|zips|piz|pxr24|dwaa|dwab" \
  bake "$examples/cells.ptl" --size 8x8 --compression zstd -o "$dir/out/x.exr"
expect_error 2 "\-\-compression piz: applies to .exr output, not '$dir/out/x.png'" \
  bake "$examples/cells.ptl" --size 8x8 --compression piz -o "$dir/out/x.png"

# Points: the brick's colours, 9 significant digits. (0.1, 0.05) is brick, (0.28, 0.05) mortar.
out=$(printf '0.1 0.05 0\n0.28 0.05 0\n' | "$proctex" bake "$examples/brick.ptl" "${brick_sets[@]}" --points -)
[ "$out" = "$(printf '1 0.300000012 0.200000003 1\n0.800000012 0.800000012 0.800000012 1')" ] ||
  fail "brick points printed '$out'"
# Perlin's reference through the language.
cat >"$dir/n.ptl" <<'PTL'
varying vec3 P;
void main() { gl_FragColor = vec4(noise(P), 0.0, 0.0, 1.0); }
PTL
[ "$(echo '3.14 42 7' | "$proctex" bake "$dir/n.ptl" --points -)" = "0.13692005 0 0 1" ] ||
  fail "noise(3.14, 42, 7) through PTL"

# The IR: printed, then run without the front end, gives the same image bits.
"$proctex" ir "$examples/marble.ptl" >"$dir/marble.ir" || fail "ir"
grep -q '^param float Frequency' "$dir/marble.ir" || fail "ir lacks the Frequency parameter"
"$proctex" bake "$examples/marble.ptl" --size 32x32 -o "$dir/a.npy" 2>/dev/null || fail "bake for ir"
"$proctex" run-ir "$dir/marble.ir" --size 32x32 -o "$dir/b.npy" 2>/dev/null || fail "run-ir"
cmp -s "$dir/a.npy" "$dir/b.npy" || fail "run-ir gives other bits than bake"
"$proctex" ir --passes "$examples/brick.ptl" | grep -q '^; ---- after mark_uniform' || fail "ir --passes"

# check and info.
"$proctex" check "$examples/stars.ptl" >/dev/null || fail "check on a good texture"
"$proctex" info "$examples/brick2.ptl" | grep -q 'uniform:  vec2 BrickSize = 0.25,0.1' ||
  fail "info: $("$proctex" info "$examples/brick2.ptl")"
"$proctex" info --json "$examples/brick.ptl" | grep -q '"MCposition"\|"P"' || fail "info --json inputs"
"$proctex" info --json "$examples/water.ptl" | grep -q '"role": "normal"' || fail "info --json outputs"
# A surface field (a float input that is not built in) is listed among the inputs.
printf 'in float b;\nvarying vec3 P;\nvoid main() { gl_FragColor = vec4(b, P.x, 0.0, 1.0); }\n' >"$dir/f.ptl"
"$proctex" info "$dir/f.ptl" | grep -q 'inputs:   P, b (surface field)' || fail "info fields: $("$proctex" info "$dir/f.ptl")"
"$proctex" info --json "$dir/f.ptl" | tr -d ' \n' | grep -q '"fields":\["b"\]' || fail "info --json fields"
"$proctex" ir "$dir/f.ptl" | grep -q '^field %[0-9]*:f b$' || fail "ir lacks the field line"

# Bad programs: every error, with file:line:col, the source line and a caret; exit 1.
cat >"$dir/bad.ptl" <<'PTL'
varying vec3 P;
void main() {
    float a = posiiton.x;
    vec3 c = mix(vec3(1.0), 2);
    gl_FragColor = vec4(c, a)
}
PTL
expect_failure 1 "bad.ptl:3:15: error: 'posiiton' was not declared" check "$dir/bad.ptl"
grep -q "bad.ptl:4:" "$dir/stderr" || fail "second error not reported: $(cat "$dir/stderr")"
grep -q "bad.ptl:6:" "$dir/stderr" || fail "missing ';' not reported: $(cat "$dir/stderr")"
grep -q '^ *\^$' "$dir/stderr" || fail "no caret line"
expect_failure 1 "bad.ptl:3:15" bake "$dir/bad.ptl" --size 8x8 -o "$dir/out/x.png"
printf 'varying mat3 Q;\nvoid main() { gl_FragColor = vec4(Q[0], 1.0); }\n' >"$dir/q.ptl"
expect_failure 1 "unknown input 'Q'" check "$dir/q.ptl"
expect_failure 1 "cannot open" check "$dir/missing.ptl"

# An endless loop is a run-time error naming the line; no image is written.
cat >"$dir/loop.ptl" <<'PTL'
varying vec3 P;
void main() {
    float x = 0.0;
    while (x < 1.0) { x *= 2.0; }
    gl_FragColor = vec4(x);
}
PTL
expect_failure 2 "loop.ptl:4: error: loop ran more than 1000 iterations" \
  bake "$dir/loop.ptl" --size 8x8 --max-iterations 1000 -o "$dir/out/loop.png"

# Bad options.
expect_error 2 "no uniform 'BrickColour'.*BrickColor (vec3" bake "$examples/brick.ptl" --set BrickColour=1,0,0 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "'BrickSize' is a vec2 with 2 component(s), got 3" bake "$examples/brick.ptl" --set BrickSize=1,2,3 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "'abc' is not a number" bake "$examples/brick.ptl" --set BrickSize=abc --size 8x8 -o "$dir/out/x.png"
expect_error 2 "expected NAME=VALUE" bake "$examples/brick.ptl" --set BrickSize --size 8x8 -o "$dir/out/x.png"
expect_error 2 "--spp 0" bake "$examples/marble.ptl" --spp 0 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "--size" bake "$examples/marble.ptl" --size 8by8 -o "$dir/out/x.png"
expect_error 2 "--region" bake "$examples/marble.ptl" --region 0,0,1 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "give -o OUTPUT or --points" bake "$examples/marble.ptl" --size 8x8
expect_error 2 "unknown extension\|extension" bake "$examples/marble.ptl" --size 8x8 -o "$dir/out/x.bmpx"
expect_error 2 "must end in .ir" run-ir "$examples/marble.ptl" --size 8x8 -o "$dir/out/x.png"
printf '%%0:f = fsqrt %%1\n' >"$dir/bad.ir"
expect_failure 1 "bad.ir:1:8: error: unknown op 'fsqrt'" run-ir "$dir/bad.ir" --size 8x8 -o "$dir/out/x.png"
printf '1 2\n' >"$dir/p.txt"
expect_error 2 "p.txt:1: expected 3 coordinates" bake "$examples/marble.ptl" --points "$dir/p.txt"

# bake --mesh: into a mesh's UV atlas (a square whose uv fill the left half of the atlas).
cat >"$dir/quad.obj" <<'OBJ'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 0.5 0
vt 0.5 1
vt 0 1
f 1/1 2/2 3/3
f 1/1 3/3 4/4
OBJ
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$dir/nouv.obj"
png_size() { od -An -tx1 -j16 -N8 "$1" | tr -d ' \n'; }
"$proctex" bake "$examples/marble.ptl" --mesh "$dir/quad.obj" --size 64x32 --gutter 2 -o "$dir/atlas.png" \
  2>"$dir/stderr" || fail "bake --mesh: $(cat "$dir/stderr")"
[ "$(png_size "$dir/atlas.png")" = "0000004000000020" ] || fail "atlas PNG size $(png_size "$dir/atlas.png"), want 64x32"
[ "$(od -An -tu1 -j25 -N1 "$dir/atlas.png" | tr -d ' ')" = 6 ] || fail "atlas PNG is not RGBA"
grep -q "atlas of .*quad.obj (2 triangles, 50.0% of texels covered)" "$dir/stderr" || fail "bake --mesh said: $(cat "$dir/stderr")"
"$proctex" bake "$examples/marble.ptl" --mesh "$dir/quad.obj" --size 16x16 --spp 2 --set Frequency=5 -o "$dir/atlas.exr" \
  2>/dev/null || fail "bake --mesh to EXR"
# The left half is the mesh, the next 2 columns its gutter (opaque), the rest alpha 0.
"$proctex" bake "$examples/marble.ptl" --mesh "$dir/quad.obj" --size 16x4 --gutter 2 -o "$dir/atlas.npy" 2>/dev/null ||
  fail "bake --mesh to .npy"
/usr/bin/python3 - "$dir/atlas.npy" <<'PY' || fail "atlas alpha: not 1 on the mesh and its gutter, 0 beyond"
import sys
import numpy as np
a = np.load(sys.argv[1])[:, :, 3]
sys.exit(0 if a.shape == (4, 16) and (a[:, :10] == 1).all() and (a[:, 10:] == 0).all() else 1)
PY
expect_error 2 "nouv.obj: the mesh has no texture coordinates (uv); bake --mesh needs a UV atlas" \
  bake "$examples/marble.ptl" --mesh "$dir/nouv.obj" --size 16x16 -o "$dir/out/x.png"
expect_error 2 "missing.obj" bake "$examples/marble.ptl" --mesh "$dir/missing.obj" --size 16x16 -o "$dir/out/x.png"
expect_error 2 "^proctex: error: --size .20000x20000.: width and height must be" bake "$examples/marble.ptl" --mesh "$dir/quad.obj" --size 20000x20000 -o "$dir/out/x.png"
expect_error 2 "--spp 0" bake "$examples/marble.ptl" --mesh "$dir/quad.obj" --spp 0 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "--gutter -1" bake "$examples/marble.ptl" --mesh "$dir/quad.obj" --gutter -1 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "--gutter.*--mesh" bake "$examples/marble.ptl" --gutter 2 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "--region.*--mesh\|--mesh.*--region" bake "$examples/marble.ptl" --mesh "$dir/quad.obj" --region 0,0,2,2 -o "$dir/out/x.png"

# Pasted shaders: the tools' uniforms from --time, --frame and --mouse; bad values are errors.
pasted=$(cd "$examples/../shaders" && pwd)
cat >"$dir/clock.frag" <<'EOF2'
uniform vec2 u_resolution;
uniform vec2 u_mouse;
uniform float u_time;
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(u_time, float(iFrame), u_mouse.x + iMouse.w, iResolution.x + u_resolution.y);
}
EOF2
"$proctex" bake "$dir/clock.frag" --size 6x4 --time 2.5 --frame 7 --mouse 3,1 -o "$dir/clock.npy" 2>/dev/null \
  || fail "a shader with the tools' uniforms does not bake"
/usr/bin/python3 - "$dir/clock.npy" <<'PY' || fail "the tools' uniforms are not bound from --time, --frame, --mouse and --size"
import sys
import numpy as np
a = np.load(sys.argv[1])
sys.exit(0 if a.shape == (4, 6, 4) and np.allclose(a, [2.5, 7, 4, 10]) else 1)
PY
"$proctex" bake "$dir/clock.frag" --size 6x4 --time 2.5 --set u_time=9 -o "$dir/clock.npy" 2>/dev/null
/usr/bin/python3 -c "import numpy as np, sys; sys.exit(0 if np.load(sys.argv[1])[0, 0, 0] == 9 else 1)" "$dir/clock.npy" \
  || fail "--set does not win over a bound uniform"
expect_error 2 "--mouse 'a,b'" bake "$pasted/bos_shapes.frag" --mouse a,b --size 8x8 -o "$dir/out/x.png"
expect_error 2 "--frame -1: must not be negative" bake "$pasted/bos_shapes.frag" --frame -1 --size 8x8 -o "$dir/out/x.png"
expect_error 2 "--frame -2: must not be negative" render "$pasted/shadertoy_plasma.glsl" --frame -2 --size 8x8 -o "$dir/out/x.png"
"$proctex" render "$pasted/shadertoy_plasma.glsl" --object sphere --size 16x12 --time 1 -o "$dir/plasma.png" 2>/dev/null \
  || fail "a Shadertoy shader does not render on an object"

# Image textures: a 64x64 one-texel checkerboard sampled with texture() over 8x8 pixels is
# mipmapped to its mean (0.5 in linear light, from 0 and 1), and without mipmaps (textureLod 0)
# every pixel is black or white; errors name the sampler and its line.
/usr/bin/python3 - "$dir/checker.png" <<'PY'
import sys
import numpy as np
from PIL import Image
y, x = np.mgrid[0:64, 0:64]
Image.fromarray((((x + y) % 2) * 255).astype(np.uint8)).save(sys.argv[1])
PY
cat >"$dir/sampled.ptl" <<'EOF2'
uniform sampler2D image;
uniform float Lod = -1.0;
void main() {
  vec2 uv = (floor(gl_FragCoord.xy) * 8.0 + 0.5) / 64.0;  // texel centres, 8 texels per pixel
  gl_FragColor = Lod < 0.0 ? texture(image, uv) : textureLod(image, uv, Lod);
}
EOF2
"$proctex" bake "$dir/sampled.ptl" --size 8x8 --set image="$dir/checker.png" -o "$dir/mip.npy" 2>/dev/null || fail "bake with an image texture"
"$proctex" bake "$dir/sampled.ptl" --size 8x8 --set image="$dir/checker.png" --set Lod=0 -o "$dir/nomip.npy" 2>/dev/null
/usr/bin/python3 - "$dir/mip.npy" "$dir/nomip.npy" <<'PY' || fail "image textures are not mipmapped (or textureLod 0 is)"
import sys
import numpy as np
mip, nomip = np.load(sys.argv[1])[..., :3], np.load(sys.argv[2])[..., :3]
assert np.allclose(mip, 0.5, atol=1e-4), mip.min()
assert set(np.unique(nomip.round(4))) <= {0.0, 1.0}, np.unique(nomip)
PY
expect_error 2 "sampler2D 'image' (line 1) has no image: give one with --set image=IMAGE" bake "$dir/sampled.ptl" --size 8x8 -o "$dir/out/x.png"
expect_error 2 "missing.png: no such file (sampler2D 'image', line 1)" bake "$dir/sampled.ptl" --set image="$dir/missing.png" --size 8x8 -o "$dir/out/x.png"
expect_error 2 "'x.png' is not a number" bake "$dir/sampled.ptl" --set Lod=x.png --size 8x8 -o "$dir/out/x.png"
printf 'uniform sampler2D a = 1.0;\nvoid f(sampler2D s) {}\nvoid main() { sampler2D b; gl_FragColor = vec4(1.0); }\n' >"$dir/badsampler.ptl"
expect_failure 1 "1:19: error: 'a': a sampler2D is declared only as" check "$dir/badsampler.ptl"
expect_failure 1 "2:18: error: parameter 's': PTL does not pass samplers to functions" check "$dir/badsampler.ptl"
"$proctex" glsl "$dir/sampled.ptl" >"$dir/sampled.frag" 2>&1 || fail "proctex glsl of an image texture: $(cat "$dir/sampled.frag")"
grep -q "^uniform sampler2D image;" "$dir/sampled.frag" && grep -q "texture(image, vec2(" "$dir/sampled.frag" \
  && grep -q "textureLod(image, vec2(" "$dir/sampled.frag" || fail "the GLSL does not sample the image: $(cat "$dir/sampled.frag")"
expect_failure 1 "Shadertoy binds images only as iChannel0 to iChannel3" glsl "$dir/sampled.ptl" --target shadertoy

# Tiled textures: maketx's texture bakes exactly as its source read whole, whatever the tile
# cache's capacity; its errors name what is wrong, and a failed conversion leaves no file.
"$proctex" bake "$dir/sampled.ptl" --size 8x8 --set image="$dir/checker.png" --set Lod=0.6 -o "$dir/whole.npy" 2>/dev/null
"$proctex" maketx "$dir/checker.png" -o "$dir/checker_tx.exr" --tile 16 >"$dir/maketx.txt" 2>&1 || fail "maketx: $(cat "$dir/maketx.txt")"
grep -q "checker_tx.exr: 64x64, 7 levels, 16x16 tiles" "$dir/maketx.txt" || fail "maketx's summary: $(cat "$dir/maketx.txt")"
PROCTEX_TEXTURE_CACHE_MB=0.01 "$proctex" bake "$dir/sampled.ptl" --size 8x8 --set image="$dir/checker_tx.exr" --set Lod=0.6 -o "$dir/tiled.npy" 2>/dev/null \
  || fail "bake with a tiled texture"
cmp -s "$dir/whole.npy" "$dir/tiled.npy" || fail "the tiled texture bakes differently from its source"
PROCTEX_TEXTURE_CACHE_MB=lots expect_error 2 "PROCTEX_TEXTURE_CACHE_MB: expected a positive number of MiB, got 'lots'" \
  bake "$dir/sampled.ptl" --size 8x8 --set image="$dir/checker_tx.exr" -o "$dir/out/x.png"
expect_error 2 "out.png: a tiled texture is an .exr file" maketx "$dir/checker.png" -o "$dir/out.png"
expect_error 2 "missing.png: no such file" maketx "$dir/missing.png" -o "$dir/out/m.exr"
expect_error 2 "--tile: expected 8 to 1024 texels, got 4" maketx "$dir/checker.png" -o "$dir/out/t.exr" --tile 4
[ ! -e "$dir/out/t.exr" ] && [ ! -e "$dir/out/m.exr" ] || fail "a failed maketx left a file"

# An image past what is read whole (70000 texels wide: over 65536 a side) is refused with the
# way out, and maketx converts it by bands into a texture that bakes.
/usr/bin/python3 -c "
import sys, numpy as np
from PIL import Image
Image.fromarray((np.arange(70000)[None, :].repeat(4, 0) % 256).astype(np.uint8)).save(sys.argv[1])" "$dir/wide.png"
expect_error 2 "wide.png: cannot read image: the image is 70000x4, too large to read; make it a tiled texture, read a tile at a time: proctex maketx" \
  bake "$dir/sampled.ptl" --size 8x8 --set image="$dir/wide.png" -o "$dir/out/x.png"
"$proctex" maketx "$dir/wide.png" -o "$dir/wide_tx.exr" >"$dir/maketx.txt" 2>&1 && grep -q "70000x4, 17 levels" "$dir/maketx.txt" \
  || fail "maketx of an image too large to read whole: $(cat "$dir/maketx.txt")"
"$proctex" bake "$dir/sampled.ptl" --size 8x8 --set image="$dir/wide_tx.exr" -o "$dir/wide.npy" 2>/dev/null || fail "bake with the wide tiled texture"

# Debugging: --show bakes a variable as a texture that outputs it would; --trace lists the
# statements one point runs through, with their values.
marble="$examples/marble.ptl"
"$proctex" bake "$marble" --size 16x16 -o "$dir/colour.npy" 2>/dev/null
"$proctex" bake "$marble" --size 16x16 --show color -o "$dir/show_colour.npy" >"$dir/show.txt" 2>&1 || fail "--show color: $(cat "$dir/show.txt")"
grep -q "^color: vec3 when main returns, x in \[" "$dir/show.txt" || fail "--show's summary: $(cat "$dir/show.txt")"
sed 's/gl_FragColor = vec4(color, 1.0);/gl_FragColor = vec4(t, m, t, 1.0);/' "$marble" >"$dir/outputs_t.ptl"
"$proctex" bake "$dir/outputs_t.ptl" --size 16x16 -o "$dir/t.npy" 2>/dev/null
"$proctex" bake "$marble" --size 16x16 --show t -o "$dir/show_t.npy" >/dev/null 2>&1
"$proctex" bake "$marble" --size 16x16 --show m@19 -o "$dir/show_m.npy" >/dev/null 2>&1
/usr/bin/python3 - "$dir" <<'PY' || fail "--show differs from a texture that outputs the value"
import sys, numpy as np
d = sys.argv[1]
colour, shown = np.load(d + "/colour.npy"), np.load(d + "/show_colour.npy")
assert shown.shape == (16, 16, 3) and np.array_equal(shown, colour[..., :3]), "color"
t = np.load(d + "/t.npy")
assert np.array_equal(np.load(d + "/show_t.npy"), t[..., 0]), "t"  # one channel: (h, w)
assert np.array_equal(np.load(d + "/show_m.npy"), t[..., 1]), "m@19"
PY
"$proctex" bake "$marble" --size 16x16 --show "t * 2.0" -o "$dir/show.png" >"$dir/show.txt" 2>&1 \
  && grep -q "range \[.*false colour" "$dir/show.txt" || fail "--show of an expression to PNG: $(cat "$dir/show.txt")"
expect_failure 1 "marble.ptl:18:56: error: 'nothere' was not declared" bake "$marble" --show nothere@18 -o "$dir/out/x.png"
expect_error 2 "--show t@16: line 16 has no code" bake "$marble" --show t@16 -o "$dir/out/x.png"
expect_error 2 "--show t@9: line 9 is not inside a function" bake "$marble" --show t@9 -o "$dir/out/x.png"
expect_error 2 "--show t@99: the texture has only 25 lines" bake "$marble" --show t@99 -o "$dir/out/x.png"
# In a mesh's atlas (two bakes of colours): the curvature input's value equals the atlas of a
# texture that outputs it, and a scalar's PNG is false colour with its range.
printf 'in float curvature;\nvarying vec3 P;\nvoid main() {\n  float k = curvature * 2.0;\n  vec4 c = vec4(k, P.y, 0.5, P.x);\n  gl_FragColor = vec4(c.xyz, 1.0);\n}\n' \
  >"$dir/mesh_show.ptl"
sed 's/gl_FragColor = vec4(c.xyz, 1.0);/gl_FragColor = c;/' "$dir/mesh_show.ptl" >"$dir/mesh_c.ptl"
"$proctex" bake "$dir/mesh_c.ptl" --mesh "$examples/../meshes/ball.obj" --size 64x32 --gutter 0 -o "$dir/mesh_c.npy" 2>/dev/null
"$proctex" bake "$dir/mesh_show.ptl" --mesh "$examples/../meshes/ball.obj" --size 64x32 --gutter 0 --show c -o "$dir/mesh_show.npy" \
  >"$dir/show.txt" 2>&1 || fail "--show with --mesh: $(cat "$dir/show.txt")"
grep -q "^c: vec4 when main returns, x in \[1.9.*texels outside the charts (transparent)" "$dir/show.txt" || fail "--show --mesh's summary: $(cat "$dir/show.txt")"
"$proctex" bake "$dir/mesh_show.ptl" --mesh "$examples/../meshes/ball.obj" --size 64x32 --show k@4 -o "$dir/mesh_k.png" \
  >"$dir/show.txt" 2>&1 && grep -q "^k: float at the end of line 4, range \[1.99" "$dir/show.txt" || fail "--show k@4 --mesh: $(cat "$dir/show.txt")"
/usr/bin/python3 - "$dir" <<'PY' || fail "--show with --mesh differs from the atlas of a texture that outputs the value"
import sys, numpy as np
d = sys.argv[1]
atlas, shown = np.load(d + "/mesh_c.npy"), np.load(d + "/mesh_show.npy")
inside = atlas[..., 3] > 0
assert shown.shape == (32, 64, 4) and inside.sum() > 500, (shown.shape, inside.sum())  # alpha = P.x > 0
assert np.array_equal(shown[inside], atlas[inside]), np.abs(shown[inside] - atlas[inside]).max()
PY
# A pasted Shadertoy shader: its mainImage is wrapped as main is; the values equal a shader
# that outputs them.
printf 'void mainImage(out vec4 c, in vec2 f) {\n  vec2 q = f / iResolution.xy;\n  float r = length(q - 0.5);\n  c = vec4(vec3(r), 1.0);\n}\n' \
  >"$dir/toy.glsl"
"$proctex" bake "$dir/toy.glsl" --size 8x8 -o "$dir/toy.npy" 2>/dev/null
"$proctex" bake "$dir/toy.glsl" --size 8x8 --show r -o "$dir/toy_r.npy" >/dev/null 2>&1 || fail "--show in a mainImage"
"$proctex" bake "$dir/toy.glsl" --size 8x8 --show q@2 -o "$dir/toy_q.npy" >/dev/null 2>&1 || fail "--show q@2 in a mainImage"
/usr/bin/python3 - "$dir" <<'PY' || fail "--show in a mainImage differs from its output"
import sys, numpy as np
d = sys.argv[1]
toy, r, q = np.load(d + "/toy.npy"), np.load(d + "/toy_r.npy"), np.load(d + "/toy_q.npy")
assert np.array_equal(r, toy[..., 0]), "r"
assert q.shape == (8, 8, 2) and abs(q[7, 0, 0] - 0.5 / 8) < 1e-6 and abs(q[7, 0, 1] - 0.5 / 8) < 1e-6, q[7, 0]
PY
cat >"$dir/loop.ptl" <<'EOF2'
varying vec3 P;
uniform int Octaves = 3;
void main() {
  float sum = 0.0;
  float amp = 0.5;
  for (int i = 0; i < Octaves; i++) {
    sum += amp * noise(P * float(i + 1));
    amp *= 0.5;
  }
  vec3 c = vec3(sum);
  if (sum > 0.0) {
    c.r = 1.0;
  } else {
    c.g = 1.0;
  }
  gl_FragColor = vec4(c, 1.0);
}
EOF2
echo "0.3 0.7 0.1" | "$proctex" bake "$dir/loop.ptl" --points - --trace >"$dir/trace.txt" 2>&1 || fail "--trace: $(cat "$dir/trace.txt")"
echo "0.3 0.7 0.1" | "$proctex" bake "$dir/loop.ptl" --points - >"$dir/point.txt"
/usr/bin/python3 - "$dir/trace.txt" "$dir/point.txt" <<'PY' || fail "the trace: $(cat "$dir/trace.txt")"
import re, sys
lines = open(sys.argv[1]).read().splitlines()
steps = [re.match(r"\s*(\d+) \| (.*?)\s{2,}(\S.*)$", l) for l in lines[1:-1]]
assert all(steps), lines
numbers = [int(m.group(1)) for m in steps]
assert numbers == [6, 7, 8] * 3 + [6, 11, 14], numbers           # three iterations, then the else branch
assert steps[9].group(3) == "-> false" and steps[10].group(3) == "-> false", lines
amps = [m.group(3) for m in steps if m.group(1) == "8"]
assert amps == ["amp = 0.25", "amp = 0.125", "amp = 0.0625"], amps
final_sum = float([m.group(3) for m in steps if m.group(1) == "7"][-1].split("= ")[1])
colour = [float(v) for v in lines[-1].split()[1:]]
point = [float(v) for v in open(sys.argv[2]).read().split()]
assert abs(colour[0] - final_sum) < 1e-6 and all(abs(a - b) < 1e-6 for a, b in zip(colour, point)), (colour, point, final_sum)
PY
expect_error 2 "--trace follows one point" bake "$dir/loop.ptl" --trace -o "$dir/out/x.png"

# The curvature and geodesic inputs in an atlas bake: on the unit UV sphere (its seam welded),
# curvature 1 within 1% and the distance from the north pole acos(y) within 2% of pi (1.0% found).
cat >"$dir/atlas_inputs.ptl" <<'EOF2'
in float geodesic;
in float curvature;
varying vec3 P;
void main() { gl_FragColor = vec4(geodesic, curvature, P.y, 1.0); }
EOF2
ball="$examples/../meshes/ball.obj"
"$proctex" bake "$dir/atlas_inputs.ptl" --mesh "$ball" --geodesic-from 0,1,0 --size 128x64 --gutter 0 -o "$dir/atlas_inputs.npy" 2>/dev/null \
  || fail "bake --mesh with the curvature and geodesic inputs"
/usr/bin/python3 - "$dir/atlas_inputs.npy" <<'PY' || fail "the atlas's curvature or geodesic distance is off"
import sys, numpy as np
a = np.load(sys.argv[1]); m = a[..., 3] > 0.5
g, c, y = a[..., 0][m], a[..., 1][m], a[..., 2][m]
assert m.sum() > 5000 and np.abs(c - 1).max() < 0.01, (m.sum(), c.min(), c.max())
assert np.abs(g - np.arccos(np.clip(y, -1, 1))).max() < 0.02 * np.pi, np.abs(g - np.arccos(np.clip(y, -1, 1))).max()
PY
expect_error 2 "the texture reads the geodesic distance; give its sources with --geodesic-from X,Y,Z" \
  bake "$dir/atlas_inputs.ptl" --mesh "$ball" --size 16x8 -o "$dir/out/x.png"

# From a region a texture marks: the cap within 0.53 rad of the north pole, whose last ring of
# the ball's vertices (24 rings) is at pi/6; acos(y) - pi/6 outside, 0 inside.
printf 'varying vec3 P;\nvoid main() { gl_FragColor = vec4(vec3(step(0.8628070, P.y)), 1.0); }\n' >"$dir/cap.ptl"
"$proctex" bake "$dir/atlas_inputs.ptl" --mesh "$ball" --geodesic-from "$dir/cap.ptl" --size 128x64 --gutter 0 \
  -o "$dir/atlas_region.npy" 2>/dev/null || fail "bake --mesh with --geodesic-from a region texture"
/usr/bin/python3 - "$dir/atlas_region.npy" <<'PY' || fail "the distance from the region is off"
import sys, numpy as np
a = np.load(sys.argv[1]); m = a[..., 3] > 0.5
g, y = a[..., 0][m], a[..., 2][m]
exact = np.maximum(0, np.arccos(np.clip(y, -1, 1)) - np.pi / 6)
assert np.abs(g - exact).max() < 0.02 * np.pi, np.abs(g - exact).max()
assert (g[y > 0.9] == 0).all()
PY
printf 'void main() { gl_FragColor = vec4(0.0); }\n' >"$dir/nowhere.ptl"
printf 'in float geodesic_dir;\nvoid main() { gl_FragColor = vec4(geodesic_dir); }\n' >"$dir/dir_float.ptl"
expect_error 2 "the texture's input 'geodesic_dir' is a vec3, the direction away from the sources (in vec3 geodesic_dir;)" \
  bake "$dir/dir_float.ptl" --mesh "$ball" --geodesic-from 0,1,0 --size 16x8 -o "$dir/out/x.png"
expect_error 2 "the geodesic distance has no source on the surface (the region textures mark no vertex)" \
  bake "$dir/atlas_inputs.ptl" --mesh "$ball" --geodesic-from "$dir/nowhere.ptl" --size 16x8 -o "$dir/out/x.png"
expect_error 2 "--geodesic-from $dir/missing.ptl: region texture not found" \
  bake "$dir/atlas_inputs.ptl" --mesh "$ball" --geodesic-from "$dir/missing.ptl" --size 16x8 -o "$dir/out/x.png"
printf 'in float curvature;\nvoid main() { gl_FragColor = vec4(curvature); }\n' >"$dir/region_reads.ptl"
expect_error 2 "a region texture is given by P and N only, but it reads the surface input 'curvature'" \
  bake "$dir/atlas_inputs.ptl" --mesh "$ball" --geodesic-from "$dir/region_reads.ptl" --size 16x8 -o "$dir/out/x.png"
printf 'void main() { gl_FragColor = vec4(nope); }\n' >"$dir/region_bad.ptl"
expect_failure 2 "region_bad.ptl: the region texture does not compile" \
  bake "$dir/atlas_inputs.ptl" --mesh "$ball" --geodesic-from "$dir/region_bad.ptl" --size 16x8 -o "$dir/out/x.png"

# Shadertoy's iChannelResolution follows the images bound to the channels (0 where none is).
cat >"$dir/channels.glsl" <<'EOF2'
void mainImage(out vec4 c, in vec2 f) {
  c = vec4(iChannelResolution[0].xy, iChannelResolution[1].x, iChannelResolution[0].z) + 0.0 * texture(iChannel0, f).r;
}
EOF2
"$proctex" bake "$dir/channels.glsl" --size 1x1 --set iChannel0="$dir/checker_tx.exr" -o "$dir/channels.npy" 2>/dev/null || fail "bake reading iChannelResolution"
/usr/bin/python3 -c "import numpy as np, sys; v = np.load(sys.argv[1])[0, 0]; assert list(v) == [64, 64, 0, 1], v" "$dir/channels.npy" \
  || fail "iChannelResolution does not follow the bound images"

[ "$failures" -eq 0 ] && echo "ptl cli: all passed"
exit $((failures > 0))
