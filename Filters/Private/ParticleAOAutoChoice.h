/**
 * @file ParticleAOAutoChoice.h
 * @brief The voxelizer's Auto: which method (gather, scatter, or gather the small particles and
 * scatter the large ones) an estimate of the work says is cheapest, and why.
 *
 * The cost model of vtkParticleVoxelizer's Method Auto, on figures of the hash grid and the voxel
 * grid (no VTK, no GL):
 *  - CPU Exact: the octant-volume tiles (a gather on every core) always: their cost per sphere is
 *    O(its surface voxels), the scatter's one thread ~2 us per (sphere, voxel);
 *  - otherwise gather work = voxels x (cells within reach of a voxel)^3 x particles per cell
 *    (or the split's estimate, ParticleAORadiusSplit.h), scatter work = (1 / AutoGatherFactor) x
 *    particles x (voxels a particle's box covers); the CPU gather's share is its work over the
 *    threads (the CPU scatter runs on one). Gather wins ties.
 * A Gather request on the GPU asks it only whether to split a polydisperse set.
 */
#ifndef ParticleAOAutoChoice_h
#define ParticleAOAutoChoice_h

#include "ParticleAORadiusSplit.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace particleao
{

/// vtkParticleVoxelizer's methods, in the order of its enum.
enum class VoxelizeMethod
{
  Auto,
  Gather,
  Scatter,
  ScatterSorted
};

/// What the choice is made on.
struct MethodQuery
{
  VoxelizeMethod Requested = VoxelizeMethod::Auto;
  bool GPU = false;            ///< the hash grid (and so the kernels) are on the GPU
  int SamplesPerAxis = 0;      ///< 0 = Exact coverage
  int CPUThreads = 1;
  double AutoGatherFactor = 1.0;
  bool SplitLargeParticles = true;
  VoxelGridLayout Voxels;      ///< the whole voxel grid
  double Edges[3] = { 0, 0, 0 }; ///< its bounds' edges
  double Particles = 0;        ///< how many (of the whole set, for an MPI rank's part)
  double CellSize = 1, MaxRadius = 0, Cells = 1; ///< the hash grid's
  /// The radii sorted ascending when the set is polydisperse enough for a split to matter, else
  /// empty; asked for only where a split may be chosen (may be empty: no split considered).
  std::function<std::vector<double>()> SortedRadii;
};

/// The choice.
struct MethodChoice
{
  VoxelizeMethod Method = VoxelizeMethod::Gather; ///< never Auto
  bool UseSplit = false;  ///< gather the particles up to Split.SplitRadius, scatter the rest
  RadiusSplit Split;
  std::string Reason;     ///< for field data method_reason; empty for a plain request
};

MethodChoice ChooseMethod(const MethodQuery& query);

}

#endif
