#!/bin/bash
# The command-line convention (tools/cli.h, README "Tools") for one binary,
# declared by kinoplan_tool (tools/tool.bzl) for every //tools binary.
# Usage: cli_test.sh BINARY README NAME REQUIRED(a,b) NUMERIC_FLAG EXAMPLE_ARGS...
set -u
BIN=$1 README=$2 NAME=$3 REQUIRED=$4 NUMERIC=$5
shift 5
[[ $REQUIRED == - ]] && REQUIRED=""
[[ $NUMERIC == - ]] && NUMERIC=""
EXAMPLE=("$@")
T=${TEST_TMPDIR:-$(mktemp -d)}
fails=0
fail() { echo "FAIL ($NAME): $*"; fails=$((fails + 1)); }

# run EXPECTED_RC ARGS...: runs the binary, output in $T/out and $T/err.
run() {
  local want=$1
  shift
  (cd "$T" && "$OLDPWD/$BIN" "$@") >"$T/out" 2>"$T/err"
  local rc=$?
  if [[ $rc != "$want" ]]; then
    fail "$NAME $* exited $rc, want $want; stderr: $(head -c 400 "$T/err")"
    return 1
  fi
}
# error_case FLAG ARGS...: exit 2, stderr names --FLAG, nothing on stdout.
error_case() {
  local flag=$1
  shift
  run 2 "$@" || return
  grep -q -- "--$flag" "$T/err" || fail "$NAME $*: stderr does not name --$flag: $(cat "$T/err")"
  [[ ! -s $T/out ]] || fail "$NAME $*: error printed on stdout: $(head -c 200 "$T/out")"
}

IFS=, read -r -a required <<<"$REQUIRED"

# --help: exit 0, lists this tool's flags.
if run 0 --help; then
  cp "$T/out" "$T/help"
  grep -q "No flags matched" "$T/help" && fail "--help lists no flags"
  for f in "${required[@]}" $NUMERIC; do
    grep -q -- "--$f " "$T/help" || fail "--help does not list --$f"
  done
else
  : >"$T/help"
fi
run 0 --helpfull && { grep -q -- "--flagfile" "$T/out" || fail "--helpfull lacks absl's flags"; }
if run 0 --version; then
  head -1 "$T/out" | grep -qE '^kinoplan [0-9]+\.[0-9]+' || fail "--version: $(head -1 "$T/out")"
  grep -q "build" "$T/out" || fail "--version names no build mode"
  grep -q "Debug build (NDEBUG not #defined)" "$T/out" && fail "--version: absl's default text"
fi

error_case no_such_flag_xyz --no_such_flag_xyz=1
error_case no_such_flag_xyz "${EXAMPLE[@]}" --no_such_flag_xyz
# Flags in a --flagfile are held to the same rules (absl alone would exit 1).
printf -- '# a comment\n--no_such_flag_xyz=1\n' >"$T/bad.flags"
error_case no_such_flag_xyz "${EXAMPLE[@]}" --flagfile="$T/bad.flags"
error_case flagfile "${EXAMPLE[@]}" --flagfile="$T/missing.flags"
if [[ -n $NUMERIC ]]; then
  printf -- '--%s=12abc\n' "$NUMERIC" >"$T/num.flags"
  error_case "$NUMERIC" "${EXAMPLE[@]}" --flagfile="$T/num.flags"
  error_case "$NUMERIC" "${EXAMPLE[@]}" "--$NUMERIC=12abc"
fi
for f in "${required[@]}"; do
  args=()
  for a in "${EXAMPLE[@]}"; do [[ $a == --$f=* ]] || args+=("$a"); done
  error_case "$f" "${args[@]}"
done

# The README's Tools table: a row for this binary; its flags are in --help.
row=$(awk '/^## Tools/{t=1; next} /^## /{t=0} t' "$README" | grep -E "^\| \`$NAME\` \|")
if [[ -z $row ]]; then
  fail "README.md's Tools table has no row '| \`$NAME\` | ...'"
else
  # The same flags as --help, no more, no fewer.
  grep -oE -- '--[a-z_]+' <<<"$row" | sort -u >"$T/row_flags"
  grep -oE -- '^    --[a-z_]+' "$T/help" | tr -d ' ' | sort -u >"$T/help_flags"
  extra=$(comm -23 "$T/row_flags" "$T/help_flags" | tr '\n' ' ')
  missing=$(comm -13 "$T/row_flags" "$T/help_flags" | tr '\n' ' ')
  [[ -z $extra ]] || fail "README row of $NAME names flags --help does not list: $extra"
  [[ -z $missing ]] || fail "README row of $NAME lacks flags of its --help: $missing"
  [[ -s $T/help_flags ]] || fail "no flags parsed from --help"
fi

if ((fails > 0)); then
  echo "$fails failure(s)"
  exit 1
fi
echo "PASS $NAME"
