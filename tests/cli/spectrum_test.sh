#!/usr/bin/env bash
# `proctex spectrum`: writes a PNG figure of the documented size, prints its statistics as JSON,
# and reports a missing input or a bad output name as one line with exit status 2, leaving no
# output file behind.
# Usage: spectrum_test.sh PATH_TO_PROCTEX
set -euo pipefail
proctex=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

"$proctex" noise --type gradient --size 128x128 -o "$work/in.png"
"$proctex" spectrum "$work/in.png" -o "$work/spectrum.png" --json >"$work/stats.json"

[[ -f $work/spectrum.png ]] || fail "no figure written"
signature=$(od -An -tx1 -N8 "$work/spectrum.png" | tr -d ' \n')
[[ $signature == 89504e470d0a1a0a ]] || fail "figure is not a PNG (starts with $signature)"
# The IHDR chunk always comes first: big-endian width and height at bytes 16-23.
read -r w3 w2 w1 w0 h3 h2 h1 h0 < <(od -An -tu1 -j16 -N8 "$work/spectrum.png")
width=$(((w3 << 24) | (w2 << 16) | (w1 << 8) | w0))
height=$(((h3 << 24) | (h2 << 16) | (h1 << 8) | h0))
# A 128x128 input is enlarged 2x to a 256x256 spectrum, with a 384x256 profile plot beside it.
[[ $width == 640 && $height == 256 ]] || fail "figure is ${width}x${height}, expected 640x256"

# One line of JSON; the peak of band-limited noise lies strictly between DC and Nyquist.
[[ $(wc -l <"$work/stats.json") == 1 ]] || fail "--json printed more than one line"
peak=$(sed -nE 's/.*"peak_frequency":([-0-9.eE+]+).*/\1/p' "$work/stats.json")
bandwidth=$(sed -nE 's/.*"bandwidth":([-0-9.eE+]+).*/\1/p' "$work/stats.json")
[[ -n $peak && -n $bandwidth ]] || fail "unexpected JSON: $(cat "$work/stats.json")"
awk -v p="$peak" -v b="$bandwidth" 'BEGIN { exit !(p > 0 && p < 0.5 && b > 0 && b < 0.5) }' ||
  fail "implausible statistics: peak $peak, bandwidth $bandwidth"

# expect_user_error NEEDLE ARGS...: exit status 2, one line on stderr naming NEEDLE.
expect_user_error() {
  local needle=$1 status=0
  shift
  "$proctex" spectrum "$@" >"$work/stdout" 2>"$work/stderr" || status=$?
  [[ $status == 2 ]] || fail "'spectrum $*' exited $status, expected 2"
  [[ $(wc -l <"$work/stderr") == 1 ]] || fail "'spectrum $*' printed: $(cat "$work/stderr")"
  grep -qF "$needle" "$work/stderr" || fail "message does not name $needle: $(cat "$work/stderr")"
  rm -f "$work/stdout" "$work/stderr"
}
expect_user_error "$work/absent.png" "$work/absent.png" -o "$work/from_absent.png"
expect_user_error "$work/figure.bmp" "$work/in.png" -o "$work/figure.bmp"

# Nothing but the input, the figure and the statistics: no outputs or temporary files from the
# failed runs.
leftover=$(cd "$work" && ls -A | sort | tr '\n' ' ')
[[ $leftover == "in.png spectrum.png stats.json " ]] || fail "unexpected files left: $leftover"
echo "cli.spectrum: all checks passed"
