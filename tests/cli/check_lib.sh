# Shared by the CLI check scripts (sourced): a failure counter and
#   check NAME EXPECTED_CODE EXPECTED_STDERR_FRAGMENT -- command...
# which runs the command (stdout to out.txt, stderr to err.txt) and counts a
# wrong exit code, a missing stderr fragment, an error of more than 2 lines or
# the last-resort handler reached ("internal error"). CHECK_TIMEOUT (s, default
# 300) bounds each command; CHECK_MAX_LINES (default 2) the lines of
# an exit-2 refusal (other errors: 2).
failures=0
check() {  # check NAME EXPECTED_CODE EXPECTED_STDERR_FRAGMENT -- command...
  local name=$1 code=$2 fragment=$3; shift 4
  timeout "${CHECK_TIMEOUT:-300}" "$@" >out.txt 2>err.txt
  local got=$?
  if grep -q "internal error" err.txt; then echo "FAIL $name: reached the last-resort handler"; cat err.txt; failures=$((failures + 1)); return; fi
  if [ "$got" != "$code" ]; then echo "FAIL $name: exit $got, expected $code"; cat err.txt; failures=$((failures + 1)); return; fi
  if [ -n "$fragment" ] && ! grep -qF -- "$fragment" err.txt; then
    echo "FAIL $name: stderr lacks '$fragment':"; cat err.txt; failures=$((failures + 1)); return
  fi
  local most=2; [ "$code" = 2 ] && most=${CHECK_MAX_LINES:-2}
  if [ "$code" != 0 ] && [ "$(grep -c . err.txt)" -gt "$most" ]; then echo "FAIL $name: error is not one line"; cat err.txt; failures=$((failures + 1)); return; fi
  echo "ok   $name"
}
