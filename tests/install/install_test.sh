#!/usr/bin/env bash
# Installs the build tree to a temporary prefix, moves the prefix (nothing may point back into the
# build or source tree), builds examples/consumer against the installed CMake package, and runs it
# and the installed cganrrt binary with the bundled model found next to the installed libraries.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d /tmp/cganrrt-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
unset CGANRRT_MODEL

fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install failed"; }
mv "$tmp/prefix" "$tmp/moved"
prefix=$tmp/moved
for f in include/cganrrt/guided/guided_planner.hpp include/cganrrt/core/occupancy.hpp \
         lib/cmake/cganrrt/cganrrtConfig.cmake share/cganrrt/models/default/gen.pt bin/cganrrt; do
  [[ -e $prefix/$f ]] || fail "not installed: $f"
done

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$src/examples/consumer" -B "$tmp/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "the consumer does not configure"; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "the consumer does not build"; }

cd "$tmp"  # nothing found through the working directory
out=$("$tmp/consumer/guided_plan" "$src/maps/example.png" 12,12 244,244) || { echo "$out"; fail "the consumer's guided run failed"; }
echo "$out"
grep -qx "model $prefix/share/cganrrt/models/default/gen.pt" <<<"$out" || fail "the consumer did not use the installed model"
out=$("$tmp/consumer/car_plan" "$src/maps/example.png" 12,12,0 244,244,90) || { echo "$out"; fail "the consumer's car run failed"; }
echo "$out"
grep -q "path_check ok" <<<"$out" || fail "the consumer's car path did not pass the footprint check"
grep -qx "end 244.000,244.000,90.000" <<<"$out" || fail "the consumer's car path does not end at the goal pose"

"$prefix/bin/cganrrt" plan --map "$src/maps/example.png" --start 12,12 --goal 244,244 \
    --planner cgan-rrtstar --iterations 30000 --json "$tmp/plan.json" >/dev/null || fail "the installed cganrrt plan failed"
grep -q "\"$prefix/share/cganrrt/models/default/gen.pt\"" "$tmp/plan.json" || { cat "$tmp/plan.json"; fail "the installed cganrrt did not use the installed model"; }
echo "install_test: ok"
