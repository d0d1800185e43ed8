#!/usr/bin/env bash
# The README's demo command: installs what is missing (Debian and PyPI packages), configures,
# builds, and runs the demo on the bundled real data (Data/). Safe to run again.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$top/Utilities/setup.sh"
build="${PARTICLEAO_BUILD_DIR:-$top/build}"
export PYTHONPATH="$build/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
export PARTICLEAO_REFERENCE_AO="$build/bin/ParticleAOReferenceAO" # the AO ground truth (Embree)
# Rendering needs an X display: Xvfb when there is none.
exec "$top/Utilities/with-xvfb.sh" /usr/bin/python3 "$top/Utilities/demo.py" --data "$top/Data" --out "$top/out" "$@"
