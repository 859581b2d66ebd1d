#!/bin/bash
# Every cc_binary of //tools goes through kinoplan_tool (tools/tool.bzl),
# which gives it its <name>_cli_test: tools/BUILD must declare none directly.
# And every row of the README's Tools table names a binary declared here
# (each binary's own row is checked by its <name>_cli_test).
# Usage: tool_macro_check.sh tools/BUILD tools/tool.bzl README.md
set -u
BUILD=$1 BZL=$2 README=$3
direct=$(grep -nE '(^|[^_a-z])cc_binary\(' "$BUILD")
if [[ -n $direct ]]; then
  echo "FAIL: tools/BUILD declares cc_binary directly (use kinoplan_tool from tools/tool.bzl):"
  echo "$direct"
  exit 1
fi
grep -q 'native.cc_binary' "$BZL" || { echo "FAIL: tool.bzl declares no cc_binary"; exit 1; }
grep -q '_cli_test' "$BZL" || { echo "FAIL: tool.bzl declares no _cli_test"; exit 1; }
for name in $(awk '/^## Tools/{t=1; next} /^## /{t=0} t' "$README" |
    grep -oE '^\| `[a-z_]+` \|' | grep -oE '[a-z_]+'); do
  grep -qE "^\s*(name = )?\"$name\"," "$BUILD" ||
    { echo "FAIL: README's Tools table has a row for '$name', which tools/BUILD does not declare"; exit 1; }
done
n=$(grep -cE '^\s*kinoplan_tool\(|kinoplan_tool\($' "$BUILD")
echo "PASS: no direct cc_binary; $n kinoplan_tool call(s)"
