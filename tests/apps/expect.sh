#!/usr/bin/env bash
# expect.sh RC REGEX CMD [ARGS...]: runs CMD, and passes when it exits with RC, its combined output
# matches the extended regex REGEX, and it did not crash (no signal, no "terminate called").
set -u
want_rc=$1
pattern=$2
shift 2
out=$(timeout 60 "$@" 2>&1)
rc=$?
fail() { printf 'expect.sh: %s\ncommand: %s\nexit code: %s\noutput:\n%s\n' "$1" "$*" "$rc" "$out" >&2; exit 1; }
[[ $rc -ge 124 ]] && fail "timed out or killed by a signal"
grep -q -E "terminate called|Segmentation fault|Aborted|core dumped" <<<"$out" && fail "crashed"
[[ $rc -eq $want_rc ]] || fail "expected exit code $want_rc"
grep -q -E -- "$pattern" <<<"$out" || fail "output does not match /$pattern/"
exit 0
