# Shared by the end-to-end test scripts (sourced after they set $bin): a temporary directory
# removed on exit, pass/fail counters and the bad-input check every command must pass.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_error "needle" args...: exit 2, exactly one stderr line containing needle, nothing on stdout.
expect_error() {
  local needle=$1
  shift
  "$bin" "$@" >"$tmp/expect.out" 2>"$tmp/expect.err"
  local rc=$?
  local lines
  lines=$(wc -l <"$tmp/expect.err")
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$needle" "$tmp/expect.err" || [ -s "$tmp/expect.out" ]; then
    bad "slipstream $* -> rc=$rc, stderr: $(cat "$tmp/expect.err")"
  else
    ok
  fi
}
