"""What the benchmarks in Testing/Benchmarks share, one concern a module:

files      Data/ and plain copies of .bz2 files (stdlib only)
scenes     particle data through the project's readers (a .bz2 is decompressed once into a cache),
           tiling, compact subsets, random spheres, vtkPolyData from arrays and back
grid       the voxelizer's grid of DESIGN.md (origin, h, dims) and the voxels sphere boxes touch
voxelizer  reused vtkParticleVoxelizer objects, one timed Update(), the density array
timing     medians, interleaved timed runs (a load change on the shared machine hits all alike)
peers      the peers the voxelizer is measured against: vtkPointDensityFilter and OpenVDB
           (OpenVDBRasterize.cxx, run as a program)
report     number formatting, markdown tables, the machine's description, load average, a report
           that prints and keeps its lines

The benchmarks import it as a package next to them (sys.path has the script's folder).
"""
