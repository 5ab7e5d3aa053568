#!/usr/bin/env bash
# proctex surface from the outside: the four stages of Turk's figure (mesh, random points,
# relaxed points, Voronoi cells) as PLY files with the right counts and as pictures, the summary
# line (relaxing makes the spacing more even), and bad input (a one-line message, exit 2, no
# files).
set -u
proctex=$1
examples=$2
source "$(dirname "$0")/lib.sh"
bunny="$examples/meshes/bunny_res4.ply"

"$proctex" surface "$bunny" --cells 500 --size 64x64 -o "$dir/stages" 2>"$dir/log" || fail "surface: $(cat "$dir/log")"
for f in 1_mesh 2_random 3_relaxed 4_cells; do
  [ -s "$dir/stages/$f.ply" ] || fail "no $f.ply"
  head -c 8 "$dir/stages/$f.png" | od -An -c | grep -q "P   N   G" || fail "$f.png is not a PNG"
done
[ "$(ls "$dir/stages" | wc -l)" -eq 8 ] || fail "stages: $(ls "$dir/stages")"
header() { head -c 400 "$dir/stages/$1.ply" | sed -n '/end_header/q;p' | tr -d '\r'; }
header 1_mesh | grep -q "^element vertex 453$" || fail "1_mesh.ply: not the bunny's 453 vertices: $(header 1_mesh)"
header 1_mesh | grep -q "^element face [1-9]" || fail "1_mesh.ply: no faces"
for f in 2_random 3_relaxed; do
  header $f | grep -q "^element vertex 500$" || fail "$f.ply: not 500 points: $(header $f)"
  header $f | grep -q "^property float nx$" || fail "$f.ply: no normals"
  header $f | grep -q "^element face 0$" || fail "$f.ply: points should have no faces"
done
header 4_cells | grep -q "^property uchar red$" || fail "4_cells.ply: no colours"
header 4_cells | grep -q "^element face [1-9]" || fail "4_cells.ply: no faces"

# The summary: counts, passes, times, and relaxed points spread more evenly than random ones.
summary=$(grep "500 cells on .*bunny_res4.ply, relaxed in [0-9]* passes" "$dir/log")
[ -n "$summary" ] || fail "no summary line: $(cat "$dir/log")"
random_cv=$(sed -n 's/.*distance CV \([0-9.]*\) random.*/\1/p' <<<"$summary")
relaxed_cv=$(sed -n 's/.*random, \([0-9.]*\) relaxed.*/\1/p' <<<"$summary")
grep -q "cell area CV [0-9.]*" <<<"$summary" || fail "no cell area CV: $summary"
awk -v a="$random_cv" -v b="$relaxed_cv" 'BEGIN { exit !(a > 0.3 && b < 0.5 * a) }' ||
  fail "relaxing did not even the points out (CV random '$random_cv', relaxed '$relaxed_cv')"

# The same seed gives the same points on any thread count; another seed other points.
"$proctex" surface "$bunny" --cells 500 --threads 1 --size 8x8 -o "$dir/t1" 2>/dev/null || fail "threads 1"
"$proctex" surface "$bunny" --cells 500 --threads 2 --size 8x8 -o "$dir/t2" 2>/dev/null || fail "threads 2"
for f in 2_random 3_relaxed 4_cells; do
  cmp -s "$dir/t1/$f.ply" "$dir/t2/$f.ply" || fail "$f.ply changes with the thread count"
done
"$proctex" surface "$bunny" --cells 500 --seed 7 --relax 5 --size 8x8 -o "$dir/s7" 2>/dev/null || fail "seed 7"
cmp -s "$dir/t1/2_random.ply" "$dir/s7/2_random.ply" && fail "--seed does not change the points"

# Bad input: one line, exit 2, nothing written.
expect_error 2 "nothere.ply: no such file" surface "$dir/nothere.ply" -o "$dir/out/stages"
expect_error 2 "--cells 2: give 4 to 134217728 cells" surface "$bunny" --cells 2 -o "$dir/out/stages"
expect_error 2 "--relax -3: give 0 to 10000 passes" surface "$bunny" --relax -3 -o "$dir/out/stages"
expect_error 2 "--size" surface "$bunny" --size 0x5 -o "$dir/out/stages"
expect_error 2 "--output is required" surface "$bunny"
rm -rf "$dir/out"; mkdir -p "$dir/out"; : >"$dir/out/file"
"$proctex" surface "$bunny" -o "$dir/out/file" >/dev/null 2>"$dir/stderr"
[ $? -eq 2 ] || fail "-o FILE: exit status"
grep -q "out/file: exists and is not a folder" "$dir/stderr" || fail "-o FILE: $(cat "$dir/stderr")"
[ "$(wc -l <"$dir/stderr")" -eq 1 ] || fail "-o FILE: not one line: $(cat "$dir/stderr")"
[ "$(ls -A "$dir/out")" = file ] && [ ! -s "$dir/out/file" ] || fail "-o FILE: the file was touched"

[ "$failures" -eq 0 ] || exit 1
echo "surface_test: all passed"
