#!/usr/bin/env bash
# proctex render from the outside: every built-in object, .exr, AOVs, frames, a mesh file, the
# example scenes, the same bits on any number of threads, and bad input (a one-line message
# naming the option or file, exit 2, no output file).
set -u
proctex=$(realpath "$1")  # absolute: the checks run in folders of their own
examples=$(realpath "$2")  # the repository's examples/ folder
source "$(dirname "$0")/lib.sh"
root=$dir
tex="$examples/textures/marble.ptl"

# The images are tiny, so starting proctex is most of the time: the checks run as background
# jobs, at most $parallel at a time, each in its own folder (lib.sh's helpers keep their files in
# $dir, and the commands below write relative to the job's folder). Each job's FAIL lines are
# collected at the end.
parallel=2
started=0
spawn() {
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n; done
  started=$((started + 1))
  local job="$root/job$started"
  mkdir -p "$job"
  (cd "$job" && dir=$job && "$@") >"$job/report" 2>&1 </dev/null &
}

is_png() { head -c 8 "$1" 2>/dev/null | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'; }
is_exr() { head -c 4 "$1" 2>/dev/null | od -An -tx1 | grep -q '76 2f 31 01'; }
# final_line LOG OUT SIZE SPP: the last line of a render's stderr, "OUT: WxH, N spp, S s, R Mrays/s".
final_line() {
  tail -n 1 "$1" | grep -q "^$2: $3, $4 spp, [0-9.]* s, [0-9.]* Mrays/s$" ||
    fail "$2: final line: $(tail -n 1 "$1")"
}
# Whether two .exr files hold the same bytes but for the time they were written: OpenImageIO puts
# the date and time, to the second, in every header's capDate attribute.
same_exr() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sys
def without_date(path):
    data = open(path, 'rb').read()
    at = data.find(b'capDate\0string\0')
    if at >= 0:
        start = at + len(b'capDate\0string\0')
        size = int.from_bytes(data[start:start + 4], 'little')
        data = data[:start] + data[start + 4 + size:]
    return data
sys.exit(0 if without_date(sys.argv[1]) == without_date(sys.argv[2]) else 1)
PY
} 2>/dev/null

# Each built-in object, as a PNG, with the final line. render_object SHAPE SPP [OPTIONS...].
render_object() {
  local shape=$1 spp=$2
  shift 2
  "$proctex" render "$tex" --object "$shape" --size 32x32 "$@" -o "$shape.png" 2>log ||
    { fail "--object $shape: $(cat log)"; return; }
  is_png "$shape.png" || fail "--object $shape: not a PNG"
  final_line log "$shape.png" 32x32 "$spp"
}
for shape in torus sphere plane vase box; do spawn render_object "$shape" 1; done
spawn render_object cylinder 4 --spp 2 --filter box  # --spp N: N x N samples per pixel

# AOVs: OUT_NAME.exr beside OUT, whatever OUT's format.
aovs() {
  "$proctex" render "$tex" --object sphere --size 24x16 --aov normal,depth,albedo -o a.png 2>log ||
    { fail "--aov: $(cat log)"; return; }
  is_png a.png || fail "--aov: a.png is not a PNG"
  local name
  for name in normal depth albedo; do is_exr "a_$name.exr" || fail "--aov: no a_$name.exr"; done
  local written=(a*)
  [ "${#written[@]}" -eq 4 ] || fail "--aov wrote ${written[*]}"
}
spawn aovs

# Frames A to B-1 of a turntable: OUT_NNNN.ext, each with its line; the camera moves.
frames() {
  "$proctex" render "$tex" --object box --size 16x16 --frames 0:3 -o f.png 2>log || { fail "--frames: $(cat log)"; return; }
  local n
  for n in 0000 0001 0002; do
    is_png "f_$n.png" || fail "--frames 0:3: no f_$n.png"
    grep -q "^f_$n.png: 16x16, 1 spp, " log || fail "--frames 0:3: no line for f_$n.png: $(cat log)"
  done
  if [ -e f.png ] || [ -e f_0003.png ]; then fail "--frames 0:3 wrote $(echo f*)"; fi
  cmp -s f_0000.png f_0001.png && fail "--frames: the camera does not turn"
}
spawn frames

