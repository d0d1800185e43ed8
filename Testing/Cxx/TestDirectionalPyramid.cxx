// The directional opacity pyramid (BuildDirectionalPyramidCPU) on values known by hand, and a
// property of every voxel. The GPU kernel (glsl/ParticleAOPyramidDownsampleDirectional.glsl) is
// compared with this CPU version through the AO mapper (TestAOMapper.py, case
// directional_gpu_cpu).
// Usage: TestDirectionalPyramid slab|odd|clamp|random
//  slab:   an opaque layer one voxel thick (z = 0) in 8^3: crossed along z it stays opaque at
//          every level; crossed along x or y its opacity a_L = 1/2 - (1 - a_{L-1})^2 / 2 from
//          a_0 = 1 (two of the four pairs of children are the layer, two are empty), where the
//          mean pyramid dilutes it to 2^-L; every voxel above the layer is empty.
//  odd:    a 3x1x1 row of opaque voxels: at level 1 (2x1x1) a child outside the fine level is
//          empty, so only the pair (y0, z0) is opaque: 1/4 along x for both voxels, 1/2 along y
//          and z for voxel 0 (both its x children are inside), 1/4 for voxel 1.
//  clamp:  level 0 holds the density clamped to [0, 1] along all three axes.
//  random: uniform random densities in 13x7x5: every coarser voxel's opacity along any axis is
//          at least the mean density of the same voxel (1 - (1 - a)(1 - b) >= (a + b) / 2) and at
//          most 1; the level dimensions are the mean pyramid's.
#include "ParticleAOTestUtilities.h"
#include "ParticleAOVoxelGrid.h"

#include <cmath>
#include <random>

namespace
{
bool Near(double a, double b)
{
  return std::abs(a - b) <= 1e-6;
}

float At(const std::vector<float>& level, const std::array<int, 3>& d, int x, int y, int z, int axis)
{
  return level[3 * (x + std::size_t(d[0]) * (y + std::size_t(d[1]) * z)) + axis];
}
}

int main(int argc, char* argv[])
{
  const std::string which = argc > 1 ? argv[1] : "slab";
  int failures = 0;
  if (which == "slab")
  {
    const int dims[3] = { 8, 8, 8 };
    std::vector<float> level0(512, 0.0f);
    std::fill(level0.begin(), level0.begin() + 64, 1.0f);
    const auto dir = particleao::BuildDirectionalPyramidCPU(level0, dims, 0);
    const auto sizes = particleao::PyramidDims(dims, 0);
    failures += paotest::Check(dir.size() == 4 && sizes.size() == 4, "8^3 has 4 levels");
    double lateral = 1.0;
    for (std::size_t l = 0; l < dir.size() && l < sizes.size(); ++l)
    {
      if (l > 0)
      {
        lateral = 0.5 - 0.5 * (1.0 - lateral) * (1.0 - lateral);
      }
      const std::array<int, 3>& d = sizes[l];
      int bad = 0;
      for (int z = 0; z < d[2]; ++z)
        for (int y = 0; y < d[1]; ++y)
          for (int x = 0; x < d[0]; ++x)
          {
            const bool layer = z == 0;
            bad += !Near(At(dir[l], d, x, y, z, 2), layer ? 1.0 : 0.0);
            bad += !Near(At(dir[l], d, x, y, z, 0), layer ? lateral : 0.0);
            bad += !Near(At(dir[l], d, x, y, z, 1), layer ? lateral : 0.0);
          }
      failures += paotest::Check(bad == 0,
        "slab level " + std::to_string(l) + ": opaque along z, " + std::to_string(lateral) +
          " along x and y (" + std::to_string(bad) + " values differ)");
    }
  }
  else if (which == "odd")
  {
    const int dims[3] = { 3, 1, 1 };
    const auto dir = particleao::BuildDirectionalPyramidCPU({ 1.0f, 1.0f, 1.0f }, dims, 2);
    const auto sizes = particleao::PyramidDims(dims, 2);
    failures += paotest::Check(dir.size() == 2 && dir[1].size() == 6, "3x1x1: level 1 is 2x1x1");
    if (dir.size() == 2 && dir[1].size() == 6)
    {
      const float expected[6] = { 0.25f, 0.5f, 0.5f, 0.25f, 0.25f, 0.25f };
      for (int i = 0; i < 6; ++i)
      {
        failures += paotest::Check(Near(dir[1][i], expected[i]),
          "3x1x1 level 1 value " + std::to_string(i) + ": " + std::to_string(dir[1][i]) +
            " (expected " + std::to_string(expected[i]) + ")");
      }
    }
    (void)sizes;
  }
  else if (which == "clamp")
  {
    const int dims[3] = { 2, 1, 1 };
    const auto dir = particleao::BuildDirectionalPyramidCPU({ 1.7f, 0.25f }, dims, 1);
    failures += paotest::Check(dir.size() == 1 && dir[0].size() == 6, "2x1x1, 1 level");
    if (dir.size() == 1 && dir[0].size() == 6)
    {
      for (int a = 0; a < 3; ++a)
      {
        failures += paotest::Check(dir[0][a] == 1.0f && dir[0][3 + a] == 0.25f,
          "level 0 is the clamped density along axis " + std::to_string(a));
      }
    }
  }
  else if (which == "random")
  {
    const int dims[3] = { 13, 7, 5 };
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<float> level0(13 * 7 * 5);
    for (float& v : level0)
    {
      v = u(rng);
    }
    const auto dir = particleao::BuildDirectionalPyramidCPU(level0, dims, 0);
    const auto mean = particleao::BuildPyramidCPU(level0, dims, 0);
    const auto sizes = particleao::PyramidDims(dims, 0);
    failures += paotest::Check(dir.size() == mean.size() && dir.size() == sizes.size(),
      "as many levels as the mean pyramid");
    for (std::size_t l = 0; l < dir.size() && l < mean.size(); ++l)
    {
      int bad = 0;
      failures += paotest::Check(dir[l].size() == 3 * mean[l].size(),
        "level " + std::to_string(l) + ": 3 values per voxel of the mean pyramid's");
      for (std::size_t v = 0; v < mean[l].size() && 3 * v + 2 < dir[l].size(); ++v)
      {
        for (int a = 0; a < 3; ++a)
        {
          const float o = dir[l][3 * v + a];
          bad += !(o >= mean[l][v] - 1e-6f && o <= 1.0f);
        }
      }
      failures += paotest::Check(bad == 0, "level " + std::to_string(l) +
          ": mean <= directional opacity <= 1 (" + std::to_string(bad) + " values outside)");
    }
  }
  else
  {
    std::cerr << "unknown case " << which << "\n";
    return 2;
  }
  return failures;
}
