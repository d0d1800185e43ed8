// The density pyramid on the CPU (the GPU version is ParticleAOPyramidDownsample.glsl, driven by
// VoxelizerGPU::BuildPyramid).
#include "ParticleAOVoxelizerKernels.h"

#include "vtkSMPTools.h"

namespace particleao
{

std::vector<std::vector<float>> BuildPyramidCPU(std::vector<float> level0, const int dims[3], int levels)
{
  const std::vector<std::array<int, 3>> sizes = PyramidDims(dims, levels);
  std::vector<std::vector<float>> out;
  out.push_back(std::move(level0));
  for (std::size_t l = 1; l < sizes.size(); ++l)
  {
    const std::array<int, 3>& f = sizes[l - 1];
    const std::array<int, 3>& c = sizes[l];
    const std::vector<float>& fine = out[l - 1];
    std::vector<float> coarse(std::size_t(c[0]) * c[1] * c[2]);
    vtkSMPTools::For(0, c[2], [&](vtkIdType zb, vtkIdType ze) {
      for (vtkIdType z = zb; z < ze; ++z)
      {
        for (int y = 0; y < c[1]; ++y)
        {
          for (int x = 0; x < c[0]; ++x)
          {
            float sum = 0.0f;
            // Same summation order as the shader (dz, dy, dx).
            for (int dz = 0; dz < 2; ++dz)
            {
              for (int dy = 0; dy < 2; ++dy)
              {
                for (int dx = 0; dx < 2; ++dx)
                {
                  const int fx = 2 * x + dx, fy = 2 * y + dy, fz = 2 * int(z) + dz;
                  if (fx < f[0] && fy < f[1] && fz < f[2])
                  {
                    sum += fine[fx + std::size_t(f[0]) * (fy + std::size_t(f[1]) * fz)];
                  }
                }
              }
            }
            coarse[x + std::size_t(c[0]) * (y + std::size_t(c[1]) * z)] = sum * 0.125f;
          }
        }
      }
    });
    out.push_back(std::move(coarse));
  }
  return out;
}

}
