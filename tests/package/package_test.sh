#!/bin/bash
# The installed package, as a user meets it (docs/library.md): `cmake --install` into a prefix,
# the prefix moved elsewhere (relocatable), then examples/cpp configured and built from a clean
# directory with find_package(proctex), and again with pkg-config; the program's bake must equal
# the installed `proctex bake` byte for byte, its noise the Python module's (installed in the same
# prefix). Also: no detail/ or test headers installed, each installed header compiles alone, no
# path of the build or source tree in the package files, and the version check.
# usage: package_test.sh BUILD_DIR SOURCE_DIR [--headers: only the header check]
build=$1
source=$2
proctex=/bin/false
. "$source/tests/cli/lib.sh"

cmake --install "$build" --prefix "$dir/first" >"$dir/install.log" 2>&1 || { cat "$dir/install.log"; exit 1; }
mv "$dir/first" "$dir/prefix"
prefix=$dir/prefix
proctex=$prefix/bin/proctex
export PROCTEX_COMPANION_DIR=  # the lookup must work without it

# Every public header compiles on its own (names all it uses, includes no detail/).
if [ "$3" = --headers ]; then
  (cd "$prefix/include" && find proctex -name '*.h' | sort) >"$dir/headers"
  xargs -P 2 -I{} sh -c 'echo "#include \"{}\"" | g++ -std=c++20 -fsyntax-only -I"$1" -x c++ - 2>&1 | head -5' _ \
    "$prefix/include" <"$dir/headers" >"$dir/headers.log"
  [ ! -s "$dir/headers.log" ] || fail "headers that do not compile alone: $(head -20 "$dir/headers.log")"
  [ "$failures" -eq 0 ] || exit 1
  echo "package: $(wc -l <"$dir/headers") headers compile alone"
  exit 0
fi

# Relocatable: the moved program finds its companion files in the moved prefix.
"$proctex" --version >"$dir/version" || fail "installed proctex --version"
for companion in "mesh import helper: $prefix/lib/proctex/proctex-mesh-import" \
                 "OpenImageIO module: $prefix/lib/proctex/libproctex_image_oiio.so"; do
  grep -qxF "$companion" "$dir/version" || fail "--version lacks '$companion': $(cat "$dir/version")"
done
"$proctex" render "$source/examples/scenes/gallery/painted_cube.toml" --size 48x48 --spp 1 -o "$dir/cube.png" \
  2>"$dir/render.log" || fail "the installed proctex cannot render a PLY mesh (read by its helper): $(cat "$dir/render.log")"

# Only the API: no detail/ headers, no test helpers, nothing naming the build or source tree.
[ -z "$(find "$prefix/include" -path '*/detail/*')" ] || fail "detail/ headers installed"
[ -z "$(find "$prefix/include" -name '*test*')" ] || fail "test headers installed: $(find "$prefix/include" -name '*test*')"
[ -f "$prefix/include/proctex/texture/texture.h" ] || fail "texture.h not installed"
if grep -rlF -e "$build" -e "$source" "$prefix/lib/cmake" "$prefix/lib/pkgconfig"; then
  fail "the package files name the build or source tree"
fi

# Versioned: 0.1 and 0.1.0 are accepted; 0.2 and 1.0 are not (0.x: each minor version may break).
version_check() {  # VERSION: prints compatible=TRUE or compatible=FALSE
  local script=$dir/version_check.cmake
  { echo "set(PACKAGE_FIND_VERSION $1)"
    echo 'string(REPLACE "." ";" parts "${PACKAGE_FIND_VERSION}")'
    echo 'list(GET parts 0 PACKAGE_FIND_VERSION_MAJOR)'
    echo 'list(GET parts 1 PACKAGE_FIND_VERSION_MINOR)'
    echo 'set(CMAKE_SIZEOF_VOID_P 8)'
    echo "include($prefix/lib/cmake/proctex/proctexConfigVersion.cmake)"
    echo 'message(STATUS "compatible=${PACKAGE_VERSION_COMPATIBLE}")'; } >"$script"
  cmake -P "$script" 2>&1
}
for wanted in 0.1 0.1.0; do
  version_check $wanted | grep -q "compatible=TRUE" || fail "version $wanted is refused: $(version_check $wanted)"