# A mesh file, fitted to the frame.
mesh() {
  cat >tetra.obj <<'OBJ'
v -1 -0.8 -0.6
v 1 -0.8 -0.6
v 0 -0.8 1.1
v 0 0.9 0
vt 0 0
vt 1 0
vt 0.5 1
f 1/1 3/2 2/3
f 1/1 2/2 4/3
f 2/1 3/2 4/3
f 3/1 1/2 4/3
OBJ
  "$proctex" render "$tex" --object tetra.obj --size 32x32 -o m.png 2>log || { fail "mesh: $(cat log)"; return; }
  is_png m.png || fail "mesh: not a PNG"
  final_line log m.png 32x32 1
}
spawn mesh

# An example scene, at a small size: deformations, a lathe (vase_and_sphere.toml is below).
scene() {
  local name
  name=$(basename "$1" .toml)
  "$proctex" render "$1" --size 32x24 -o "$name.png" 2>log || { fail "$1: $(cat log)"; return; }
  is_png "$name.png" || fail "$1: not a PNG"
  final_line log "$name.png" 32x24 "[0-9]*"
}
spawn scene "$examples/scenes/twisted_column.toml"

# .exr output, and the same bits on any number of threads (reflections, a textured sky, the
# Mitchell filter, tiles cut by the image's edge).
threads() {
  local s="$examples/scenes/vase_and_sphere.toml"
  "$proctex" render "$s" --size 40x24 --threads 1 -o t1.exr 2>log || { fail "--threads 1: $(cat log)"; return; }
  is_exr t1.exr || fail "t1.exr is not an EXR file"
  final_line log t1.exr 40x24 4
  "$proctex" render "$s" --size 40x24 --threads 2 -o t2.exr 2>/dev/null || fail "--threads 2"
  same_exr t1.exr t2.exr || fail "--threads 1 and 2 give different bits"
  head -c -1 t1.exr >cut.exr
  same_exr t1.exr cut.exr && fail "same_exr sees no difference"
}
spawn threads

# Bad input: one line naming what is wrong, exit 2, nothing written. The commands write to
# out/ in their job's folder; the files they read are in $root.
o=out/x.png
printf 'this is not a mesh\n' >"$root/garbage.obj"
printf 'this is not a mesh either\n' >"$root/garbage.ply"
printf 'in vec3 P;\nvoid main() { gl_FragColor = vec4(P.x +); }\n' >"$root/bad.ptl"
printf '[camera]\nfov = 40\npositon = [0, 1, -3]\n\n[[objects]]\nshape = "sphere"\n' >"$root/key.toml"
printf '[[objects]]\nshape = "sphere"\nradius = "big"\n' >"$root/type.toml"
printf '[[objects]]\nshape = "sphere"\ntexture = "nosuch.ptl"\n' >"$root/texture.toml"

spawn expect_error 2 "--object teapot: neither a shape (torus, sphere, plane, vase, box, cylinder) nor an existing mesh file" \
  render "$tex" --object teapot -o $o
spawn expect_error 2 "--object $root/nosuch.obj: neither a shape .* nor an existing mesh file" \
  render "$tex" --object "$root/nosuch.obj" -o $o
spawn expect_error 2 "garbage.obj: the file has no triangles" render "$tex" --object "$root/garbage.obj" -o $o
spawn expect_error 2 "garbage.ply: cannot read the mesh: Invalid .ply file" \
  render "$tex" --object "$root/garbage.ply" -o $o
# A texture that does not compile: the compiler's message with its position, after a line that
# names the object. (On a sphere: the torus's fine mesh is made before the texture is compiled.)
spawn expect_failure 1 "bad.ptl:2:40: error: expected an expression" render "$root/bad.ptl" --object sphere -o $o
spawn expect_error 2 "--set Nope=1: the texture has no uniform 'Nope'; its uniforms are Frequency" \
  render "$tex" --object sphere --set Nope=1 -o $o
spawn expect_error 2 "--size '12y5': expected WIDTHxHEIGHT" render "$tex" --size 12y5 -o $o
spawn expect_error 2 "--spp 100: must be 1 to 64" render "$tex" --spp 100 -o $o
spawn expect_error 2 "--spp 0: must be 1 to 64" render "$tex" --spp 0 -o $o
spawn expect_error 2 "--frames '1:3x': expected A:B" render "$tex" --frames 1:3x -o $o
spawn expect_error 2 "--threads -3: must be 0 (all) or more" render "$tex" --threads -3 -o $o
spawn expect_error 2 "a scene file sets its objects, their parameters and fields itself" render "$examples/scenes/marble_donut.toml" --set Frequency=2 -o $o
spawn expect_error 2 "--filter 'lanczos': expected gaussian, mitchell or box" render "$tex" --filter lanczos -o $o
spawn expect_error 2 "--tone-map 'aces': expected clamp or reinhard" render "$tex" --tone-map aces -o $o
spawn expect_error 2 "--aov 'colour': expected normal, depth or albedo" render "$tex" --aov normal,colour -o $o
spawn expect_error 2 "--frames '5:2': expected 0 <= A < B" render "$tex" --frames 5:2 -o $o
spawn expect_error 2 "--frames 'x': expected A:B, e.g. 0:24" render "$tex" --frames x -o $o
spawn expect_error 2 "unknown output format '.bmp' (use .png or .exr)" render "$tex" -o out/x.bmp
spawn expect_error 2 "give -o OUTPUT (.png or .exr)" render "$tex" --size 8x8
# Scene files: FILE:LINE:COL: KEY: what.
spawn expect_error 2 "key.toml:3:1: camera.positon: unknown key (known: position, look_at, up, fov)" \
  render "$root/key.toml" -o $o
