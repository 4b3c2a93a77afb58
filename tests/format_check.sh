#!/usr/bin/env bash
# Fails when any C++ source differs from .clang-format; prints the offending files.
set -euo pipefail
root=${1:-.}
cd "$root"
if ! command -v clang-format >/dev/null; then
  echo "format_check: clang-format is not installed (apt-get install clang-format)" >&2
  exit 1
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find . -name '*.cpp' -o -name '*.hpp')
bad=()
for f in "${files[@]}"; do
  [[ -f $f ]] || continue
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "format_check: ${#bad[@]} file(s) need clang-format -i: ${bad[*]}" >&2
  exit 1
fi
echo "format_check: ${#files[@]} files formatted"
