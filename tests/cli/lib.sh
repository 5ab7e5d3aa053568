# Shared by the command-line test scripts: `source lib.sh` after setting $proctex.
# Gives $dir (a temporary folder, removed at exit), fail, expect_error and expect_failure.
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run_expecting STATUS PATTERN ONE_LINE ARGS...: the command exits STATUS with stderr matching
# PATTERN (in one line when ONE_LINE is 1), and leaves nothing in $dir/out.
run_expecting() {
  local want=$1 pattern=$2 one_line=$3
  shift 3
  rm -rf "$dir/out"; mkdir -p "$dir/out"
  "$proctex" "$@" >"$dir/stdout" 2>"$dir/stderr" </dev/null
  local status=$?
  [ "$status" -eq "$want" ] || fail "$*: exit $status, want $want ($(cat "$dir/stderr"))"
  if [ "$one_line" -eq 1 ] && [ "$(wc -l <"$dir/stderr")" -ne 1 ]; then
    fail "$*: stderr is not one line: $(cat "$dir/stderr")"
  fi
  grep -q -- "$pattern" "$dir/stderr" || fail "$*: stderr '$(cat "$dir/stderr")' lacks '$pattern'"
  [ -z "$(ls -A "$dir/out")" ] || fail "$*: left files behind: $(ls -A "$dir/out")"
}

# expect_error STATUS PATTERN ARGS...: a one-line message (option and usage errors).
expect_error() { local want=$1 pattern=$2; shift 2; run_expecting "$want" "$pattern" 1 "$@"; }
# expect_failure STATUS PATTERN ARGS...: any number of lines (compiler diagnostics).
expect_failure() { local want=$1 pattern=$2; shift 2; run_expecting "$want" "$pattern" 0 "$@"; }
