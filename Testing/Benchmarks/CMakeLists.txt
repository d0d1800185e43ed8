# Benchmarks are programs, not tests: nothing here is built or added to ctest.
# They are run by hand against the build tree, with the exact commands recorded in RESULTS.md
# next to their results, e.g.
#   PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
#       Testing/Benchmarks/BenchmarkHashGrid.py --runs 9 --markdown /tmp/hashgrid.md
