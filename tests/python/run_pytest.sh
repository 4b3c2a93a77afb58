#!/usr/bin/env bash
# Runs a pytest suite; "no tests collected" (pytest's exit 5) is a failure, not a pass.
# Usage: run_pytest.sh PYTHON TEST_DIR
set -uo pipefail
python=$1
dir=$2
"$python" -c "import pytest" 2>/dev/null || { echo "run_pytest: $python has no pytest (apt-get install python3-pytest)" >&2; exit 1; }
"$python" -m pytest -q -p no:cacheprovider "$dir"
rc=$?
[[ $rc -eq 5 ]] && echo "run_pytest: pytest collected no tests in $dir" >&2
exit $rc
