#!/usr/bin/env bash
# Out-of-tree plugin check: installs a spall build into a temporary prefix, builds the gravity
# example plugin (plugins/gravity) standalone against it with find_package(spall), and runs the
# installed spall-run with that plugin on tests/data/gravity_scene.ini.
#
#   tools/check_install.sh [build-dir]     (default: build/release, the README's build)
#
# It first brings the build up to date (cmake --build; JOBS=N sets the parallelism, default 2),
# since cmake --install needs every installed target built.
#
# No LD_LIBRARY_PATH: the installed spall-run finds lib/libspall.so through its RPATH
# ($ORIGIN/../lib, cmake/Install.cmake). Exits non-zero on the first failure.
set -euo pipefail

src=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$src/build/release}" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/spall-check-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

step() { printf '== %s\n' "$*"; }

step "build $build (no-op when up to date)"
cmake --build "$build" -j"${JOBS:-2}" >"$tmp/build-spall.log" || { tail -40 "$tmp/build-spall.log" >&2; exit 1; }

step "install $build -> $prefix"
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
for f in bin/spall-run include/spall/core/Scene.hpp include/spall/engines/LocalDamper.hpp \
         include/spall/spall/Version.hpp; do
  [[ -e $prefix/$f ]] || { echo "missing $prefix/$f" >&2; exit 1; }
done
[[ -n $(find "$prefix" -path '*/cmake/spall/spallConfig.cmake') ]] ||
  { echo "missing spallConfig.cmake under $prefix" >&2; exit 1; }

step "configure plugins/gravity standalone against the installed spall"
cmake -S "$src/plugins/gravity" -B "$tmp/gravity" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >"$tmp/configure.log" ||
  { cat "$tmp/configure.log" >&2; exit 1; }

step "build the plugin"
cmake --build "$tmp/gravity" -j2 >"$tmp/build.log" || { cat "$tmp/build.log" >&2; exit 1; }
plugin=$tmp/gravity/libspall_gravity.so
[[ -f $plugin ]] || { echo "no $plugin" >&2; exit 1; }

step "run the installed spall-run with the plugin"
out=$tmp/run
env -u LD_LIBRARY_PATH "$prefix/bin/spall-run" "$src/tests/data/gravity_scene.ini" \
    --plugin "$plugin" --no-progress --set run.output="$out"
for f in summary.json final.csv energy.csv; do
  [[ -s $out/$f ]] || { echo "missing $out/$f" >&2; exit 1; }
done
# The installed executable must use the installed library, not the build tree's.
lib=$(env -u LD_LIBRARY_PATH ldd "$prefix/bin/spall-run" | awk '/libspall\.so/ {print $3}')
[[ $lib == "$prefix"/* ]] || { echo "spall-run uses $lib, not the installed library" >&2; exit 1; }

step "OK: installed spall builds and runs an out-of-tree plugin"
