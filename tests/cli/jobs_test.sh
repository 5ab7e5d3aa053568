#!/usr/bin/env bash
# Jobs split over machines (docs/cluster.md), from the outside: render, bake and atlas --tile I/N
# merged by proctex merge equal the single run byte for byte for N = 1, 3, 7 and sizes that are
# not multiples of the 32-row bands; a turntable's --task I/N slices make the same frames; a
# task run again with --skip-existing does nothing; a task killed part way leaves no output
# (and, on SIGTERM, no temporary file); merge names a missing, foreign or overlapping part.
set -u
proctex=$(realpath "$1")
examples=$(realpath "$2")  # the repository's examples/ folder
source "$(dirname "$0")/lib.sh"
marble="$examples/textures/marble.ptl"
cd "$dir" || exit 1

# Tiles: render (a texture on the torus, Gaussian filter reaching across the bands) and bake.
for size in 100x77 64x230; do
  "$proctex" render "$marble" --size $size --spp 2 -o "whole_$size.png" 2>/dev/null
  "$proctex" render "$marble" --size $size --spp 2 -o "whole_$size.exr" 2>/dev/null
  "$proctex" bake "$marble" --size $size --spp 2 -o "baked_$size.png" 2>/dev/null
  "$proctex" bake "$marble" --size $size --spp 2 -o "baked_$size.exr" 2>/dev/null
  rows=${size#*x}
  for n in 1 3 7; do
    [ "$n" -gt $(((rows + 31) / 32)) ] && continue  # more bands than 32-row blocks: refused (below)
    for ((i = 0; i < n; i++)); do
      "$proctex" render "$marble" --size $size --spp 2 --tile $i/$n -o "r${n}_$i.exr" 2>/dev/null || fail "render --tile $i/$n"
      "$proctex" bake "$marble" --size $size --spp 2 --tile $i/$n -o "b${n}_$i.exr" 2>/dev/null || fail "bake --tile $i/$n"
    done
    for ext in png exr; do
      "$proctex" merge r${n}_*.exr -o "rm.$ext" 2>/dev/null || fail "merge of $n render tiles"
      cmp -s "whole_$size.$ext" "rm.$ext" || fail "$size render: $n tiles merged to .$ext differ from one run"
      "$proctex" merge b${n}_*.exr -o "bm.$ext" 2>/dev/null || fail "merge of $n bake tiles"
      cmp -s "baked_$size.$ext" "bm.$ext" || fail "$size bake: $n tiles merged to .$ext differ from one run"
    done
    rm -f r${n}_*.exr b${n}_*.exr
  done
done
# The widest filter (Mitchell's, 2 pixels) across the bands' edges, and reflections.
"$proctex" render "$examples/scenes/gallery/marble_vase.toml" --size 70x100 --filter mitchell -o mitchell.png 2>/dev/null
for i in 0 1 2; do "$proctex" render "$examples/scenes/gallery/marble_vase.toml" --size 70x100 --filter mitchell --tile $i/3 -o "mi_$i.exr" 2>/dev/null; done
"$proctex" merge mi_*.exr -o mi.png 2>/dev/null && cmp -s mitchell.png mi.png || fail "a scene with the Mitchell filter: tiles merged differ"

# Atlas bakes of a mesh, gutter and all, for N = 1, 3, 7 (and a gutter of 40 texels, wider than
# a band).
ball="$examples/meshes/ball.obj"
for gutter in 4 40; do
  "$proctex" bake "$marble" --mesh "$ball" --size 150x233 --spp 2 --gutter $gutter -o atlas.exr 2>/dev/null
  "$proctex" bake "$marble" --mesh "$ball" --size 150x233 --spp 2 --gutter $gutter -o atlas.png 2>/dev/null
  for n in 1 3 7; do
    for ((i = 0; i < n; i++)); do
      "$proctex" bake "$marble" --mesh "$ball" --size 150x233 --spp 2 --gutter $gutter --tile $i/$n -o "a${n}_$i.exr" 2>/dev/null \
        || fail "bake --mesh --tile $i/$n"
    done
    "$proctex" merge a${n}_*.exr -o am.exr 2>/dev/null && "$proctex" merge a${n}_*.exr -o am.png 2>/dev/null || fail "merge of $n atlas tiles"
    cmp -s atlas.exr am.exr && cmp -s atlas.png am.png || fail "atlas with gutter $gutter: $n tiles merged differ from one run"
    rm -f a${n}_*.exr
  done
done
# A part holds its band as the data window inside the whole display window (what oiiotool reads).
"$proctex" render "$marble" --size 64x230 --tile 2/3 -o band.exr 2>/dev/null
/usr/bin/python3 - band.exr <<'PY' || fail "the part's windows"
import struct, sys
data = open(sys.argv[1], "rb").read()
def box(name):
    at = data.index(name.encode() + b"\0box2i\0")
    return struct.unpack("<iiii", data[at + len(name) + 11:at + len(name) + 27])
assert box("dataWindow") == (0, 160, 63, 229), box("dataWindow")  # 8 blocks in 3: 0, 2, 5 (x 32 rows)
assert box("displayWindow") == (0, 0, 63, 229), box("displayWindow")
PY

# A turntable's frames in slices: the same files as one run.
mkdir -p one split
"$proctex" render "$marble" --size 32x24 --frames 0:5 -o one/f.png 2>/dev/null
for i in 0 1 2; do "$proctex" render "$marble" --size 32x24 --frames 0:5 --task $i/3 -o split/f.png 2>/dev/null || fail "--task $i/3"; done
for f in one/f_000{0..4}.png; do cmp -s "$f" "split/${f#one/}" || fail "frame ${f#one/} of the split turntable differs"; done
[ "$(ls split | wc -l)" -eq 5 ] || fail "the split turntable wrote $(ls split)"

# Run again with --skip-existing: nothing is rendered or written.
touch -d '2001-01-01' split/f_0003.png
"$proctex" render "$marble" --size 32x24 --frames 0:5 --task 2/3 --skip-existing -o split/f.png 2>log || fail "--skip-existing"
grep -q "split/f_0003.png: exists, skipped (--skip-existing)" log || fail "--skip-existing said: $(cat log)"
[ "$(stat -c %Y split/f_0003.png)" = "$(date -d '2001-01-01' +%s)" ] || fail "--skip-existing rewrote a frame"
rm split/f_0004.png
"$proctex" render "$marble" --size 32x24 --frames 0:5 --task 2/3 --skip-existing -o split/f.png 2>/dev/null
cmp -s one/f_0004.png split/f_0004.png || fail "--skip-existing did not render the missing frame"
"$proctex" bake "$marble" --size 64x64 --tile 0/2 -o t0.exr 2>/dev/null
"$proctex" bake "$marble" --size 64x64 --tile 0/2 --skip-existing -o t0.exr 2>log
grep -q "t0.exr: exists, skipped" log || fail "bake --skip-existing said: $(cat log)"

# A task killed part way leaves no output; SIGTERM (a scheduler's cancel) no temporary file either.
mkdir -p killed
for signal in TERM KILL; do
  "$proctex" render "$marble" --size 1500x1500 --spp 3 --threads 1 -o killed/big.exr 2>/dev/null &
  pid=$!
  sleep 1.5
  kill -$signal $pid
  wait $pid 2>/dev/null
  [ -e killed/big.exr ] && fail "a render killed by SIG$signal left killed/big.exr"
  if [ $signal = TERM ] && [ -n "$(ls -A killed)" ]; then fail "SIGTERM left $(ls -A killed)"; fi
done

# Job files: the examples' scripts, the task list, and errors naming the file, line and key.
"$proctex" jobs slurm "$examples/jobs/turntable.toml" -o turntable.sbatch 2>/dev/null || fail "jobs slurm turntable.toml"
grep -q '^#SBATCH --array=0-23%8$' turntable.sbatch || fail "turntable's array: $(grep array turntable.sbatch)"
grep -q "'--frames' '0:240' '--task' \"\${SLURM_ARRAY_TASK_ID}\"'/24'" turntable.sbatch || fail "turntable's task line: $(tail -1 turntable.sbatch)"
grep -q -- "--threads' \"\${SLURM_CPUS_PER_TASK:-0}\"" turntable.sbatch || fail "the task's threads: $(tail -1 turntable.sbatch)"
"$proctex" jobs slurm "$examples/jobs/big_bake.toml" 2>/dev/null >big.sbatch || fail "jobs slurm big_bake.toml"
grep -q -- "--dependency=afterok:\${SLURM_ARRAY_JOB_ID}" big.sbatch || fail "the merge's dependency: $(grep dependency big.sbatch)"
bash -n big.sbatch || fail "the script is not valid bash"
[ "$("$proctex" jobs list "$examples/jobs/big_bake.toml" | grep -c -- '--tile')" -eq 32 ] || fail "jobs list: not 32 tile tasks"
# jobs list runs as it says: a 3-tile bake's tasks, then its merge, equal one run.
mkdir -p listed
printf 'command = "bake"\ninput = "%s"\noutput = "out/m.png"\nargs = ["--size", "70x90"]\ntiles = 3\n' "$marble" >listed/job.toml
"$proctex" jobs list listed/job.toml | sh 2>/dev/null && "$proctex" jobs list listed/job.toml --merge | sh 2>/dev/null \
  || fail "jobs list's commands failed"
"$proctex" bake "$marble" --size 70x90 -o listed/one.png 2>/dev/null
cmp -s listed/one.png listed/out/m.png || fail "jobs list's tasks and merge differ from one run"
expect_error 2 "turntable.toml: --merge: a job of frames has nothing to merge" jobs list "$examples/jobs/turntable.toml" --merge
printf 'command = "render"\ninput = "%s"\noutput = "f.png"\nframes = "0:4"\ntiles = 2\n' "$marble" >both.toml
expect_error 2 "both.toml: give either frames = \"A:B\" (a turntable) or tiles = N (one image)" jobs slurm both.toml
printf 'command = "render"\ninput = "%s"\noutput = "f.png"\nframes = "0:4"\ncpu = 2\n' "$marble" >key.toml
expect_error 2 "key.toml:5:7: cpu: unknown key (known: name, command" jobs list key.toml
printf 'command = "render"\ninput = "%s"\noutput = "f.png"\nframes = "0:4"\nargs = ["-o", "x.png"]\n' "$marble" >own.toml
expect_error 2 "own.toml:5:9: args\[0\]: -o is set by the job itself" jobs slurm own.toml
printf 'command = "bake"\ninput = "nothere.ptl"\noutput = "f.png"\ntiles = 2\n' >missing.toml
expect_error 2 "missing.toml:2:9: input: file not found" jobs slurm missing.toml
printf 'command = "bake"\ninput = "%s"\noutput = "f.png"\ntiles = 2\n[resources]\nmemory = "lots"\n' "$marble" >memory.toml
expect_error 2 "memory.toml:6:10: resources.memory: expected megabytes or a size such as \"8G\"" jobs slurm memory.toml

# merge's errors name the part or the rows.
"$proctex" render "$marble" --size 64x100 --tile 0/3 -o m0.exr 2>/dev/null
"$proctex" render "$marble" --size 64x100 --tile 1/3 -o m1.exr 2>/dev/null
"$proctex" render "$marble" --size 64x100 --tile 2/3 -o m2.exr 2>/dev/null
"$proctex" render "$marble" --size 64x90 --tile 2/3 -o other.exr 2>/dev/null
"$proctex" render "$marble" --size 64x100 --tile 2/3 --exposure 1 -o brighter2.exr 2>/dev/null
expect_error 2 "rows 32-63 of the 64x100 image are in none of the 2 parts (a task not run, or failed?)" \
  merge m0.exr m2.exr -o out/x.png
expect_error 2 "other.exr: a part of a 64x90 image, but m0.exr is a part of a 64x100 one" merge m0.exr m1.exr other.exr -o out/x.png
expect_error 2 "m1.exr: overlaps m1.exr" merge m0.exr m1.exr m1.exr m2.exr -o out/x.png
expect_error 2 "brighter2.exr: made for another picture ('render exposure=1 tone_map=clamp') than m0.exr ('render exposure=0 tone_map=clamp')" \
  merge m0.exr m1.exr brighter2.exr -o out/x.png
expect_error 2 "gone.exr: no such file" merge m0.exr gone.exr -o out/x.png
expect_error 2 "whole_100x77.png: not an EXR file, so not a part of an image" merge whole_100x77.png -o out/x.png
expect_error 2 "--tile 3/8: an image 100 rows high has 4 bands of 32 rows at most; give N <= 4" \
  render "$marble" --size 64x100 --tile 3/8 -o out/x.exr
expect_error 2 "--tile 1/2: a tile is written as an EXR part of the whole image (give -o PART.exr)" \
  bake "$marble" --tile 1/2 -o out/x.png
expect_error 2 "--tile '2/2': expected 0 <= I < N" render "$marble" --tile 2/2 -o out/x.exr
expect_error 2 "--tile 'a/b': expected I/N" bake "$marble" --tile a/b -o out/x.exr
expect_error 2 "--task 0/2: splits the frames of --frames A:B" render "$marble" --task 0/2 -o out/x.png
expect_error 2 "--tile 0/2: splits a bake of the plane or of an atlas" bake "$marble" --show t --tile 0/2 -o out/x.exr

[ "$failures" -eq 0 ] || exit 1
echo "jobs_test: all passed"
