#include "ParticleAORadiusSplit.h"

#include <algorithm>
#include <cmath>

namespace particleao
{

namespace
{
// Gather work for particles [0, count) of `r` (sorted) with cells of 2 * rs.
double GatherWork(std::size_t count, double rs, const VoxelGridLayout& voxels, const double edges[3])
{
  if (count == 0)
  {
    return 0.0;
  }
  const double cell = rs > 0.0 ? 2.0 * rs : voxels.Spacing;
  double cells = 1.0, perVoxel = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    const double along = std::max(1.0, std::ceil(edges[a] / cell));
    cells *= along;
    perVoxel *= std::min(along, (voxels.Spacing + 2.0 * rs) / cell + 1.0);
  }
  return double(voxels.NumberOfVoxels()) * perVoxel * (double(count) / cells);
}

// Scatter work of particles [first, end): the voxels each sphere's box covers, clipped to the grid.
double ScatterWork(const std::vector<double>& r, std::size_t first, const VoxelGridLayout& voxels)
{
  double work = 0.0;
  for (std::size_t i = first; i < r.size(); ++i)
  {
    double box = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      box *= std::min(double(voxels.Dims[a]), 2.0 * r[i] / voxels.Spacing + 1.0);
    }
    work += box;
  }
  return work;
}
}

RadiusSplit ChooseRadiusSplit(const std::vector<double>& r, const VoxelGridLayout& voxels,
  const double edges[3], double scatterCost)
{
  RadiusSplit best;
  const std::size_t n = r.size();
  if (n == 0)
  {
    return best;
  }
  best.SplitRadius = r.back();
  best.GatherWork = best.PureGatherWork = GatherWork(n, r.back(), voxels, edges);
  best.PureScatterWork = scatterCost * ScatterWork(r, 0, voxels);
  for (double q : { 0.5, 0.75, 0.9, 0.95, 0.98, 0.99, 0.995, 0.999 })
  {
    // Split just above the q-quantile: all particles of that radius stay gathered.
    const std::size_t k = std::min(n - 1, std::size_t(q * double(n - 1)));
    const std::size_t small = std::upper_bound(r.begin(), r.end(), r[k]) - r.begin();
    if (small == n)
    {
      continue;
    }
    RadiusSplit split;
    split.SplitRadius = r[k];
    split.Large = n - small;
    split.GatherWork = GatherWork(small, r[k], voxels, edges);
    split.ScatterWork = scatterCost * ScatterWork(r, small, voxels);
    split.PureGatherWork = best.PureGatherWork;
    split.PureScatterWork = best.PureScatterWork;
    if (split.Work() < best.Work())
    {
      best = split;
    }
  }
  return best;
}

}
