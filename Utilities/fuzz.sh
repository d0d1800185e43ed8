#!/usr/bin/env bash
# A bounded libFuzzer run over ParticleAO's particle readers (PDB, PQR, GRO, XYZ, LAMMPS dump,
# LAMMPS data). Builds Testing/Fuzz/ (a standalone CMake project: the readers' module, Filters/IO,
# compiled with clang, ASan + UBSan and libFuzzer's coverage, against ParaView 5.11's VTK) in
# build-fuzz/, one target per format (fuzz_<format>). Then, per format:
#   1. replays Testing/Fuzz/regressions/<format>/ (inputs of past findings) and the whole real
#      files of Data/ once;
#   2. fuzzes for a bounded time from seeds cut from the real files (Testing/Fuzz/make_seeds.py)
#      plus the corpus kept in build-fuzz/corpus/<format>/ by earlier runs.
# Exits non-zero on any finding: a crash, a leak, UB, an exception out of a reader, an input that
# takes more than 10 s or allocates more than 256 MiB in one block, or a read that breaks the
# readers' contract (checked by Testing/Fuzz/FuzzParticleReaders.cxx: one "<file>:<line>: ..."
# error and an empty output for bad input, one vertex per point otherwise). The readers' own
# error messages on bad input are expected and not printed. Crashing inputs are written to
# build-fuzz/artifacts/<format>/; add them to Testing/Fuzz/regressions/<format>/ once fixed.
#
# Usage: Utilities/fuzz.sh [seconds per format] [format ...]
#   seconds: default $PARTICLEAO_FUZZ_SECONDS or 60; formats: default all
#   (pdb pqr gro xyz lammpsdump lammpsdata).
# Environment: PARTICLEAO_FUZZ_BUILD_DIR (default build-fuzz), PARTICLEAO_FUZZ_JOBS (build
# parallelism, default nproc). Fuzzing itself runs one process (one core) at a time.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$top/Utilities/debian-packages.sh"
build="${PARTICLEAO_FUZZ_BUILD_DIR:-$top/build-fuzz}"
seconds="${1:-${PARTICLEAO_FUZZ_SECONDS:-60}}"
[ $# -gt 0 ] && shift
all_formats=(pdb pqr gro xyz lammpsdump lammpsdata)
formats=("$@")
[ ${#formats[@]} -gt 0 ] || formats=("${all_formats[@]}")
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: seconds must be a number, got '$seconds'" >&2; exit 2 ;; esac
for f in "${formats[@]}"; do
  case " ${all_formats[*]} " in *" $f "*) ;; *) echo "fuzz.sh: unknown format '$f' (${all_formats[*]})" >&2; exit 2 ;; esac
done

# clang 14 and its runtimes (libclang-rt-14-dev has libclang_rt.fuzzer); the rest (cmake, ninja,
# paraview-dev) comes with Utilities/setup.sh.
install_debian_packages clang-14 libclang-rt-14-dev cmake ninja-build paraview-dev python3

if [ ! -f "$build/build.ninja" ]; then
  echo "== configuring $build"
  cmake -S "$top/Testing/Fuzz" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
fi
echo "== building the fuzz targets in $build"
cmake --build "$build" -j "${PARTICLEAO_FUZZ_JOBS:-$(nproc)}" -- -k 0 > "$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log"; exit 1; }

work="$(mktemp -d "${TMPDIR:-/tmp}/particleao-fuzz.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export PARTICLEAO_FUZZ_TMPDIR="$work"  # where each input is written for the reader
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:allocator_may_return_null=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
/usr/bin/python3 "$top/Testing/Fuzz/make_seeds.py" "$top/Data" "$work/seeds" "$work"
bunzip2 -c "$top/Data/bigbox.gro.bz2" > "$work/bigbox.gro"
declare -A real_files=(
  [pdb]="$top/Data/il2.pdb $top/Data/1tii.pdb $top/Data/rho.pdb"
  [pqr]="$top/Data/adk_open.pqr"
  [gro]="$work/bigbox.gro"
  [xyz]="$work/il2.xyz"
  [lammpsdump]="$top/Data/drum.lammpstrj"
  [lammpsdata]="$top/Data/data.powerlaw")
# Per input: 10 s, 256 MiB in one allocation (no input of max_len bytes needs more), 2 GiB in all.
limits=(-timeout=10 -malloc_limit_mb=256 -rss_limit_mb=2048)

failed=()
summary=()
for f in "${formats[@]}"; do
  exe="$build/fuzz_$f"
  mkdir -p "$build/corpus/$f" "$build/artifacts/$f" "$build/logs"
  log="$build/logs/$f.log"
  replay=()
  [ -d "$top/Testing/Fuzz/regressions/$f" ] && replay+=("$top/Testing/Fuzz/regressions/$f"/*)
  for r in ${real_files[$f]}; do replay+=("$r"); done
  if [ ${#replay[@]} -gt 0 ]; then
    echo "== $f: replaying ${#replay[@]} inputs (Testing/Fuzz/regressions, real files)"
    if ! "$exe" "${limits[@]}" "${replay[@]}" > "$build/logs/$f.replay.log" 2>&1; then
      echo "FINDING ($f, replay): see $build/logs/$f.replay.log"
      grep -E "^(fuzz:|==[0-9]+==ERROR|SUMMARY|.*runtime error)" "$build/logs/$f.replay.log" | head -5 || true
      failed+=("$f (replay)")
      continue
    fi
  fi
  echo "== $f: fuzzing for $seconds s"
  rc=0
  "$exe" "${limits[@]}" -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 \
    -dict="$top/Testing/Fuzz/dicts/$f.dict" -artifact_prefix="$build/artifacts/$f/" \
    "$build/corpus/$f" "$work/seeds/$f" > "$log" 2>&1 || rc=$?
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  summary+=("$(printf '%-11s %5s s %10s executions  corpus %s' "$f" "$seconds" "${execs:-?}" \
    "$(find "$build/corpus/$f" -type f | wc -l)")")
  if [ "$rc" -ne 0 ]; then
    echo "FINDING ($f, exit $rc): see $log"
    grep -E "^(fuzz:|==[0-9]+==ERROR|SUMMARY|.*runtime error|artifact_prefix)" "$log" | head -5 || true
    failed+=("$f")
  fi
done

echo "== summary"
printf '%s\n' "${summary[@]}"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]} (inputs in $build/artifacts/)"
  exit 1
fi
echo "fuzz.sh: no findings"
