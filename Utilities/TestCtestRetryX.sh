#!/usr/bin/env bash
# The retry policy of Utilities/ctest-retry-x.sh, on a small ctest project of its own (no X, no
# GL; ctest entry Utilities.RetryX). Each of its tests fails the first time with a message and
# passes after (it counts its runs in a file); the script must rerun only an X connection failure
# of a test labelled x (and a test not run because such a fixture failed), nothing else.
set -uo pipefail
retry="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/ctest-retry-x.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.21)
project(retry_x NONE)
enable_testing()
# once(<name> <message> <labels>): prints <message> and fails on its first run, passes after.
function (once name message labels)
  add_test(NAME ${name} COMMAND sh -c "echo run >> ${CMAKE_BINARY_DIR}/${name}.runs; \
    [ $(wc -l < ${CMAKE_BINARY_DIR}/${name}.runs) -gt 1 ] || { echo '${message}'; exit 1; }")
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction ()
once(x_conn "ERR| vtkXOpenGLRenderWindow: bad X server connection. DISPLAY=:99. Aborting." "x")
once(x_other "FAIL: A differs from its baseline" "x")
once(plain_conn "bad X server connection" "gl")
once(x_asan "bad X server connection. ==1==ERROR: AddressSanitizer: heap-use-after-free" "x")
add_test(NAME ok COMMAND sh -c "echo run >> ${CMAKE_BINARY_DIR}/ok.runs")
add_test(NAME needs_x_conn COMMAND sh -c "echo run >> ${CMAKE_BINARY_DIR}/needs_x_conn.runs")
set_tests_properties(x_conn PROPERTIES FIXTURES_SETUP f)
set_tests_properties(needs_x_conn PROPERTIES FIXTURES_REQUIRED f)
add_test(NAME skipped COMMAND sh -c "exit 125")
set_tests_properties(skipped PROPERTIES SKIP_RETURN_CODE 125)
EOF
cmake -S "$work" -B "$work/b" > /dev/null || exit 1
cd "$work/b"
failures=0
# expect <exit status 0|1> <regex> <test=runs>...: run the script on the tests, check the result.
expect() {
  local want=$1 regex=$2
  shift 2
  rm -f ./*.runs
  "$retry" -R "$regex" > log 2>&1
  local status=$?
  local got=$([ $status -eq 0 ] && echo 0 || echo 1) counts=""
  for t in "$@"; do
    counts+=" ${t%%=*}=$(cat "${t%%=*}.runs" 2>/dev/null | wc -l)"
  done
  if [ "$got" != "$want" ] || [ "$counts" != " $*" ]; then
    echo "FAIL $regex: exit $status (want $want), runs$counts (want $*)"
    sed 's/^/    /' log
    failures=$((failures + 1))
  else
    echo "ok   $regex: exit $status, runs$counts"
  fi
}
expect 0 '^(x_conn|ok|skipped)$' x_conn=2 ok=1          # X connection failure: one rerun
expect 0 '^(x_conn|needs_x_conn)$' x_conn=2 needs_x_conn=1  # its fixture's user runs after
expect 1 '^(x_conn|x_other)$' x_conn=1 x_other=1        # another failure: no rerun at all
expect 1 '^plain_conn$' plain_conn=1                    # not labelled x: no rerun
expect 1 '^x_asan$' x_asan=1                            # a sanitizer report: no rerun
[ "$failures" -eq 0 ]
