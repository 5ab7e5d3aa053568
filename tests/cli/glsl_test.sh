#!/usr/bin/env bash
# proctex glsl from the outside: each target's shape, --set as Shadertoy constants, --json, and
# what cannot run on a GPU refused at its line and column with exit 1 and no output file.
set -u
proctex=$1
examples=$2
source "$(dirname "$0")/lib.sh"

# The three targets.
"$proctex" glsl "$examples/marble.ptl" -o "$dir/m.frag" || fail "webgl2"
[ "$(head -1 "$dir/m.frag")" = "#version 300 es" ] || fail "webgl2 does not start with #version 300 es"
grep -q '^uniform float Frequency;' "$dir/m.frag" || fail "webgl2 lacks the uniform Frequency"
grep -q '^out vec4 ptl_color;' "$dir/m.frag" || fail "webgl2 lacks its output"
"$proctex" glsl "$examples/marble.ptl" --target glsl330 --set Frequency=5 >"$dir/m330.frag" || fail "glsl330"
[ "$(head -1 "$dir/m330.frag")" = "#version 330 core" ] || fail "glsl330 does not start with #version 330 core"
grep -q '^uniform float Frequency = 5.0;' "$dir/m330.frag" || fail "glsl330 lacks the --set initialiser"
"$proctex" glsl "$examples/marble.ptl" --target shadertoy --set Frequency=7.5 >"$dir/mst.frag" || fail "shadertoy"
grep -q '^const float Frequency = 7.5;' "$dir/mst.frag" || fail "shadertoy lacks the constant"
grep -q '^void mainImage(out vec4 fragColor, in vec2 fragCoord) {' "$dir/mst.frag" || fail "shadertoy lacks mainImage"
grep -q '#version' "$dir/mst.frag" && fail "shadertoy has a #version (Shadertoy adds its own)"
# Only what a texture uses: brick has no noise, so no permutation table.
"$proctex" glsl "$examples/brick.ptl" | grep -q 'ptl_perm' && fail "brick's shader has a noise table"

# --json: the editor's answer.
"$proctex" glsl "$examples/marble.ptl" --json >"$dir/m.json" || fail "--json"
/usr/bin/python3 - "$dir/m.json" <<'PY' || fail "--json content"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["glsl"].startswith("#version 300 es"), d["glsl"][:40]
u = {x["name"]: x for x in d["uniforms"]}
assert u["Frequency"]["type"] == "float" and u["Frequency"]["default"] == 3.0, u["Frequency"]
assert u["Frequency"]["range"] == [0.5, 12], u["Frequency"]
assert abs(u["Stone"]["default"][0] - 0.93) < 1e-6 and "range" not in u["Stone"], u["Stone"]
assert d["varyings"] == ["P"] and d["diagnostics"] == [], d
PY

# Refusals: position, words, exit 1, no file.
cat >"$dir/seed.ptl" <<'PTL'
uniform int Seed = 3;
varying vec3 P;
void main() {
    float n = noise(P, Seed);
    gl_FragColor = vec4(n);
}
PTL
expect_failure 1 "seed.ptl:4:15: error: a noise seed that is not a constant cannot run on the GPU" \
  glsl "$dir/seed.ptl" -o "$dir/out/seed.frag"
expect_failure 1 "rd_spots.ptl:[0-9]*:[0-9]*: error: surface field 'b' cannot run on the GPU" \
  glsl "$examples/rd_spots.ptl" -o "$dir/out/spots.frag"
cat >"$dir/reserved.ptl" <<'PTL'
uniform float ptl_scale = 2.0;
void main() { gl_FragColor = vec4(ptl_scale); }
PTL
expect_failure 1 "reserved.ptl:1:15: error: uniform 'ptl_scale': names beginning with ptl_ are reserved" \
  glsl "$dir/reserved.ptl" -o "$dir/out/r.frag"
"$proctex" glsl "$dir/seed.ptl" --json >"$dir/seed.json" 2>/dev/null && fail "--json of a refused texture exits 0"
grep -q '"line": 4' "$dir/seed.json" || fail "--json of a refusal lacks its line"
echo 'void main() { x = 1.0; }' >"$dir/x.ptl"
expect_failure 1 "x.ptl:1:15: error: 'x' was not declared" glsl "$dir/x.ptl" -o "$dir/out/x.frag"
expect_error 2 "\-\-target vulkan: must be webgl2, glsl330 or shadertoy" glsl "$examples/marble.ptl" --target vulkan -o "$dir/out/v.frag"
expect_failure 1 "missing.ptl" glsl "$dir/missing.ptl" -o "$dir/out/missing.frag"

[ "$failures" -eq 0 ] && echo "glsl_test: ok"
exit $((failures > 0))
