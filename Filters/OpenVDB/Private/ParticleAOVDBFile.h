/**
 * @file ParticleAOVDBFile.h
 * @brief Writing scalar grids on plain arrays to an OpenVDB file, with no OpenVDB in sight.
 *
 * OpenVDB's headers are heavy (one file that includes them takes 20-30 s to compile), so they
 * stay in ParticleAOVDBFile.cxx alone; vtkParticleVDBWriter fills the plain structs below and
 * calls WriteVDB(). Each VDBGrid becomes one sparse openvdb::FloatGrid (a fog volume, background
 * 0): voxels whose |value| exceeds the background tolerance are active, the rest are background
 * and not stored, and regions of one constant value are stored as tiles instead of voxels.
 */
#ifndef ParticleAOVDBFile_h
#define ParticleAOVDBFile_h

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace particleao
{

/// A metadata value: written as OpenVDB string, int64 or double metadata.
using VDBMetaValue = std::variant<std::string, std::int64_t, double>;
using VDBMetaMap = std::map<std::string, VDBMetaValue>;

/// One scalar grid on a regular lattice, in VTK's conventions.
struct VDBGrid
{
  std::string Name;                       ///< the grid's name in the file
  int Extent[6] = { 0, -1, 0, -1, 0, -1 }; ///< index box (VTK extent, inclusive)
  double Origin[3] = { 0, 0, 0 };         ///< world point of index (0,0,0)
  double Spacing[3] = { 1, 1, 1 };
  /// Row-major 3x3 direction (vtkImageData::GetDirectionMatrix); world = Origin + D (ijk * Spacing).
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  /// One value per index of Extent, x fastest then y then z (vtkImageData's point order).
  const float* Values = nullptr;
  VDBMetaMap Metadata; ///< grid metadata
};

struct VDBWriteSettings
{
  /// Voxels with |value| <= this are background (inactive, not stored, read back as 0).
  double BackgroundTolerance = 0.0;
  /// Store every voxel of the index box as an active voxel, unpruned (vtkOpenVDBWriter's layout);
  /// BackgroundTolerance is then ignored.
  bool Dense = false;
  /// Store voxel values as 16-bit halfs in the file (grids stay float in memory and on reading).
  bool HalfFloat = false;
  std::string Creator;  ///< the grids' "creator" metadata
  VDBMetaMap FileMetadata; ///< file-level metadata
};

/// What went wrong, so that the caller can report the matching vtkErrorCode.
enum class VDBFailure
{
  None,
  Open,  ///< the file could not be created
  Write, ///< writing failed part-way (disk full, file size limit, I/O error)
  Other  ///< anything else OpenVDB reported
};

struct VDBWriteResult
{
  VDBFailure Failure = VDBFailure::None;
  std::vector<std::uint64_t> ActiveVoxels; ///< per grid, tiles included
  std::vector<std::uint64_t> LeafNodes;    ///< per grid
  std::vector<std::uint64_t> ActiveTiles;  ///< per grid: constant regions stored as one value
};

/**
 * Writes `grids` to the file `path` (created or truncated). Returns false and sets `error` (a
 * sentence naming the cause) and `result.Failure` when anything fails; the file may then be
 * partial, and removing it is the caller's business.
 */
bool WriteVDB(const std::string& path, const std::vector<VDBGrid>& grids,
  const VDBWriteSettings& settings, VDBWriteResult& result, std::string& error);

}

#endif