done
for wanted in 0.2 1.0; do
  version_check $wanted | grep -q "compatible=FALSE" || fail "version $wanted is accepted: $(version_check $wanted)"
done

# The example consumer, from a clean directory, as a user builds it.
cp -r "$source/examples/cpp" "$dir/example"
if ! cmake -S "$dir/example" -B "$dir/example/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
       -DCMAKE_PREFIX_PATH="$prefix" >"$dir/example.log" 2>&1 ||
   ! cmake --build "$dir/example/build" >>"$dir/example.log" 2>&1; then
  cat "$dir/example.log"
  fail "examples/cpp does not build against the installed package"
  exit 1
fi
example=$dir/example/build/bake_and_sample
marble=$source/examples/textures/marble.ptl
"$example" "$marble" "$dir/example.png" Scale=2 >"$dir/example.out" || fail "bake_and_sample failed"
"$proctex" bake "$marble" --size 256x256 --spp 2 --set Scale=2 -o "$dir/command.png" 2>/dev/null || fail "proctex bake failed"
cmp -s "$dir/example.png" "$dir/command.png" || fail "the example's bake differs from proctex bake's"

# Its errors: a compile error with file:line:col, an unknown uniform, exit 1 and no output file.
printf 'void main() {\n  Ci = vec3(nope);\n}\n' >"$dir/bad.ptl"
"$example" "$dir/bad.ptl" "$dir/bad.png" 2>"$dir/bad.err" && fail "a bad texture was accepted"
grep -q "bad.ptl:2:13: error: 'nope'" "$dir/bad.err" || fail "compile error: $(cat "$dir/bad.err")"
"$example" "$marble" "$dir/bad.png" Nope=1 2>"$dir/bad.err"
[ $? -eq 1 ] || fail "an unknown uniform: wrong exit status"
grep -q "has no uniform 'Nope'" "$dir/bad.err" || fail "unknown uniform: $(cat "$dir/bad.err")"
[ ! -e "$dir/bad.png" ] || fail "a failed run left an output"

# The same noise as the installed Python module (fBm, 5 octaves, the points times 8).
site=$(find "$prefix" -type d -name dist-packages -o -type d -name site-packages | head -1)
if [ -n "$site" ] && [ -e "$site/proctex/__init__.py" ]; then
  PYTHONPATH=$site /usr/bin/python3 - "$dir/example.out" <<'PY' || fail "the example's noise differs from the Python module's"
import sys
import numpy as np
import proctex
rows = [line.split() for line in open(sys.argv[1]) if line.startswith("(")]
xy = np.array([[float(r[0].strip("(,")), float(r[1].strip(")"))] for r in rows], dtype=np.float32)
xyz = np.column_stack([xy * 8, np.zeros(len(xy), np.float32)]).astype(np.float32)
value, gradient = proctex.noise.points(xyz, fractal="fbm", octaves=5, gradient=True)
printed = np.array([[float(r[6]), float(r[7]), float(r[8])] for r in rows])
mine = np.column_stack([value, gradient[:, 0], gradient[:, 1]])
assert np.allclose(printed, mine, atol=6e-6), (printed, mine)
assert proctex.__file__.startswith(sys.path[0]) or "dist-packages" in proctex.__file__, proctex.__file__
PY
  echo "the installed Python module agrees with the C++ example"
else
  echo "no Python module installed (pybind11 missing): not compared"
fi

# The same program through pkg-config.
PKG_CONFIG_PATH=$prefix/lib/pkgconfig g++ -std=c++20 -O1 "$source/examples/cpp/bake_and_sample.cpp" \
  -o "$dir/pc_example" $(PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --cflags --libs proctex) 2>"$dir/pc.log" \
  || fail "pkg-config build failed: $(head -20 "$dir/pc.log")"
"$dir/pc_example" "$marble" "$dir/pc.png" Scale=2 >/dev/null && cmp -s "$dir/pc.png" "$dir/command.png" \
  || fail "the pkg-config build's bake differs"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "package: ok"
