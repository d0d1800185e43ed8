// The only file of ParticleAO that includes OpenVDB (see ParticleAOVDBFile.h for why).
//
// Each grid is built in three steps:
//   1. threshold: with a background tolerance t > 0, values with |v| <= t are set to 0 in a copy
//      (so that they read back as exactly the background, and no other value is changed);
//   2. tools::copyFromDense with tolerance 0: in parallel, one 8^3 leaf per block of the index box;
//      voxels equal to the background (0) become inactive, leaves of one constant value become
//      tiles, and leaves with nothing active are dropped;
//   3. tools::prune with tolerance 0: internal nodes whose children are all one constant tile
//      collapse further. Both prunes are exact: no value is changed, only how it is stored.
// Dense mode instead uses copyFromDense with a negative tolerance: nothing compares equal to the
// background or to its neighbours, so every voxel is active and stored in a leaf.
//
// The file is written through our own std::ofstream with stream exceptions on: io::File::write
// does not check the stream after writing, so a full disk would otherwise go unnoticed.
#include "ParticleAOVDBFile.h"

#include <openvdb/io/Archive.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>

namespace particleao
{
namespace
{

// Archive::write(std::ostream&, ..., seekable, ...) is protected; io::File would open its own
// stream. Seekable = true writes the grid offsets that io::File expects (random access, delayed
// loading), exactly as io::File::write does.
class StreamArchive : public openvdb::io::Archive
{
public:
  void WriteTo(std::ostream& os, const openvdb::GridCPtrVec& grids, const openvdb::MetaMap& meta) const
  {
    this->Archive::write(os, grids, /*seekable=*/true, meta);
  }
};

void InsertMeta(openvdb::MetaMap& map, const VDBMetaMap& values)
{
  for (const auto& kv : values)
  {
    if (const auto* s = std::get_if<std::string>(&kv.second))
    {
      map.insertMeta(kv.first, openvdb::StringMetadata(*s));
    }
    else if (const auto* i = std::get_if<std::int64_t>(&kv.second))
    {
      map.insertMeta(kv.first, openvdb::Int64Metadata(*i));
    }
    else
    {
      map.insertMeta(kv.first, openvdb::DoubleMetadata(std::get<double>(kv.second)));
    }
  }
}

// Index (i,j,k) -> world origin + D (i sx, j sy, k sz): VTK's point (i,j,k). OpenVDB's index is
// the voxel centre, so the voxel sits where the vtkImageData point is.
openvdb::math::Transform::Ptr MakeTransform(const VDBGrid& g)
{
  const double* d = g.Direction;
  const bool identity = d[0] == 1 && d[1] == 0 && d[2] == 0 && d[3] == 0 && d[4] == 1 &&
    d[5] == 0 && d[6] == 0 && d[7] == 0 && d[8] == 1;
  const bool uniform = g.Spacing[0] == g.Spacing[1] && g.Spacing[1] == g.Spacing[2] && g.Spacing[0] > 0;
  const openvdb::Vec3d origin(g.Origin[0], g.Origin[1], g.Origin[2]);
  if (identity && uniform)
  {
    // A uniform scale + translation map, the kind most tools (Houdini, Blender) expect.
    openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(g.Spacing[0]);
    xform->postTranslate(origin);
    return xform;
  }
  // OpenVDB multiplies row vectors: world = index * M, so row r of M is the world image of
  // index axis r, i.e. column r of D scaled by spacing r.
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m(r, c) = d[c * 3 + r] * g.Spacing[r];
    }
  }
  m.setTranslation(origin);
  return openvdb::math::Transform::createLinearTransform(m);
}

openvdb::FloatGrid::Ptr MakeGrid(const VDBGrid& g, const VDBWriteSettings& settings)
{
  const openvdb::CoordBBox box(openvdb::Coord(g.Extent[0], g.Extent[2], g.Extent[4]),
    openvdb::Coord(g.Extent[1], g.Extent[3], g.Extent[5]));
  const std::size_t count = std::size_t(box.volume());
  auto grid = openvdb::FloatGrid::create(/*background=*/0.0f);

  const float* values = g.Values;
  std::vector<float> thresholded;
  const float tolerance = settings.Dense ? -1.0f : 0.0f;
  if (!settings.Dense && settings.BackgroundTolerance > 0)
  {
    const float t = float(settings.BackgroundTolerance);
    thresholded.assign(values, values + count);
    for (float& v : thresholded)
    {
      v = std::abs(v) <= t ? 0.0f : v;
    }
    values = thresholded.data();
  }
  // Dense only reads through the pointer (copyFromDense); XYZ = x fastest, VTK's order.
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(box, const_cast<float*>(values));
  openvdb::tools::copyFromDense(dense, *grid, tolerance);
  if (!settings.Dense)
  {
    openvdb::tools::prune(grid->tree(), 0.0f);
  }

  grid->setName(g.Name);
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  grid->setTransform(MakeTransform(g));
  grid->setSaveFloatAsHalf(settings.HalfFloat);
  if (!settings.Creator.empty())
  {
    grid->setCreator(settings.Creator);
  }
  InsertMeta(*grid, g.Metadata);
  return grid;
}

}

bool WriteVDB(const std::string& path, const std::vector<VDBGrid>& grids,
  const VDBWriteSettings& settings, VDBWriteResult& result, std::string& error)
{
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });

  result = VDBWriteResult();
  openvdb::GridCPtrVec vdbGrids;
  try
  {
    for (const VDBGrid& g : grids)
    {
      openvdb::FloatGrid::Ptr grid = MakeGrid(g, settings);
      result.ActiveVoxels.push_back(grid->activeVoxelCount());
      result.LeafNodes.push_back(grid->tree().leafCount());
      result.ActiveTiles.push_back(grid->tree().activeTileCount());
      vdbGrids.push_back(grid);
    }
  }
  catch (const std::exception& e)
  {
    result.Failure = VDBFailure::Other;
    error = std::string("building the OpenVDB grids failed: ") + e.what();
    return false;
  }

  std::ofstream file(path, std::ios_base::out | std::ios_base::binary | std::ios_base::trunc);
  if (!file)
  {
    const int code = errno;
    result.Failure = VDBFailure::Open;
    error = "could not create " + path + " (" + (code ? std::strerror(code) : "unknown error") + ")";
    return false;
  }
  // From here on, the first failed write throws instead of silently failing the rest.
  file.exceptions(std::ios_base::failbit | std::ios_base::badbit);
  try
  {
    openvdb::MetaMap meta;
    InsertMeta(meta, settings.FileMetadata);
    errno = 0;
    StreamArchive().WriteTo(file, vdbGrids, meta);
    file.flush();
    file.close();
  }
  catch (const std::ios_base::failure&)
  {
    const int code = errno;
    result.Failure = VDBFailure::Write;
    error = "writing " + path + " failed part-way (" +
      (code ? std::strerror(code) : "I/O error") + ")";
    return false;
  }
  catch (const std::exception& e)
  {
    result.Failure = VDBFailure::Other;
    error = "OpenVDB could not write " + path + ": " + e.what();
    return false;
  }
  return true;
}

}
