/**
 * @file ParticleAORadiusSplit.h
 * @brief Choosing how to voxelize a polydisperse set: gather, scatter, or gather the small
 * particles and scatter the few large ones.
 *
 * Gathering reads every hash-grid cell within the largest radius of a voxel, and the automatic
 * cell is the largest diameter: one huge particle among many small ones makes every voxel read
 * almost every particle. Splitting at a radius r_s fixes that: the particles up to r_s go into a
 * hash grid with cells of 2 r_s and are gathered; the few above r_s are scattered. The split is
 * chosen by a work estimate (one unit per particle a voxel reads when gathering; `scatterCost`
 * units per voxel a particle writes when scattering, an atomic add) over candidate radii at
 * quantiles of the radius distribution.
 */
#ifndef ParticleAORadiusSplit_h
#define ParticleAORadiusSplit_h

#include "ParticleAOVoxelizerKernels.h"

#include <vector>

namespace particleao
{

struct RadiusSplit
{
  double SplitRadius = 0.0;  ///< gather r <= SplitRadius, scatter the rest
  std::size_t Large = 0;     ///< particles above SplitRadius
  double GatherWork = 0.0;   ///< estimated work of the gathered part
  double ScatterWork = 0.0;  ///< estimated work of the scattered part (cost units)
  double PureGatherWork = 0; ///< estimate with no split (gather everything)
  double PureScatterWork = 0; ///< estimate with no split (scatter everything)
  double Work() const { return this->GatherWork + this->ScatterWork; }
};

/**
 * `radii` sorted ascending; `edges` the voxel grid's bounds edges. Returns the cheapest split
 * (SplitRadius = the largest radius, Large = 0, when none pays off).
 */
RadiusSplit ChooseRadiusSplit(const std::vector<double>& sortedRadii, const VoxelGridLayout& voxels,
  const double edges[3], double scatterCost);

}

#endif
