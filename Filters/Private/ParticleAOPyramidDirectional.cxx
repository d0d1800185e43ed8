// The directional opacity pyramid on the CPU (the GPU version is
// ParticleAOPyramidDownsampleDirectional.glsl, driven by VoxelizerGPU::BuildDirectionalPyramid):
// per voxel the opacity of a crossing along x, y and z (ParticleAOVoxelGrid.h).
#include "ParticleAOVoxelizerKernels.h"

#include "vtkSMPTools.h"

#include <algorithm>

namespace particleao
{

std::vector<std::vector<float>> BuildDirectionalPyramidCPU(
  const std::vector<float>& level0, const int dims[3], int levels)
{
  const std::vector<std::array<int, 3>> sizes = PyramidDims(dims, levels);
  std::vector<std::vector<float>> out(1, std::vector<float>(3 * level0.size()));
  for (std::size_t v = 0; v < level0.size(); ++v)
  {
    const float a = std::min(1.0f, std::max(0.0f, level0[v]));
    out[0][3 * v] = out[0][3 * v + 1] = out[0][3 * v + 2] = a;
  }
  for (std::size_t l = 1; l < sizes.size(); ++l)
  {
    const std::array<int, 3>& f = sizes[l - 1];
    const std::array<int, 3>& c = sizes[l];
    const std::vector<float>& fine = out[l - 1];
    std::vector<float> coarse(3 * std::size_t(c[0]) * c[1] * c[2]);
    // The fine voxel's opacity along `axis` (0 outside the level).
    auto opacity = [&](int x, int y, int z, int axis) {
      if (x >= f[0] || y >= f[1] || z >= f[2])
      {
        return 0.0f;
      }
      return fine[3 * (x + std::size_t(f[0]) * (y + std::size_t(f[1]) * z)) + axis];
    };
    vtkSMPTools::For(0, c[2], [&](vtkIdType zb, vtkIdType ze) {
      for (vtkIdType z = zb; z < ze; ++z)
      {
        for (int y = 0; y < c[1]; ++y)
        {
          for (int x = 0; x < c[0]; ++x)
          {
            const int b[3] = { 2 * x, 2 * y, 2 * int(z) };
            float* o = &coarse[3 * (x + std::size_t(c[0]) * (y + std::size_t(c[1]) * z))];
            for (int axis = 0; axis < 3; ++axis)
            {
              // The two lateral axes of `axis`, and the 4 pairs of children along it.
              const int u = (axis + 1) % 3, w = (axis + 2) % 3;
              float transmitted = 0.0f;
              for (int du = 0; du < 2; ++du)
              {
                for (int dw = 0; dw < 2; ++dw)
                {
                  int i[3] = { b[0], b[1], b[2] };
                  i[u] += du;
                  i[w] += dw;
                  const float front = opacity(i[0], i[1], i[2], axis);
                  i[axis] += 1;
                  const float back = opacity(i[0], i[1], i[2], axis);
                  transmitted += (1.0f - front) * (1.0f - back);
                }
              }
              o[axis] = 1.0f - 0.25f * transmitted;
            }
          }
        }
      }
    });
    out.push_back(std::move(coarse));
  }
  return out;
}

}
