#include "ParticleAOAutoChoice.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace particleao
{

MethodChoice ChooseMethod(const MethodQuery& q)
{
  MethodChoice choice;
  choice.Method = q.Requested;
  const bool autoChoice = q.Requested == VoxelizeMethod::Auto;
  const bool cpuExact = !q.GPU && q.SamplesPerAxis == 0;
  if (cpuExact && (autoChoice || q.Requested == VoxelizeMethod::Gather))
  {
    choice.Reason = std::string(autoChoice ? "Auto" : "requested") +
      ": CPU Exact = octant-volume tiles on " + std::to_string(q.CPUThreads) +
      " threads (every core; full voxels and duplicate spheres skipped)";
    choice.Method = VoxelizeMethod::Gather;
    return choice;
  }
  if (!autoChoice && !(q.GPU && q.Requested == VoxelizeMethod::Gather))
  {
    return choice;
  }
  const std::vector<double> sortedRadii = q.SortedRadii ? q.SortedRadii() : std::vector<double>();
  const double scatterCost = 1.0 / std::max(q.AutoGatherFactor, 1e-12);
  if (!sortedRadii.empty())
  {
    choice.Split = ChooseRadiusSplit(sortedRadii, q.Voxels, q.Edges, scatterCost);
    choice.UseSplit = choice.Split.Large > 0 && q.SplitLargeParticles && q.GPU;
  }
  if (!autoChoice)
  {
    return choice;
  }
  const double n = q.Particles, h = q.Voxels.Spacing, cs = q.CellSize, rmax = q.MaxRadius;
  double gatherWork = choice.UseSplit ? choice.Split.Work() : 0.0;
  if (!choice.UseSplit)
  {
    const double cellsPerAxis = (h + 2 * rmax) / cs + 1.0;
    const double perCell = n / std::max<double>(1.0, q.Cells);
    gatherWork = double(q.Voxels.NumberOfVoxels()) * std::pow(cellsPerAxis, 3) * perCell;
  }
  const double scatterWork = scatterCost * n * std::pow(2 * rmax / h + 1.0, 3);
  // The CPU gather runs on every core, the CPU scatter on one.
  const double gatherShare = q.GPU ? gatherWork : gatherWork / q.CPUThreads;
  choice.Method = gatherShare <= scatterWork ? VoxelizeMethod::Gather : VoxelizeMethod::ScatterSorted;
  choice.UseSplit = choice.UseSplit && choice.Method == VoxelizeMethod::Gather;
  std::ostringstream why;
  why << "Auto: " << (q.GPU ? "GPU" : "CPU") << " estimated work, gather " << gatherWork
      << (q.GPU ? "" : " / " + std::to_string(q.CPUThreads) + " threads") << " vs scatter "
      << scatterWork << " x AutoGatherFactor^-1";
  choice.Reason = why.str();
  return choice;
}

}
