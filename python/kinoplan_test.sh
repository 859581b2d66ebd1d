#!/usr/bin/env bash
# Runs python/kinoplan_test.py with Debian's python3 and the module built by
# Bazel on PYTHONPATH: kinoplan_test.sh MODULE_SO PLAN_TOOL EXAMPLE TEST_PY
set -euo pipefail
module="$1"; shift
export PYTHONPATH="$(cd "$(dirname "$module")" && pwd)"
exec /usr/bin/python3 "$3" "$1" "$2"
