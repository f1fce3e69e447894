# Shared by the CLI check scripts (sourced): a failure counter and
#   check NAME EXPECTED_CODE EXPECTED_STDERR_FRAGMENT -- command...
# which runs the command (stdout to out.txt, stderr to err.txt) and counts a
# wrong exit code, a missing stderr fragment or an error of more than 2 lines.
failures=0
check() {  # check NAME EXPECTED_CODE EXPECTED_STDERR_FRAGMENT -- command...
  local name=$1 code=$2 fragment=$3; shift 4
  "$@" >out.txt 2>err.txt
  local got=$?
  if [ "$got" != "$code" ]; then echo "FAIL $name: exit $got, expected $code"; cat err.txt; failures=$((failures + 1)); return; fi
  if [ -n "$fragment" ] && ! grep -qF -- "$fragment" err.txt; then
    echo "FAIL $name: stderr lacks '$fragment':"; cat err.txt; failures=$((failures + 1)); return
  fi
  if [ "$code" != 0 ] && [ "$(grep -c . err.txt)" -gt 2 ]; then echo "FAIL $name: error is not one line"; cat err.txt; failures=$((failures + 1)); return; fi
  echo "ok   $name"
}
