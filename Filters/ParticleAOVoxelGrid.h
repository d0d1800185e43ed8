/**
 * @file ParticleAOVoxelGrid.h
 * @brief The voxel grid of DESIGN.md and its pyramid's shape: what vtkParticleVoxelizer and
 * vtkPParticleVoxelizer (ParticleAO::FiltersParallel) both lay out, crop and coarsen.
 *
 * A header of ParticleAO::Filters for other modules (installed). The voxelize kernels themselves
 * are private (Private/ParticleAOVoxelizerKernels.h).
 */
#ifndef ParticleAOVoxelGrid_h
#define ParticleAOVoxelGrid_h

#include "particleaoFiltersModule.h" // For export macro

#include <array>
#include <cstddef>
#include <vector>

namespace particleao
{
/// The voxel grid of DESIGN.md.
struct VoxelGridLayout
{
  double Origin[3] = { 0, 0, 0 }; ///< min corner o of voxel (0,0,0)
  double Spacing = 1.0;           ///< voxel edge h
  int Dims[3] = { 1, 1, 1 };
  std::size_t NumberOfVoxels() const
  {
    return std::size_t(this->Dims[0]) * std::size_t(this->Dims[1]) * std::size_t(this->Dims[2]);
  }
};

/// h = longest edge / resolution, dims = max(1, ceil(edge / h)). Empty or degenerate bounds give a
/// 1×1×1 grid of edge 1 at the bounds' minimum.
PARTICLEAOFILTERS_EXPORT VoxelGridLayout ComputeVoxelGrid(const double bounds[6], int resolution);

/// Dimensions of each pyramid level, level 0 first, down to 1×1×1 or `levels` levels (0 = all).
PARTICLEAOFILTERS_EXPORT std::vector<std::array<int, 3>> PyramidDims(const int dims[3], int levels);

/// The sub-box extent[6] (inclusive indices into a grid of `dims`) of `values`, x fastest.
PARTICLEAOFILTERS_EXPORT std::vector<float> CropBox(const std::vector<float>& values, const int dims[3], const int extent[6]);

/// CPU pyramid: levels[0] = `level0` (moved in), then each coarser level.
PARTICLEAOFILTERS_EXPORT std::vector<std::vector<float>> BuildPyramidCPU(std::vector<float> level0, const int dims[3], int levels);

/// CPU directional opacity pyramid: 3 floats per voxel (x fastest), the opacity of a traversal of
/// the voxel along x, y and z. Level 0 is the density in all three; a coarser voxel's opacity
/// along axis a is 1 - the mean over its 4 child pairs along a of the pair's transmittance (the
/// product of the two children's); a child outside the fine level counts 0.
PARTICLEAOFILTERS_EXPORT std::vector<std::vector<float>> BuildDirectionalPyramidCPU(const std::vector<float>& level0, const int dims[3], int levels);

}

#endif
