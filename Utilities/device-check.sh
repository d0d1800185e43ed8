#!/usr/bin/env bash
# One call on a machine with a real GPU (the `device` tool's machine, when one is lent): build,
# run the GPU tests, run the main benchmark, all within about 8 minutes, with every result under
# $OUT (or out/device-check). Not run in CI; it has not yet run on a GPU (none was lent so far).
#
#   Utilities/device-check.sh            # on the device: the working tree is its copy of ours
#
# 1. Configure and build in build-device/ (Release), only when the Debian packages are there
#    (that machine has no network: no apt); else say what is missing and stop.
# 2. The GL tests headless on the GPU (ctest -L gl: EGL on the NVIDIA driver; OSMesa entries
#    run on the CPU there and show the CPU/GPU agreement): GPU = CPU within 1e-5 per voxel.
# 3. The voxelizer's target benchmark (1,058,424 water atoms, 256^3, Exact Gather against
#    vtkPointDensityFilter), and the hash-grid benchmark at 10^5 and all atoms; the GL renderer
#    in each report.
set -uo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$top/Utilities/debian-packages.sh"
out="${OUT:-$top/out/device-check}"
mkdir -p "$out"
build="$top/build-device"
log() { echo "== $*" | tee -a "$out/summary.txt"; }

log "$(date -u) on $(hostname); GPU: $(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null || echo 'no nvidia-smi')"
missing="$(missing_debian_packages cmake ninja-build paraview-dev libegl-dev libglm-dev libembree-dev)"
if [ -n "$missing" ]; then
  log "missing Debian packages (no network here to install them): $missing"
  exit 3
fi
python="$top/.venv/bin/python"
[ -x "$python" ] || python=/usr/bin/python3
if [ ! -f "$build/build.ninja" ]; then
  timeout 300 cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DPARTICLEAO_VENV_PYTHON="$python" \
    > "$out/configure.log" 2>&1 || { log "configure failed: $out/configure.log"; exit 4; }
fi
timeout 300 cmake --build "$build" -j "$(nproc)" > "$out/build.log" 2>&1 \
  || { log "build failed: $out/build.log"; exit 5; }
log "built"

cd "$build"
timeout 180 ctest -L gl --output-on-failure -j "$(nproc)" --timeout 120 > "$out/ctest-gl.log" 2>&1
log "ctest -L gl: exit $? ($(grep -E 'tests passed' "$out/ctest-gl.log" | tail -1))"

export PYTHONPATH="$build/lib/python3/dist-packages"
timeout 150 "$python" "$top/Testing/Benchmarks/BenchmarkVoxelizer.py" --parts target \
  --build "$build" --markdown "$out/voxelizer-target.md" > "$out/voxelizer-target.log" 2>&1
log "voxelizer target benchmark: exit $? ($out/voxelizer-target.md)"
timeout 90 "$python" "$top/Testing/Benchmarks/BenchmarkHashGrid.py" --sizes 100000,all --runs 3 \
  --markdown "$out/hashgrid.md" > "$out/hashgrid.log" 2>&1
log "hash grid benchmark: exit $? ($out/hashgrid.log)"
cat "$out/summary.txt"
