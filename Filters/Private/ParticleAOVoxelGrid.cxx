// The voxel grid, the pyramid's level sizes, the frame shared by both backends, loop budgets.
#include "ParticleAOVoxelizerKernels.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdlib>

namespace particleao
{

VoxelGridLayout ComputeVoxelGrid(const double bounds[6], int resolution)
{
  VoxelGridLayout grid;
  resolution = std::max(resolution, 1);
  double edge[3], longest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    grid.Origin[a] = bounds[2 * a] <= bounds[2 * a + 1] ? bounds[2 * a] : 0.0;
    edge[a] = std::max(0.0, bounds[2 * a + 1] - bounds[2 * a]);
    longest = std::max(longest, edge[a]);
  }
  grid.Spacing = longest > 0.0 ? longest / resolution : 1.0;
  for (int a = 0; a < 3; ++a)
  {
    // A hair of tolerance so that edge / h = 127.99999997 does not become 128 + 1 voxels.
    const double n = std::ceil(edge[a] / grid.Spacing - 1e-9);
    grid.Dims[a] = std::max(1, static_cast<int>(std::min(n, double(resolution))));
  }
  return grid;
}

std::vector<std::array<int, 3>> PyramidDims(const int dims[3], int levels)
{
  std::vector<std::array<int, 3>> out{ { dims[0], dims[1], dims[2] } };
  while ((levels <= 0 || static_cast<int>(out.size()) < levels) &&
    (out.back()[0] > 1 || out.back()[1] > 1 || out.back()[2] > 1))
  {
    const std::array<int, 3>& f = out.back();
    out.push_back({ (f[0] + 1) / 2, (f[1] + 1) / 2, (f[2] + 1) / 2 });
  }
  return out;
}

VoxelizeFrame MakeVoxelizeFrame(
  const VoxelGridLayout& voxels, const HashGridLayout& cells, double maxRadius)
{
  VoxelizeFrame frame;
  for (int a = 0; a < 3; ++a)
  {
    frame.VoxelOffset[a] = static_cast<float>(voxels.Origin[a] - cells.Origin[a]);
  }
  frame.VoxelSize = static_cast<float>(voxels.Spacing);
  frame.MaxRadius = static_cast<float>(maxRadius);
  frame.Voxels = voxels;
  frame.Cells = cells;
  return frame;
}

VoxelizeFrame RestrictFrame(const VoxelizeFrame& frame, const int extent[6])
{
  VoxelizeFrame box = frame;
  for (int a = 0; a < 3; ++a)
  {
    box.IndexOffset[a] = frame.IndexOffset[a] + extent[2 * a];
    box.Voxels.Dims[a] = std::max(0, extent[2 * a + 1] - extent[2 * a] + 1);
    box.Voxels.Origin[a] = frame.Voxels.Origin[a] + extent[2 * a] * frame.Voxels.Spacing;
  }
  return box;
}

std::vector<float> CropBox(const std::vector<float>& values, const int dims[3], const int extent[6])
{
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1, nz = extent[5] - extent[4] + 1;
  std::vector<float> out;
  if (nx <= 0 || ny <= 0 || nz <= 0)
  {
    return out;
  }
  out.reserve(std::size_t(nx) * ny * nz);
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      const std::size_t row = extent[0] + std::size_t(dims[0]) * (j + std::size_t(dims[1]) * k);
      out.insert(out.end(), values.begin() + row, values.begin() + row + nx);
    }
  }
  return out;
}

unsigned int CoverageLoopIterations(int k)
{
  // A loop entered once with n iterations counts n + 1 against llvmpipe's limit (the exit test).
  if (k > 0)
  {
    return unsigned(2 * (k * k * k + k * k + k + 1));
  }
  return 6 * (4 * (6 * 17 + 7) + 5) + 4;
}

unsigned int LoopBudgetFor(const std::string& renderer)
{
  if (const char* env = std::getenv("PARTICLEAO_LOOP_BUDGET"))
  {
    return static_cast<unsigned int>(std::strtoul(env, nullptr, 10));
  }
  const bool softwareMesa =
    renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
  return softwareMesa ? 30000u : 0u;
}

unsigned int SimdLanesFor(const std::string& renderer)
{
  if (renderer.find("llvmpipe") == std::string::npos && renderer.find("softpipe") == std::string::npos)
  {
    return 1;
  }
  const std::size_t bits = renderer.find(" bits)");
  if (bits != std::string::npos)
  {
    std::size_t begin = bits;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(renderer[begin - 1])))
    {
      --begin;
    }
    const unsigned long width = std::strtoul(renderer.c_str() + begin, nullptr, 10);
    if (width >= 32)
    {
      return static_cast<unsigned int>(width / 32);
    }
  }
  return 16; // unknown width: assume the widest (AVX-512)
}

}
