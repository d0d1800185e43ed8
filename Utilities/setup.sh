#!/usr/bin/env bash
# Installs what ParticleAO needs on Debian 12 (idempotent), then configures and builds it in
# build/. Used by Utilities/demo.sh and Utilities/test.sh; safe to run again.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"
source "$top/Utilities/debian-packages.sh"

debian_packages=(
  build-essential cmake ninja-build git
  paraview paraview-dev python3-paraview   # one VTK (ParaView 5.11's) for C++, Python, plugin
  libegl-dev libegl-mesa0 libosmesa6-dev libgl1-mesa-dri  # headless GL (EGL, OSMesa, llvmpipe)
  libglm-dev                                # GLSL types for the CPU reference
  libembree-dev                             # the independent AO reference ray caster (tests)
  gemmi-dev tao-pegtl-dev python3-gemmi python3-mdanalysis  # mmCIF (gemmi; its parser needs PEGTL), trajectories
  libopenvdb-dev libboost-iostreams-dev libtbb-dev python3-openvdb  # .vdb export; pyopenvdb for its tests
  xvfb xauth                                # an X server for rendering tests
  openmpi-bin                               # mpiexec for the MPI tests (ParaView uses Open MPI)
  # ParaView's VTK CMake config looks for the development files of its dependencies:
  libopenmpi-dev python3-dev python3-mpi4py libdouble-conversion-dev libutfcpp-dev liblz4-dev
  libexpat1-dev liblzma-dev libfreetype-dev libgl2ps-dev libglew-dev libhdf5-dev libjpeg-dev
  libxml2-dev libnetcdf-dev libpng-dev libtiff-dev libtheora-dev libx11-dev libxt-dev zlib1g-dev
  libgdal-dev libboost-dev libeigen3-dev libgl-dev libopengl-dev libglx-dev
  python3-numpy python3-venv python3-pip
)
install_debian_packages "${debian_packages[@]}"

# PyPI-only tools, in a venv that still sees Debian's vtk/paraview: glad2 (GL loader generator),
# overlap (exact sphere-box volumes, the tests' ground truth).
if [ ! -x .venv/bin/python ]; then
  echo "== making .venv"
  /usr/bin/python3 -m venv --system-site-packages .venv
fi
if ! .venv/bin/python -c "import glad, overlap" 2>/dev/null; then
  echo "== installing PyPI packages into .venv"
  .venv/bin/pip install -q "glad2==2.0.8" "overlap==0.2.0"
fi

build="${PARTICLEAO_BUILD_DIR:-$top/build}"
if [ ! -f "$build/build.ninja" ]; then
  echo "== configuring $build"
  cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DPARTICLEAO_VENV_PYTHON="$top/.venv/bin/python"
fi
echo "== building"
cmake --build "$build" -j "$(nproc)"
