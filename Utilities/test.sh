#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test (ctest).
# One Xvfb serves the whole run (rendering tests need X: ParaView's VTK is GLX-only); the GL
# compute tests run headless (EGL/OSMesa) and do not need it. Extra arguments go to ctest.
# Every test must pass the first time, with one exception: X connections fail now and then in some
# sandboxes (XCB_CONN_ERROR, see shared/STACK.md), so a test labelled "x" whose X connection
# failed runs again, up to 4 times (Utilities/ctest-retry-x.sh); nothing else is retried.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$top/Utilities/setup.sh"
build="${PARTICLEAO_BUILD_DIR:-$top/build}"
cd "$build"
"$top/Utilities/with-xvfb.sh" "$top/Utilities/ctest-retry-x.sh" --output-on-failure -j 2 --timeout 600 "$@"
# Second stage: the C++ tests again, built with ASan + UBSan (skip: PARTICLEAO_SANITIZE=0).
if [ "${PARTICLEAO_SANITIZE:-1}" != 0 ] && [ $# -eq 0 ]; then
  "$top/Utilities/sanitize.sh"
fi
