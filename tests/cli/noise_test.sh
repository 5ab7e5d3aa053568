#!/usr/bin/env bash
# proctex noise from the outside: outputs, point values, and every bad-input case (one-line
# message naming the option or line, exit status 2, no output file left behind).
set -u
proctex=$1
source "$(dirname "$0")/lib.sh"

# Outputs of each kind.
"$proctex" noise --type gradient --size 64x32 -o "$dir/g.png" || fail "png"
head -c 8 "$dir/g.png" | od -An -tx1 | grep -q '89 50 4e 47' || fail "not a PNG"
"$proctex" noise --type simplex --size 16x8 -o "$dir/s.npy" || fail "npy"
head -c 6 "$dir/s.npy" | grep -q NUMPY || fail "not .npy"
"$proctex" noise --type cellular --size 16x16 -o "$dir/c.exr" || fail "exr"
"$proctex" noise --dims 1 --size 400x200 -o "$dir/plot.png" || fail "1D plot"
"$proctex" noise --dims 4 --z 0.5 --w 1.5 --fractal fbm --size 32x32 -o "$dir/f4.png" || fail "4D slice"

# Point values: Perlin's reference at (3.14, 42, 7), 9 significant digits.
value=$(echo "3.14 42 7" | "$proctex" noise --points -)
[ "$value" = "0.13692005" ] || fail "noise(3.14,42,7) printed '$value'"
grad=$(echo "3.14 42 7" | "$proctex" noise --points - --gradient | wc -w)
[ "$grad" -eq 4 ] || fail "--gradient printed $grad numbers, want 4"
printf '0 0\n# comment\n\n0.5 0.25\n' >"$dir/p2.txt"
[ "$("$proctex" noise --dims 2 --points "$dir/p2.txt" | wc -l)" -eq 2 ] || fail "2D points file"

# Statistics as JSON.
"$proctex" noise --stats --size 128x128 | grep -q '"peak_frequency"' || fail "--stats"

# Bad input.
expect_error 2 "--type 'foo'" noise --type foo -o "$dir/out/x.png"
expect_error 2 "--size '0x10'" noise --size 0x10 -o "$dir/out/x.png"
expect_error 2 "--size 'big'" noise --size big -o "$dir/out/x.png"
expect_error 2 "--fractal 'fractal'" noise --fractal fractal -o "$dir/out/x.png"
expect_error 2 "--metric" noise --type cellular --metric taxi -o "$dir/out/x.png"
expect_error 2 "simplex noise needs" noise --type simplex --dims 1 -o "$dir/out/x.png"
expect_error 2 "--dims" noise --dims 5 -o "$dir/out/x.png"
expect_error 2 "octaves" noise --fractal fbm --octaves 100 -o "$dir/out/x.png"
expect_error 2 "--warp" noise --warp 1 -o "$dir/out/x.png"
expect_error 2 "--tileable" noise --tileable --frequency 2.5 -o "$dir/out/x.png"
expect_error 2 "--gain and --roughness" noise --fractal fbm --gain 0.5 --roughness 1 -o "$dir/out/x.png"
expect_error 2 "no_such_dir" noise -o "$dir/out/no_such_dir/x.png"
expect_error 2 "x.bmp" noise -o "$dir/out/x.bmp"
printf '1 2 3\n4 five 6\n' >"$dir/bad.txt"
expect_error 2 "bad.txt:2: 'five' is not a finite number" noise --points "$dir/bad.txt"
printf '1 2 3\n4 5\n' >"$dir/short.txt"
expect_error 2 "short.txt:2: expected 3 coordinates" noise --points "$dir/short.txt"
expect_error 2 "cannot open" noise --points "$dir/missing.txt"
expect_error 2 "not expected: --bogus-option" noise --bogus-option
expect_error 2 "--frequency nan" noise --frequency nan -o "$dir/out/x.png"
expect_error 2 "--frequency" noise --frequency 0 -o "$dir/out/x.png"
expect_error 2 "overflows" noise --fractal fbm --lacunarity 100 --octaves 32 -o "$dir/out/x.png"
expect_error 2 "over 1048576" noise --type cellular --tileable --fractal fbm --lacunarity 16 --octaves 9 --frequency 4 -o "$dir/out/x.png"
expect_error 2 "excludes --points" noise --points "$dir/p2.txt" -o "$dir/out/x.png"
expect_error 2 "requires --points" noise --gradient -o "$dir/out/x.png"
expect_error 2 "--offset" noise --offset 0,0,5 -o "$dir/out/x.png"


echo "noise cli: $failures failed"
[ "$failures" -eq 0 ]
