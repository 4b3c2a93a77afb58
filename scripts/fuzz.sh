#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan; CMake preset "fuzz") and runs each for
# SECONDS (default 600) from a copy of its seed corpus. Every crash, leak or timeout input is
# copied into tests/fuzz/corpus/<harness>/ (so the ordinary test run replays it from then on) and
# the script exits non-zero. A summary line per harness goes to build-fuzz/fuzz-summary.txt.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
shift || true
harnesses=("$@")
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=(image_map ros_map movingai_map config manifest model_metadata)
"$root/scripts/setup.sh" --fuzz
cd "$root"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
out=$root/build-fuzz
found=0
for h in "${harnesses[@]}"; do
  work=$out/corpus/$h
  artifacts=$out/artifacts/$h
  mkdir -p "$work" "$artifacts"
  cp -n "$root/tests/fuzz/corpus/$h/"* "$work/"
  echo "fuzz: $h for $seconds s"
  set +e
  "$out/tests/fuzz/fuzz_$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" \
    >"$out/fuzz-$h.log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/fuzz-$h.log" | grep -o '[0-9]*$' || echo 0)
  crashes=$(find "$artifacts" -type f | wc -l)
  printf '%s %s seconds=%s runs=%s corpus=%s findings=%s exit=%s\n' "$(date -u +%FT%TZ)" "$h" \
    "$seconds" "$runs" "$(ls "$work" | wc -l)" "$crashes" "$rc" | tee -a "$out/fuzz-summary.txt"
  if [[ $crashes -gt 0 ]]; then
    cp "$artifacts"/* "$root/tests/fuzz/corpus/$h/"
    echo "fuzz: $h found $crashes input(s); kept in tests/fuzz/corpus/$h/ (log: $out/fuzz-$h.log)" >&2
    found=1
  fi
done
exit $found
