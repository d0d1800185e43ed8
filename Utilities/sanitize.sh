#!/usr/bin/env bash
# The sanitizer stage: builds the C++ tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (in build-asan/, only the test programs and the libraries they link: no Python wrapping) and
# runs them under EGL and OSMesa (ctest label "gl"). Any report fails the test, the first time:
# only an X connection failure of a test labelled "x" is retried (Utilities/ctest-retry-x.sh).
# Run by Utilities/test.sh after the main suite (PARTICLEAO_SANITIZE=0 skips it), or alone after
# Utilities/setup.sh.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PARTICLEAO_ASAN_BUILD_DIR:-$top/build-asan}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DPARTICLEAO_VENV_PYTHON="$top/.venv/bin/python" \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" > "$build.configure.log"
fi
cd "$build"
echo "== sanitizer build of the C++ tests in $build"
cmake --build . -j "$(nproc)" --target particleao_cxx_tests
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$top/Utilities/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
exec "$top/Utilities/with-xvfb.sh" "$top/Utilities/ctest-retry-x.sh" --output-on-failure -j 2 \
  -L gl --timeout 900 "$@"