spawn expect_error 2 "type.toml:3:10: objects\[0\].radius: expected a number, got a string" \
  render "$root/type.toml" -o $o
spawn expect_error 2 "texture.toml:3:11: objects\[0\].texture: file not found: '$root/nosuch.ptl'" \
  render "$root/texture.toml" -o $o
spawn expect_error 2 "nosuch.toml: cannot open: No such file or directory" render "$root/nosuch.toml" -o $o
# Image textures in scene files: [objects.textures] NAME = "IMAGE[:WRAP]", relative to the scene.
printf '[[objects]]\nshape = "sphere"\ntexture = "%s"\n[objects.textures]\nimage = "nosuch.png"\n' \
  "$examples/textures/image_wrap.ptl" >"$root/noimage.toml"
spawn expect_error 2 "noimage.toml:5:9: objects\[0\].textures.image: file not found: '$root/nosuch.png'" \
  render "$root/noimage.toml" -o $o
printf '[[objects]]\nshape = "sphere"\n[objects.textures]\nimage = "x.png"\n' >"$root/notexture.toml"
spawn expect_error 2 "objects\[0\].textures: binds the images of a texture, but the object has no texture" \
  render "$root/notexture.toml" -o $o
printf '[[objects]]\nshape = "sphere"\ntexture = "%s"\n' "$examples/textures/image_wrap.ptl" >"$root/unbound.toml"
spawn expect_error 2 "sampler2D 'image' (line 7) has no image" render "$root/unbound.toml" -o $o
image_vase() {
  "$proctex" render "$examples/scenes/gallery/image_vase.toml" --size 48x48 --spp 1 -o "$dir/vase.png" 2>"$dir/log" \
    || fail "image_vase.toml does not render: $(cat "$dir/log")"
  is_png "$dir/vase.png" || fail "image_vase.toml wrote no PNG"
}
spawn image_vase

# Geodesic sources as a region a texture marks, from the command line: the cap above y = 0.9 of
# the sphere (radius 1) is 0 and the distance grows away from it; a region marking nothing, and
# a region file that is not there, are errors.
printf 'in float geodesic;\nvoid main() { gl_FragColor = vec4(vec3(geodesic), 1.0); }\n' >"$root/geodesic.ptl"
printf 'varying vec3 P;\nvoid main() { gl_FragColor = vec4(vec3(step(0.9, P.y)), 1.0); }\n' >"$root/cap.ptl"
printf 'void main() { gl_FragColor = vec4(0.0); }\n' >"$root/nowhere.ptl"
geodesic_region() {
  "$proctex" render "$root/geodesic.ptl" --object sphere --geodesic-from "$root/cap.ptl" --size 32x32 -o "$dir/g.png" \
    2>"$dir/log" || fail "render with --geodesic-from a region texture: $(cat "$dir/log")"
  is_png "$dir/g.png" || fail "render --geodesic-from REGION.ptl wrote nothing"
}
spawn geodesic_region
spawn expect_error 2 "the geodesic distance has no source: its region textures mark no point of the surface" \
  render "$root/geodesic.ptl" --object sphere --geodesic-from "$root/nowhere.ptl" -o $o
spawn expect_error 2 "--geodesic-from $root/gone.ptl: region texture not found" \
  render "$root/geodesic.ptl" --object sphere --geodesic-from "$root/gone.ptl" -o $o

wait
for ((k = 1; k <= started; k++)); do
  cat "$root/job$k/report"
  failures=$((failures + $(grep -c '^FAIL:' "$root/job$k/report")))
done
[ "$failures" -eq 0 ] && echo "render CLI: all checks passed"
exit "$failures"
