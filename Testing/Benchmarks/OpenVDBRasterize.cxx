// OpenVDBRasterize -- the OpenVDB peer of the voxelizer benchmark (BenchmarkVoxelizer.py).
//
// A program run by hand (not a test). It reads spheres from a raw little-endian float32 file of
// x y z r records (16 bytes each, as BenchmarkVoxelizer.py writes them) and rasterizes them with
// OpenVDB's point tools into a fog volume of the given voxel size:
//   1. points: a PointDataGrid of the centres (createPointIndexGrid + createPointDataGrid, voxel
//      size from computeVoxelSize(8 points per voxel)) with a float "radius" attribute;
//   2. sdf:    openvdb::points::rasterizeSpheres(points, "radius", 1, halfband) -- narrow-band
//      sphere stamping: the signed distance to the union of the spheres, min_p(|x - c_p| - r_p),
//      in a band of +-halfband voxels around the surface, into a FloatGrid whose index (i,j,k)
//      sits at origin + (i,j,k) h (the voxelizer's point (i,j,k));
//   3. fog (MODE fog, the default): openvdb::tools::sdfToFogVolume(sdf) -- interior 1, exterior 0
//      (inactive), and a linear ramp from 0 at the surface to 1 at halfband voxels inside;
//      planar (MODE planar): every value v of the same SDF, voxels and tiles, active or not,
//      becomes clamp(0.5 - v / h, 0, 1) (tools::foreach, threaded), the background 0 -- the
//      fraction of the voxel's cube behind a plane at distance v from its centre, normal to an
//      axis: coverage where the surface is flat at the voxel's scale.
// Neither is coverage of spheres: fog is a ramp of the distance from the voxel's centre to the
// union's surface; planar takes the surface as a plane; overlapping spheres are not summed (the
// union, not the sum). Fog is the closest ready-made OpenVDB operation ("spheres -> density grid").
//
// Usage: OpenVDBRasterize FILE.xyzr VOXEL_SIZE OX OY OZ [RUNS=3] [HALFBAND=3] [OUT.raw NX NY NZ]
//                         [MODE=fog|planar]
//   (OX, OY, OZ) = world position of index (0,0,0). Prints one line per run and a summary line
//   "median_ms points=.. sdf=.. fog=.. total=.." (wall times, std::chrono::steady_clock; "fog" is
//   the third step in either MODE). With OUT.raw: the last run's values at indices
//   [0, NX) x [0, NY) x [0, NZ), x fastest, float32 (not timed), for the benchmark's error
//   against the voxelizer's Exact density (OUT.raw "-" writes nothing: to give MODE alone).
#include <openvdb/openvdb.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/points/PointRasterizeSDF.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/PointIndexGrid.h>
#include <openvdb/tools/ValueTransformer.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// clamp(0.5 - v / h, 0, 1) of every value of the SDF, in place; background 0 (outside).
void PlanarCoverage(openvdb::FloatGrid& sdf, double h)
{
  const float invH = static_cast<float>(1.0 / h);
  openvdb::tools::foreach(sdf.beginValueAll(), [invH](const openvdb::FloatGrid::ValueAllIter& it) {
    it.setValue(std::min(1.0f, std::max(0.0f, 0.5f - *it * invH)));
  });
  sdf.tree().root().setBackground(0.0f, /*updateChildNodes=*/false);
}
}

