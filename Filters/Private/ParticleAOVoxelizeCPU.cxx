// The CPU voxelizer.
//  * Exact coverage (GatherOctantCPU): tiles of voxels, one thread per tile (all cores), each tile
//    visiting the spheres of the hash-grid cells its box reaches (grown by the largest radius). A
//    sphere's coverage of the tile's voxels is the inclusion–exclusion of the octant volume at the
//    voxel corners (ParticleAOOctantVolume.h), in double: OctantBoxCoverage tabulates the
//    transcendental pair terms once per sphere and tile and V at its corners (vectorized), takes
//    the differences layer by layer and row by row, and adds each row to the tile's sums in one
//    vectorized loop; voxels wholly inside count 1 and outside 0 whatever the formula says, rows
//    outside the sphere are skipped whole. Coverages add in the saturating fixed point of
//    glsl/ParticleAOFixedPoint.glsl (a voxel whose sum reached 1 stays 1: min(1, sum)), and identical
//    spheres (same four floats) are merged into one with a multiplicity (n copies of a
//    count v add to min(2^32 - 1, n v) in any order). Each (sphere, voxel) value depends only on
//    the sphere and the voxel's index, so the bits do not depend on tiles, threads or boxes.
//  * Sampled(k) (GatherCPU): the shaders' coverage text (ParticleAOGLSLShim.h), per voxel, z-slabs
//    over all cores; ScatterCPU: one thread, input order.
#include "ParticleAOGLSLShim.h"
#include "ParticleAOOctantVolume.h"
#include "ParticleAOVoxelizerKernels.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

