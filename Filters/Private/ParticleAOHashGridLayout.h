/**
 * @file ParticleAOHashGridLayout.h
 * @brief Where the hashed uniform grid's cells are, shared by the CPU and GPU kernels.
 *
 * Particles arrive as float32 (x, y, z, r) *relative to the grid origin*: the origin is
 * subtracted in double on the CPU, so data far from the world origin (1e7) keeps its precision.
 * A particle's cell is floor(relative * InvCellSize) per axis, computed in float32 by both the
 * C++ reference (here) and the shader (ParticleAOCellOf in glsl/ParticleAOCommon.glsl), so the
 * two agree to the bit, and clamped to the grid.
 */
#ifndef ParticleAOHashGridLayout_h
#define ParticleAOHashGridLayout_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace particleao
{

/// Settings of a hash grid (vtkParticleHashGrid's ivars).
struct HashGridSettings
{
  /// Cell edge in world units; 0 = automatic: twice the largest radius (the largest diameter),
  /// so a sphere overlaps at most two cells per axis. With all radii 0 the automatic size is the
  /// longest bounds edge / cbrt(particle count), about one particle per cell.
  double CellSize = 0.0;
  /// Largest number of cells; a grid that would need more gets larger cells and a warning.
  std::size_t MaxNumberOfCells = std::size_t(1) << 24;
};

/// The uniform grid: origin, cell edge and cells per axis.
struct HashGridLayout
{
  double Origin[3] = { 0, 0, 0 };
  double CellSize = 1.0;
  float InvCellSize = 1.0f; ///< float(1 / CellSize): the factor both kernels quantize with
  int Dims[3] = { 1, 1, 1 };

  std::size_t NumberOfCells() const
  {
    return std::size_t(this->Dims[0]) * std::size_t(this->Dims[1]) * std::size_t(this->Dims[2]);
  }
  int CellAxis(float relative, int axis) const
  {
    const float q = std::floor(relative * this->InvCellSize);
    return std::min(std::max(static_cast<int>(q), 0), this->Dims[axis] - 1);
  }
  /// Linear cell index x + X * (y + Y * z) of a relative position.
  std::uint32_t CellIndex(const float* relative) const
  {
    const int x = this->CellAxis(relative[0], 0);
    const int y = this->CellAxis(relative[1], 1);
    const int z = this->CellAxis(relative[2], 2);
    return static_cast<std::uint32_t>(
      x + std::size_t(this->Dims[0]) * (y + std::size_t(this->Dims[1]) * z));
  }
};

/**
 * Lay a grid over `bounds` (xmin, xmax, ymin, ...: the box of all spheres). Returns the layout;
 * `warning` is set (non-empty) when the cell count had to be capped, saying by how much and what
 * to do about it.
 */
HashGridLayout ComputeHashGridLayout(const double bounds[6], double maxRadius,
  std::size_t numberOfParticles, const HashGridSettings& settings, std::string& warning);

}

#endif
