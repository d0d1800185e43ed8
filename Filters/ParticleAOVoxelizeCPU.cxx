// CPU reference of the voxelizer: gather through the CPU hash grid, with the same coverage text
// as the shaders (glsl/Coverage*.glsl compiled as C++ through ParticleAOGLSLShim.h).
#include "ParticleAOGLSLShim.h"
#include "ParticleAOVoxelizerKernels.h"

#include "vtkSMPTools.h"

namespace particleao
{

std::vector<float> GatherCPU(
  const HashGridCPU& grid, const VoxelizeFrame& frame, const VoxelizeSettings& settings)
{
  const VoxelGridLayout& vox = frame.Voxels;
  const HashGridLayout& cells = frame.Cells;
  std::vector<float> density(vox.NumberOfVoxels(), 0.0f);
  const float h = frame.VoxelSize;
  const float invH = 1.0f / h;
  const std::size_t nx = vox.Dims[0], ny = vox.Dims[1];
  // One z-slab of voxels per task; each voxel visits the cells its grown cube reaches. Cell
  // ranges use the same float products as the shader (ParticleAOCellOf).
  vtkSMPTools::For(0, vox.Dims[2], [&](vtkIdType zBegin, vtkIdType zEnd) {
    for (vtkIdType k = zBegin; k < zEnd; ++k)
    {
      for (std::size_t j = 0; j < ny; ++j)
      {
        for (std::size_t i = 0; i < nx; ++i)
        {
          const glm::vec3 lo = glm::vec3(frame.VoxelOffset[0], frame.VoxelOffset[1],
                                 frame.VoxelOffset[2]) +
            glm::vec3(float(int(i) + frame.IndexOffset[0]), float(int(j) + frame.IndexOffset[1]),
              float(int(k) + frame.IndexOffset[2])) * h;
          float loMinus[3], hiPlus[3];
          for (int a = 0; a < 3; ++a)
          {
            loMinus[a] = lo[a] - frame.MaxRadius;
            hiPlus[a] = lo[a] + h + frame.MaxRadius;
          }
          int c0[3], c1[3];
          for (int a = 0; a < 3; ++a)
          {
            c0[a] = cells.CellAxis(loMinus[a], a);
            c1[a] = cells.CellAxis(hiPlus[a], a);
          }
          glm::uint sum = 0u; // fixed point, as the shader
          for (int z = c0[2]; z <= c1[2]; ++z)
          {
            for (int y = c0[1]; y <= c1[1]; ++y)
            {
              const std::size_t row = c0[0] + std::size_t(cells.Dims[0]) * (y + std::size_t(cells.Dims[1]) * z);
              const std::uint32_t first = grid.CellStarts[row];
              const std::uint32_t last = grid.CellStarts[row + (c1[0] - c0[0]) + 1];
              for (std::uint32_t p = first; p < last; ++p)
              {
                const float* q = &grid.SortedParticles[4 * std::size_t(p)];
                sum = pao_glsl::paoAddFixed(sum, pao_glsl::paoToFixed(pao_glsl::paoVoxelCoverage(
                  glm::vec4(q[0], q[1], q[2], q[3]), lo, invH, settings.SamplesPerAxis)));
              }
            }
          }
          density[i + nx * (j + ny * k)] = pao_glsl::paoFixedToDensity(sum);
        }
      }
    }
  });
  return density;
}

std::vector<float> ScatterCPU(const float* particles, std::size_t count, const VoxelizeFrame& frame,
  const VoxelizeSettings& settings)
{
  const VoxelGridLayout& vox = frame.Voxels;
  std::vector<float> density(vox.NumberOfVoxels(), 0.0f);
  const glm::vec3 offset(frame.VoxelOffset[0], frame.VoxelOffset[1], frame.VoxelOffset[2]);
  const float h = frame.VoxelSize;
  const float invH = 1.0f / h;
  const std::size_t nx = vox.Dims[0], ny = vox.Dims[1];
  for (std::size_t p = 0; p < count; ++p)
  {
    const glm::vec4 q(particles[4 * p], particles[4 * p + 1], particles[4 * p + 2], particles[4 * p + 3]);
    // The voxel box of the sphere, as VoxelizeScatter.glsl computes it.
    const glm::vec3 rel = (glm::vec3(q) - offset) * invH -
      glm::vec3(float(frame.IndexOffset[0]), float(frame.IndexOffset[1]), float(frame.IndexOffset[2]));
    const float r = q.w * invH;
    int v0[3], v1[3];
    bool outside = false;
    for (int a = 0; a < 3; ++a)
    {
      outside = outside || rel[a] + r < 0.0f || rel[a] - r >= float(vox.Dims[a]);
      v0[a] = std::min(std::max(int(std::floor(rel[a] - r)), 0), vox.Dims[a] - 1);
      v1[a] = std::min(std::max(int(std::floor(rel[a] + r)), 0), vox.Dims[a] - 1);
    }
    if (outside)
    {
      continue;
    }
    for (int z = v0[2]; z <= v1[2]; ++z)
    {
      for (int y = v0[1]; y <= v1[1]; ++y)
      {
        for (int x = v0[0]; x <= v1[0]; ++x)
        {
          const glm::vec3 lo = offset +
            glm::vec3(float(x + frame.IndexOffset[0]), float(y + frame.IndexOffset[1]),
              float(z + frame.IndexOffset[2])) * h;
          density[x + nx * (y + ny * std::size_t(z))] +=
            pao_glsl::paoVoxelCoverage(q, lo, invH, settings.SamplesPerAxis);
        }
      }
    }
  }
  for (float& d : density)
  {
    d = std::min(d, 1.0f);
  }
  return density;
}

}
