#!/usr/bin/env bash
# expect.sh [--absent PATH]... RC REGEX CMD [ARGS...]: runs CMD (at most 60 s, or
# $CGANRRT_EXPECT_TIMEOUT: the sanitizer run allows more), and passes when it
# exits with RC, its combined output matches the extended regex REGEX, and it did not crash (no
# signal, no "terminate called", no sanitizer report). A failed run (exit code 1) must say why in
# exactly one "[error]" line, with no stack trace and no "internal error", and must leave none of
# the --absent paths behind (no partial output).
set -u
absent=()
while [[ $1 == --absent ]]; do
  absent+=("$2")
  rm -rf "$2"
  shift 2
done
want_rc=$1
pattern=$2
shift 2
out=$(timeout "${CGANRRT_EXPECT_TIMEOUT:-60}" "$@" 2>&1)
rc=$?
fail() { printf 'expect.sh: %s\ncommand: %s\nexit code: %s\noutput:\n%s\n' "$1" "$*" "$rc" "$out" >&2; exit 1; }
[[ $rc -ge 124 ]] && fail "timed out or killed by a signal"
grep -q -E "terminate called|Segmentation fault|Aborted|core dumped|Sanitizer|runtime error:" <<<"$out" && fail "crashed"
[[ $rc -eq $want_rc ]] || fail "expected exit code $want_rc"
grep -q -E -- "$pattern" <<<"$out" || fail "output does not match /$pattern/"
if [[ $rc -eq 1 ]]; then
  errors=$(grep -c '^\[error\]' <<<"$out")
  [[ $errors -eq 1 ]] || fail "expected exactly one [error] line, found $errors"
  grep -q -E "internal error|Exception raised from|^ *#[0-9]+ |frame #" <<<"$out" && fail "stack trace or internal error"
fi
for p in "${absent[@]}"; do
  [[ -e $p ]] && fail "left partial output behind: $p"
done
exit 0
