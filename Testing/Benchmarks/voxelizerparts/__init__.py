"""The parts of BenchmarkVoxelizer.py, one file each; every part is a function Run(bench) of the
shared state in bench.py (scenes, the cost prediction, the report, the OpenVDB program):

matrix     per-stage times of every backend and method on three scenes, sizes and resolutions
crossover  gather against scatter on fixed grids as N and r / h grow (and what Auto picks)
peers      vtkPointDensityFilter and OpenVDB beside the matrix's water configurations
error      Exact and Sampled(k) against the PyPI package `overlap`, and their times
target     Exact Gather on the GPU path of the 1,058,424 water atoms at 256^3
"""
