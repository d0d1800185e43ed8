#!/usr/bin/env bash
# ctest, where every test must pass the first time, except for one reason: a test labelled "x"
# (it opens an X connection for a VTK render window) whose output shows that the X connection
# failed (in some sandboxes about 7 % of X connections fail, see shared/STACK.md). Only those
# tests run again, up to 4 more times, and only while that is still the reason. Any other failure,
# of any test, fails the run; so does an X connection failure of a test not labelled "x" (label
# it). Run in a build tree with DISPLAY set (Utilities/with-xvfb.sh); the arguments go to the
# first ctest run (e.g. -j 2 -L gl --timeout 900); reruns take the tests by exact name.
set -uo pipefail
# What a failed X connection prints: VTK's render window ("bad X server connection"), xcb and Xlib,
# and pvpython's crash (its interactor calls XSync on the display it could not open: a SIGSEGV
# inside XSync right under vtkXRenderWindowInteractor::Initialize in the stack trace).
x_failure='bad X server connection|XCB_CONN_ERROR|[Cc]ould not open display|[Cc]annot open display'
x_failure+='|XIO: +fatal IO error'
x_failure+='|vtkXRenderWindowInteractor::Initialize\(\) \+ [0-9]+\s+1 +0x[0-9a-f]+ XSync \+'
# 4: a test of 3 MPI ranks opens 3 X connections, so under load one run in five can lose one
# (seen three times in a row with 2 retries on a loaded 2-core machine: Parallel.render.3).
retries=4
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Names of the tests labelled "x".
ctest --show-only=json-v1 > "$work/tests.json" || exit 1

# The failed tests of a JUnit report: "x <name>" for an X connection failure of a test labelled
# x, "x <name>" too for a test not run because a fixture it needs failed (it runs again with
# it: if that fixture failed for another reason, that is an "other"), "other <name>" for any
# other failure (a sanitizer report in the output included, or a test not run for another
# reason than a skip).
classify() {
  /usr/bin/python3 - "$1" "$work/tests.json" "$x_failure" <<'EOF'
import json, re, sys
import xml.etree.ElementTree as ET
report, tests, pattern = sys.argv[1:]
x_tests = {t["name"] for t in json.load(open(tests))["tests"]
           for p in t.get("properties", []) if p["name"] == "LABELS" and "x" in p["value"]}
for case in ET.parse(report).getroot().iter("testcase"):
    skipped = case.find("skipped")
    reason = skipped.get("message", "") if skipped is not None else ""
    if case.get("status") == "notrun" and reason.startswith("SKIP_"):
        continue  # SKIP_RETURN_CODE or SKIP_REGULAR_EXPRESSION: skipped, not failed
    if case.find("failure") is None and case.get("status") != "notrun":
        continue
    out = "".join(e.text or "" for e in case.iter("system-out"))
    sanitizer = re.search(r"ERROR: (Address|Leak)Sanitizer|runtime error:", out)
    x = reason == "Fixture dependency failed" or (
        case.get("name") in x_tests and case.find("failure") is not None
        and re.search(pattern, out) and not sanitizer)
    if not re.fullmatch(r"[A-Za-z0-9._-]+", case.get("name")):
        sys.exit("ctest-retry-x: a test name with other characters: " + case.get("name"))
    print("x" if x else "other", case.get("name"))
EOF
}

ctest --output-junit "$work/run0.xml" "$@"
status=$?
for attempt in $(seq 1 "$retries"); do
  [ "$status" -eq 0 ] && exit 0
  if [ ! -s "$work/run$((attempt - 1)).xml" ]; then
    echo "ctest-retry-x: ctest wrote no report (exit $status): not retrying" >&2
    exit "$status"
  fi
  classify "$work/run$((attempt - 1)).xml" > "$work/failed" || exit 1
  if ! grep -q '^x ' "$work/failed"; then
    echo "ctest-retry-x: ctest failed (exit $status) without an X connection failure" >&2
  fi
  if grep -q '^other ' "$work/failed" || ! grep -q '^x ' "$work/failed"; then
    echo "ctest-retry-x: failures other than an X connection failure of an x-labelled test:" >&2
    sed -n 's/^other /  /p' "$work/failed" >&2
    exit 1
  fi
  names="$(sed -n 's/^x //p' "$work/failed")"
  echo "ctest-retry-x: the X connection failed (try $attempt of $retries more) for:" $names
  regex="^($(sed 's/\./\\./g' <<< "$names" | paste -sd '|'))\$" # names: letters, digits, . _ -
  ctest --output-on-failure --timeout 900 --no-tests=error --output-junit "$work/run$attempt.xml" \
    -R "$regex"
  status=$?
done
[ "$status" -eq 0 ] || echo "ctest-retry-x: still failing after $retries retries" >&2
exit "$status"