namespace particleao
{

int CPUThreads()
{
  // VTK's default SMP backend in ParaView 5.11's Debian build is Sequential (one thread), so the
  // CPU kernels run their own threads: PARTICLEAO_NUM_THREADS, else VTK_SMP_MAX_THREADS, else
  // every hardware thread.
  for (const char* name : { "PARTICLEAO_NUM_THREADS", "VTK_SMP_MAX_THREADS" })
  {
    if (const char* value = std::getenv(name))
    {
      const int n = std::atoi(value);
      if (n > 0)
      {
        return n;
      }
    }
  }
  return std::max(1, int(std::thread::hardware_concurrency()));
}

namespace
{
// The threads ParallelWorkers starts for `count` items.
int WorkerCount(std::size_t count, int threads)
{
  return int(std::min<std::size_t>(std::size_t(std::max(threads, 1)), std::max<std::size_t>(count, 1)));
}

// Runs work(item, worker) for item in [0, count) on `threads` threads (worker: 0 .. threads - 1,
// the thread's own index, for its scratch memory), items handed out in order; the first
// exception thrown by any item is rethrown here after all threads stopped.
template <typename Work>
void ParallelWorkers(std::size_t count, int threads, Work&& work)
{
  std::atomic<std::size_t> next(0);
  std::atomic<bool> failed(false);
  std::exception_ptr error;
  std::mutex errorMutex;
  auto run = [&](int worker) {
    for (std::size_t item = next++; item < count && !failed; item = next++)
    {
      try
      {
        work(item, worker);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(errorMutex);
        if (!error)
        {
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };
  const int n = WorkerCount(count, threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t)
  {
    pool.emplace_back(run, t);
  }
  run(0);
  for (std::thread& t : pool)
  {
    t.join();
  }
  if (error)
  {
    std::rethrow_exception(error);
  }
}

template <typename Work>
void ParallelItems(std::size_t count, int threads, Work&& work)
{
  ParallelWorkers(count, threads, [&](std::size_t item, int) { work(item); });
}

}

// `exact` (4 doubles per sorted particle) or else the grid's floats decide what is identical.
UniqueSpheres MergeDuplicates(const HashGridCPU& grid, const double* exact, int threads)
{
  const std::size_t cells = grid.CellStarts.size() - 1;
  UniqueSpheres u;
  u.CellStarts.assign(cells + 1, 0);
  std::vector<std::uint32_t> keep(grid.SortedIds.size(), 0); // multiplicity at a run's first, 0 else
  auto key = [&](std::uint32_t p) {
    std::array<std::uint64_t, 4> k{};
    if (exact)
    {
      std::memcpy(k.data(), exact + 4 * std::size_t(p), sizeof(k));
    }
    else
    {
      for (int a = 0; a < 4; ++a)
      {
        std::uint32_t bits;
        std::memcpy(&bits, &grid.SortedParticles[4 * std::size_t(p) + a], sizeof(bits));
        k[a] = bits;
      }
    }
    return k;
  };
  const std::size_t chunk = 4096;
  ParallelItems((cells + chunk - 1) / chunk, threads, [&](std::size_t item) {
    std::vector<std::uint32_t> order;
    for (std::size_t c = item * chunk; c < std::min(cells, (item + 1) * chunk); ++c)
    {
      const std::uint32_t first = grid.CellStarts[c], last = grid.CellStarts[c + 1];
      if (last - first == 1)
      {
        keep[first] = 1;
      }
      if (last - first <= 1)
      {
        u.CellStarts[c + 1] = last - first;
        continue;
      }
      order.resize(last - first);
      for (std::uint32_t p = first; p < last; ++p)
      {
        order[p - first] = p;
      }
      // Ties broken by position, so that the kept representative does not depend on the sort.
      std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const auto ka = key(a), kb = key(b);
        return ka != kb ? ka < kb : a < b;
      });
      std::uint32_t uniques = 0;
      for (std::size_t i = 0; i < order.size();)
      {
        std::size_t j = i + 1;
        while (j < order.size() && key(order[j]) == key(order[i]))
        {
          ++j;
        }
        keep[order[i]] = std::uint32_t(j - i);
        ++uniques;
        i = j;
      }
      u.CellStarts[c + 1] = uniques;
    }
  });
  for (std::size_t c = 0; c < cells; ++c)
  {
    u.CellStarts[c + 1] += u.CellStarts[c];
  }
  u.Index.resize(u.CellStarts[cells]);
  u.Count.resize(u.CellStarts[cells]);
  ParallelItems((cells + chunk - 1) / chunk, threads, [&](std::size_t item) {
    for (std::size_t c = item * chunk; c < std::min(cells, (item + 1) * chunk); ++c)
    {
      std::uint32_t out = u.CellStarts[c];
      for (std::uint32_t p = grid.CellStarts[c]; p < grid.CellStarts[c + 1]; ++p)
      {
        if (keep[p])
        {
          u.Index[out] = p;
          u.Count[out++] = keep[p];
        }
      }
    }
  });
  return u;
}

std::vector<float> GatherOctantCPU(const HashGridCPU& grid, const VoxelizeFrame& frame,
  const double* exact, double spacing, OctantGatherStats* stats)
{
  const VoxelGridLayout& vox = frame.Voxels;
  const HashGridLayout& cells = frame.Cells;
  const int threads = CPUThreads();
  std::vector<float> density(vox.NumberOfVoxels(), 0.0f);
  const UniqueSpheres spheres = MergeDuplicates(grid, exact, threads);

  // Tiles: the largest edge that still gives every thread two tiles (a sphere across tiles
  // builds its tables once per tile: large tiles waste less), 32 at least.
  int tileEdge = 32, tiles[3];
  for (int edge : { 96, 64, 48 })
  {
    std::size_t count = 1;
    for (int a = 0; a < 3; ++a)
    {
      count *= std::size_t((vox.Dims[a] + edge - 1) / edge);
    }
    if (count >= 2 * std::size_t(threads))
    {
      tileEdge = edge;
      break;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    tiles[a] = (vox.Dims[a] + tileEdge - 1) / tileEdge;
  }
  const std::size_t tileCount = std::size_t(tiles[0]) * tiles[1] * tiles[2];
  // Voxel corners: line i of axis a at lineOrigin[a] + (IndexOffset[a] + i) h, the centres
  // relative to the same origin: the voxel grid's (double input) or the hash grid's (floats).
  const double h = exact ? spacing : double(frame.VoxelSize);
  double lineOrigin[3];
  for (int a = 0; a < 3; ++a)
  {
    lineOrigin[a] = exact ? 0.0 : double(frame.VoxelOffset[a]);
  }
  std::atomic<long long> visits(0), saturatedSkips(0);

  // Scratch per worker, reused from tile to tile (a tile's sums are megabytes: fresh ones cost
  // page faults and the kernel's zeroing each time).
  struct Scratch
  {
    std::vector<std::uint32_t> Sum;
    OctantBoxCoverage Box;
    std::vector<double> Lines[3];
  };
  std::vector<Scratch> scratch(std::size_t(WorkerCount(tileCount, threads)));
  ParallelWorkers(tileCount, threads, [&](std::size_t tile, int worker) {
    int lo[3], hi[3]; // voxel indices of the tile, inclusive
    std::size_t rest = tile;
    for (int a = 0; a < 3; ++a)
    {
      const int t = int(rest % tiles[a]);
      rest /= tiles[a];
      lo[a] = t * tileEdge;
      hi[a] = std::min(vox.Dims[a], lo[a] + tileEdge) - 1;
    }
    const int tx = hi[0] - lo[0] + 1, ty = hi[1] - lo[1] + 1, tz = hi[2] - lo[2] + 1;
    std::vector<std::uint32_t>& sum = scratch[worker].Sum;
    sum.assign(std::size_t(tx) * ty * tz, 0u);
    OctantBoxCoverage& box = scratch[worker].Box;
    std::vector<double>* lines = scratch[worker].Lines;
    long long tileVisits = 0, tileSkips = 0;
    // The cells whose particles may touch the tile (same float products as GatherCPU).
    int c0[3], c1[3];
    for (int a = 0; a < 3; ++a)
    {
      const float first = frame.VoxelOffset[a] + float(lo[a] + frame.IndexOffset[a]) * frame.VoxelSize;
      const float last = frame.VoxelOffset[a] + float(hi[a] + 1 + frame.IndexOffset[a]) * frame.VoxelSize;
      c0[a] = cells.CellAxis(first - frame.MaxRadius, a);
      c1[a] = cells.CellAxis(last + frame.MaxRadius, a);
    }
    for (int cz = c0[2]; cz <= c1[2]; ++cz)
    {
      for (int cy = c0[1]; cy <= c1[1]; ++cy)
      {
        const std::size_t row = c0[0] + std::size_t(cells.Dims[0]) * (cy + std::size_t(cells.Dims[1]) * cz);
        const std::uint32_t first = spheres.CellStarts[row];
        const std::uint32_t last = spheres.CellStarts[row + (c1[0] - c0[0]) + 1];
        for (std::uint32_t p = first; p < last; ++p)
        {
          const std::size_t index = spheres.Index[p];
          double q[4];
          for (int a = 0; a < 4; ++a)
          {
            q[a] = exact ? exact[4 * index + a] : double(grid.SortedParticles[4 * index + a]);
          }
          const double R = q[3] / h;
          if (!(R > 0.0))
          {
            continue;
          }
          // The sphere's voxel box within the tile.
          int v0[3], v1[3];
          bool empty = false;
          for (int a = 0; a < 3; ++a)
          {
            const double rel = (q[a] - lineOrigin[a]) / h - frame.IndexOffset[a];
            v0[a] = int(std::max(std::floor(rel - R), double(lo[a])));
            v1[a] = int(std::min(std::floor(rel + R), double(hi[a])));
            empty = empty || v0[a] > v1[a];
          }
          if (empty)
          {
            continue;
          }
          ++tileVisits;
          // The box's corner lines relative to the centre, in voxels: line i of axis a from the
          // same expression whatever the box, so that a (sphere, voxel) value has the same bits
          // in every tile.
          int n[3];
          const double* lineData[3];
          for (int a = 0; a < 3; ++a)
          {
            n[a] = v1[a] - v0[a] + 1;
            lines[a].resize(std::size_t(n[a]) + 1);
            for (int l = 0; l <= n[a]; ++l)
            {
              lines[a][l] = (lineOrigin[a] + double(frame.IndexOffset[a] + v0[a] + l) * h - q[a]) / h;
            }
            lineData[a] = lines[a].data();
          }
          box.Set(R, lineData, n);
          const std::uint64_t copies = spheres.Count[p];
          for (int k = 0; k < n[2]; ++k)
          {
            for (int j = 0; j < n[1]; ++j)
            {
              std::uint32_t* out = &sum[(v0[0] - lo[0]) +
                std::size_t(tx) * ((v0[1] + j - lo[1]) + std::size_t(ty) * (v0[2] + k - lo[2]))];
              tileSkips += box.AddRow(j, k, copies, out);
            }
          }
        }
      }
    }
    for (int k = 0; k < tz; ++k)
    {
      for (int j = 0; j < ty; ++j)
      {
        for (int i = 0; i < tx; ++i)
        {
          density[(lo[0] + i) + std::size_t(vox.Dims[0]) * ((lo[1] + j) + std::size_t(vox.Dims[1]) * (lo[2] + k))] =
            pao_glsl::paoFixedToDensity(sum[i + std::size_t(tx) * (j + std::size_t(ty) * k)]);
        }
      }
    }
    visits += tileVisits;
    saturatedSkips += tileSkips;
  });
  if (stats)
  {
    stats->Threads = threads;
    stats->Tiles = (long long)(tileCount);
    stats->UniqueSpheres = (long long)(spheres.Count.size());
    stats->DoubleInput = exact != nullptr;
    stats->MergedDuplicates = (long long)(grid.SortedIds.size()) - stats->UniqueSpheres;
    stats->SphereTileVisits = visits;
    stats->SaturatedSkips = saturatedSkips;
  }
  return density;
}

std::vector<float> GatherCPU(
  const HashGridCPU& grid, const VoxelizeFrame& frame, const VoxelizeSettings& settings)
{
  const VoxelGridLayout& vox = frame.Voxels;
  const HashGridLayout& cells = frame.Cells;
  std::vector<float> density(vox.NumberOfVoxels(), 0.0f);
  const float h = frame.VoxelSize;
  const float invH = 1.0f / h;
  const std::size_t nx = vox.Dims[0], ny = vox.Dims[1];
  // One z-slab of voxels per item, on every core; each voxel visits the cells its grown cube reaches. Cell
  // ranges use the same float products as the shader (ParticleAOCellOf).
  ParallelItems(std::size_t(vox.Dims[2]), CPUThreads(), [&](std::size_t k) {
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
    // The voxel box of the sphere, as ParticleAOVoxelizeScatter.glsl computes it.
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