int main(int argc, char* argv[])
{
  if (argc < 6)
  {
    std::cerr << "usage: " << argv[0]
              << " FILE.xyzr VOXEL_SIZE OX OY OZ [RUNS=3] [HALFBAND=3] [OUT.raw NX NY NZ] [MODE=fog]\n";
    return 2;
  }
  const double h = std::atof(argv[2]);
  const openvdb::Vec3d origin(std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]));
  const int runs = argc > 6 ? std::max(1, std::atoi(argv[6])) : 3;
  const double halfband = argc > 7 ? std::atof(argv[7]) : 3.0;

  std::ifstream in(argv[1], std::ios::binary | std::ios::ate);
  if (!in)
  {
    std::cerr << "cannot open " << argv[1] << "\n";
    return 1;
  }
  const std::streamsize bytes = in.tellg();
  in.seekg(0);
  std::vector<float> raw(static_cast<std::size_t>(bytes / sizeof(float)));
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(float)));
  const std::size_t n = raw.size() / 4;
  std::vector<openvdb::Vec3R> positions(n);
  std::vector<float> radii(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    positions[i] = openvdb::Vec3R(raw[4 * i], raw[4 * i + 1], raw[4 * i + 2]);
    radii[i] = raw[4 * i + 3];
  }

  const std::string mode = argc > 12 ? argv[12] : "fog";
  if (mode != "fog" && mode != "planar")
  {
    std::cerr << "MODE must be fog or planar, not " << mode << "\n";
    return 2;
  }
  openvdb::initialize();
  const char* outPath = argc > 11 && std::string(argv[8]) != "-" ? argv[8] : nullptr;
  const int outDims[3] = { argc > 11 ? std::atoi(argv[9]) : 0, argc > 11 ? std::atoi(argv[10]) : 0,
    argc > 11 ? std::atoi(argv[11]) : 0 };
  std::vector<double> tPoints, tSdf, tFog, tTotal;
  for (int run = 0; run < runs; ++run)
  {
    const double t0 = NowMs();
    openvdb::points::PointAttributeVector<openvdb::Vec3R> positionsWrapper(positions);
    const float pointVoxelSize = openvdb::points::computeVoxelSize(positionsWrapper, 8);
    openvdb::math::Transform::Ptr pointTransform =
      openvdb::math::Transform::createLinearTransform(pointVoxelSize);
    auto indexGrid = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(
      positionsWrapper, *pointTransform);
    auto points = openvdb::points::createPointDataGrid<openvdb::points::NullCodec,
      openvdb::points::PointDataGrid>(*indexGrid, positionsWrapper, *pointTransform);
    openvdb::points::appendAttribute<float>(points->tree(), "radius");
    openvdb::points::PointAttributeVector<float> radiusWrapper(radii);
    openvdb::points::populateAttribute<openvdb::points::PointDataTree,
      openvdb::tools::PointIndexTree, openvdb::points::PointAttributeVector<float>>(
      points->tree(), indexGrid->tree(), "radius", radiusWrapper);
    const double t1 = NowMs();

    openvdb::math::Transform::Ptr target = openvdb::math::Transform::createLinearTransform(h);
    target->postTranslate(origin);
    openvdb::FloatGrid::Ptr sdf = openvdb::points::rasterizeSpheres<openvdb::points::PointDataGrid,
      float, openvdb::FloatGrid>(*points, "radius", 1.0, halfband, target);
    const double t2 = NowMs();

    if (mode == "fog")
    {
      openvdb::tools::sdfToFogVolume(*sdf);
    }
    else
    {
      PlanarCoverage(*sdf, h);
    }
    const double t3 = NowMs();

    // Not timed: a summary of the fog, so that one can see what came out.
    double sum = 0.0;
    for (auto it = sdf->cbeginValueAll(); it; ++it)
    {
      sum += double(*it) * double(it.getVoxelCount());
    }
    if (outPath && run == runs - 1)
    {
      std::vector<float> dense(std::size_t(outDims[0]) * outDims[1] * outDims[2]);
      auto accessor = sdf->getConstAccessor();
      std::size_t v = 0;
      for (int k = 0; k < outDims[2]; ++k)
        for (int j = 0; j < outDims[1]; ++j)
          for (int i = 0; i < outDims[0]; ++i)
            dense[v++] = accessor.getValue(openvdb::Coord(i, j, k));
      std::ofstream out(outPath, std::ios::binary);
      out.write(reinterpret_cast<const char*>(dense.data()), std::streamsize(dense.size() * sizeof(float)));
    }
    tPoints.push_back(t1 - t0);
    tSdf.push_back(t2 - t1);
    tFog.push_back(t3 - t2);
    tTotal.push_back(t3 - t0);
    std::printf("run %d: points %.1f ms, sdf %.1f ms, fog %.1f ms, total %.1f ms; particles %zu, "
                "active voxels %llu, %s sum x h^3 %.6g\n",
      run, t1 - t0, t2 - t1, t3 - t2, t3 - t0, n,
      static_cast<unsigned long long>(sdf->activeVoxelCount()), mode.c_str(), sum * h * h * h);
  }
  std::printf("median_ms points=%.3f sdf=%.3f fog=%.3f total=%.3f openvdb=%s\n", Median(tPoints),
    Median(tSdf), Median(tFog), Median(tTotal), openvdb::getLibraryVersionString());
  return 0;
}
