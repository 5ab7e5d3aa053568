#!/usr/bin/env bash
# proctex synth-score from the outside: the JSON fields (null when not asked for), the human
# lines, a verbatim tiling scored with its coordinate map (one island, near-zero coherence), and
# bad input (exit 2, one line naming the file or option).
# Usage: synth_score_test.sh PATH_TO_PROCTEX
set -u
proctex=$1
source "$(dirname "$0")/lib.sh"
python=/usr/bin/python3

# A seamless exemplar, another noise as the output, and the exemplar tiled 2 x 2 with its map.
"$proctex" noise --fractal fbm --tileable --frequency 4 --size 48x48 -o "$dir/exemplar.npy" || fail "noise exemplar"
"$proctex" noise --fractal fbm --frequency 6 --seed 3 --size 64x64 -o "$dir/other.png" || fail "noise output"
"$python" - "$dir" <<'EOF' || fail "numpy inputs"
import sys
import numpy as np
d = sys.argv[1]
exemplar = np.load(f"{d}/exemplar.npy").astype(np.float32)
np.save(f"{d}/tiled.npy", np.tile(exemplar, (2, 2)))
y, x = np.mgrid[0:96, 0:96]
np.save(f"{d}/coords.npy", np.stack([x % 48, y % 48], axis=-1).astype(np.float32))
np.save(f"{d}/coords_small.npy", np.zeros((90, 96, 2), np.float32))
outside = np.stack([x % 48, y % 48], axis=-1).astype(np.float32)
outside[5, 7] = (60, 0)
np.save(f"{d}/coords_outside.npy", outside)
np.save(f"{d}/tiny.npy", np.zeros((5, 5), np.float32))
np.save(f"{d}/rgb.npy", np.zeros((64, 64, 3), np.float32))
EOF

# json_field FILE NAME: the value of a top-level field, as Python prints it (None for null).
json_field() { "$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }

"$proctex" synth-score "$dir/exemplar.npy" "$dir/other.png" --json >"$dir/plain.json" 2>"$dir/stderr" ||
  fail "plain score: $(cat "$dir/stderr")"
[ "$(wc -l <"$dir/plain.json")" -eq 1 ] || fail "--json printed more than one line"
for field in coherence_mean coherence_p90 coverage histogram_distance seam_ratio islands exemplar_distance \
  samples neighbourhood; do
  "$python" -c 'import json, sys; sys.exit(sys.argv[2] not in json.load(open(sys.argv[1])))' "$dir/plain.json" \
    "$field" || fail "no $field in $(cat "$dir/plain.json")"
done
[ "$(json_field "$dir/plain.json" seam_ratio)" = None ] || fail "seam_ratio without --tileable"
[ "$(json_field "$dir/plain.json" islands)" = None ] || fail "islands without --coords"
[ "$(json_field "$dir/plain.json" neighbourhood)" = 7 ] || fail "default neighbourhood"
"$python" -c 'import json, sys; s = json.load(open(sys.argv[1])); sys.exit(not (s["coherence_mean"] > 0.1 and s["samples"] == 58 * 58 and s["exemplar_distance"] > 0))' \
  "$dir/plain.json" || fail "implausible plain score: $(cat "$dir/plain.json")"

# The tiling with its map: one island covering the output, coherence near 0, a seamless wrap.
"$proctex" synth-score "$dir/exemplar.npy" "$dir/tiled.npy" --coords "$dir/coords.npy" --tileable --threads 2 \
  --neighbourhood 5 --json >"$dir/tiled.json" 2>"$dir/stderr" || fail "tiled score: $(cat "$dir/stderr")"
"$python" - "$dir/tiled.json" <<'EOF' || fail "tiled score: $(cat "$dir/tiled.json")"
import json, sys
s = json.load(open(sys.argv[1]))
ok = (s["islands"]["count"] == 1 and s["islands"]["largest_share"] == 1.0 and s["islands"]["mean_pixels"] == 96 * 96
      and s["coherence_mean"] < 0.2 and s["seam_ratio"] is not None and s["neighbourhood"] == 5)
sys.exit(not ok)
EOF

# One line per metric in the human form.
"$proctex" synth-score "$dir/exemplar.npy" "$dir/tiled.npy" --coords "$dir/coords.npy" --tileable \
  >"$dir/human.txt" 2>"$dir/stderr" || fail "human score: $(cat "$dir/stderr")"
for metric in coherence_mean coherence_p90 coverage histogram_distance seam_ratio islands exemplar_distance samples; do
  [ "$(grep -c "^$metric " "$dir/human.txt")" -eq 1 ] || fail "no line for $metric: $(cat "$dir/human.txt")"
done

# Bad input: exit 2, one line naming the file (or the option).
score_error() { local pattern=$1; shift; expect_error 2 "$pattern" synth-score "$@"; }
score_error "$dir/absent.png" "$dir/absent.png" "$dir/other.png"
score_error "$dir/absent.npy" "$dir/exemplar.npy" "$dir/absent.npy"
score_error "$dir/tiny.npy: 5x5 is smaller than the 7x7 neighbourhoods" "$dir/tiny.npy" "$dir/other.png"
score_error "$dir/tiny.npy: 5x5 is smaller than the 7x7 neighbourhoods" "$dir/exemplar.npy" "$dir/tiny.npy"
score_error "$dir/rgb.npy: 3 channels, but the exemplar has 1" "$dir/exemplar.npy" "$dir/rgb.npy"
score_error "$dir/coords_small.npy: 96x90, but the output is 96x96" "$dir/exemplar.npy" "$dir/tiled.npy" \
  --coords "$dir/coords_small.npy"
score_error "$dir/coords_outside.npy: pixel (7, 5)" "$dir/exemplar.npy" "$dir/tiled.npy" \
  --coords "$dir/coords_outside.npy"
score_error "$dir/absent_coords.npy" "$dir/exemplar.npy" "$dir/tiled.npy" --coords "$dir/absent_coords.npy"
score_error "^proctex: error: --neighbourhood 4: give an odd size" "$dir/exemplar.npy" "$dir/other.png" \
  --neighbourhood 4
score_error "^proctex: error: --threads -1" "$dir/exemplar.npy" "$dir/other.png" --threads -1

[ "$failures" -eq 0 ] && echo "synth-score CLI: all checks passed"
exit "$failures"
