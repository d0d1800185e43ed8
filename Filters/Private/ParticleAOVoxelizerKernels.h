/**
 * @file ParticleAOVoxelizerKernels.h
 * @brief Voxel density from spheres (gather or scatter), its clamp and its mip pyramid, on the CPU
 * and on the GPU.
 *
 * Definitions (DESIGN.md): voxel (i,j,k) is the cube [o + (i,j,k)h, o + (i+1,j+1,k+1)h];
 * c(p,v) = |sphere(p) ∩ cube(v)| / h³ (Exact) or the fraction of k³ sub-samples inside (Sampled);
 * d(v) = min(1, Σ_p c(p,v)); level L+1 = mean of the 2×2×2 children of level L, a child outside
 * an odd-sized level counting 0. The coverage formula is one text (glsl/ParticleAOCoverage*.glsl) compiled
 * by both backends.
 */
#ifndef ParticleAOVoxelizerKernels_h
#define ParticleAOVoxelizerKernels_h

#include "ParticleAOHashGridKernels.h"
#include "ParticleAOVoxelGrid.h" // VoxelGridLayout, the grid and pyramid shapes
#include "particleaoFiltersModule.h" // For export macro

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace particleao
{

/// What to compute: samplesPerAxis 0 = Exact coverage, k > 0 = Sampled(k). LoopBudget: the most
/// loop iterations one shader invocation may run (0 = no limit). Mesa's llvmpipe stops all loops
/// of an invocation after 65,535 iterations in total, silently; with a budget the GPU kernels
/// split their work (gather: passes over each voxel's candidates; scatter: tiles of each
/// particle's voxel box) so that no invocation comes near it.
struct VoxelizeSettings
{
  int SamplesPerAxis = 0;
  unsigned int LoopBudget = 0;
  /// Invocations that llvmpipe runs in lockstep (its vector width / 32 bits). A gather charges
  /// each candidate by what it costs its own voxel, but lanes in lockstep pay for the dearest
  /// lane at every candidate, so the gather's budget is LoopBudget / SimdLanes.
  unsigned int SimdLanes = 1;
};

/// Worst-case loop iterations of one coverage evaluation, each loop's exit test counted as one:
/// Exact (ParticleAOCoverageExact.glsl: 6 faces x up to 4 chords x the thin-segment series' 6 x (16 + 1),
/// plus the edge and axis loops) and Sampled(k) (k^3 + k^2 + k + 1 iterations, doubled).
unsigned int CoverageLoopIterations(int samplesPerAxis);

/// The loop budget for a GL renderer: 30,000 for llvmpipe and softpipe (half their 65,535:
/// measured, 60,000 was not safe: the count includes iterations this estimate cannot see),
/// 0 (none) otherwise; PARTICLEAO_LOOP_BUDGET in the environment overrides it.
unsigned int LoopBudgetFor(const std::string& renderer);

/// Lanes in lockstep for a GL renderer: llvmpipe's "(LLVM x, 256 bits)" gives 256 / 32 = 8;
/// 1 for anything else.
unsigned int SimdLanesFor(const std::string& renderer);

/// Where a voxel grid sits in a hash grid's frame: the voxel origin minus the hash-grid origin
/// (computed in double, then float), the voxel edge, and the hash grid's cells. The kernels
/// compute the box `Voxels` of the grid, whose first voxel is `IndexOffset` in the grid (0 for
/// the whole grid; a rank's share for vtkPParticleVoxelizer): voxel (i,j,k) of the box is the
/// cube at VoxelOffset + (IndexOffset + (i,j,k)) h, the same floats whatever the box.
struct VoxelizeFrame
{
  float VoxelOffset[3] = { 0, 0, 0 };
  int IndexOffset[3] = { 0, 0, 0 };
  float VoxelSize = 1.0f;
  float MaxRadius = 0.0f;
  VoxelGridLayout Voxels;
  HashGridLayout Cells;
};

VoxelizeFrame MakeVoxelizeFrame(
  const VoxelGridLayout& voxels, const HashGridLayout& cells, double maxRadius);

/// The frame restricted to the voxels extent[0..1] x extent[2..3] x extent[4..5] (inclusive
/// indices into frame.Voxels, which must be the whole grid).
VoxelizeFrame RestrictFrame(const VoxelizeFrame& frame, const int extent[6]);

/// Threads the CPU kernels run: PARTICLEAO_NUM_THREADS, else VTK_SMP_MAX_THREADS, else every
/// hardware thread (VTK's default SMP backend here is Sequential).
PARTICLEAOFILTERS_EXPORT int CPUThreads();

/// Identical spheres merged per hash-grid cell (identical spheres share a cell): each unique
/// sphere's position in the grid's sorted order, its multiplicity (how many identical spheres it
/// stands for), and the cells' starts in this list.
struct UniqueSpheres
{
  std::vector<std::uint32_t> Index;
  std::vector<std::uint32_t> Count;
  std::vector<std::uint32_t> CellStarts;
};

/// The identical spheres of `grid`: same four doubles of `exact` (4 per sorted particle), or,
/// when `exact` is null, the same four floats of the grid. Within a cell the first of a run in
/// sorted position is kept, so the result does not depend on the sort. Used by the CPU Exact
/// kernel and, before the GPU sees them, by vtkParticleHashGrid::SetMergeDuplicates.
PARTICLEAOFILTERS_EXPORT UniqueSpheres MergeDuplicates(
  const HashGridCPU& grid, const double* exact, int threads);

/// What GatherOctantCPU did.
struct OctantGatherStats
{
  int Threads = 0;
  long long Tiles = 0;
  bool DoubleInput = false;       ///< corners from the double input
  long long UniqueSpheres = 0;    ///< spheres after merging identical ones
  long long MergedDuplicates = 0; ///< spheres merged into an identical one
  long long SphereTileVisits = 0; ///< (sphere, tile) pairs evaluated
  long long SaturatedSkips = 0;   ///< (sphere, voxel) pairs met with the voxel full already
};

/// Exact coverage on every core: tiles of voxels over the hash grid's spheres, the coverage as the
/// 8-corner difference of the octant volume (ParticleAOOctantVolume.h) in double, summed in the
/// fixed point of glsl/ParticleAOFixedPoint.glsl (bits independent of order, tiles and threads), saturated
/// voxels and duplicate spheres skipped. `exact` (may be null): the spheres in double, 4 per
/// sorted particle (centre relative to the voxel grid's origin, radius), with the voxel edge
/// `spacing`: then the corners are exact to double rounding, where the grid's float positions
/// (relative to the hash-grid origin) are off by up to half an ulp of the coordinate: 3e-5
/// voxels at r/h = 1000. Returns d(v). Throws std::bad_alloc when memory runs out.
std::vector<float> GatherOctantCPU(const HashGridCPU& grid, const VoxelizeFrame& frame,
  const double* exact, double spacing, OctantGatherStats* stats = nullptr);

/// CPU reference: gather through the CPU hash grid (z-slabs on CPUThreads() threads), summing in the
/// shader's fixed point (glsl/ParticleAOFixedPoint.glsl), so the bits do not depend on particle order.
/// Returns d(v).
std::vector<float> GatherCPU(
  const HashGridCPU& grid, const VoxelizeFrame& frame, const VoxelizeSettings& settings);

/// CPU scatter: each particle (float4 relative to the hash-grid origin, as in `frame`) adds its
/// coverage to the voxels its box touches; one thread, input order. Cheap where gathering is not:
/// a few huge particles. Returns d(v) (clamped).
std::vector<float> ScatterCPU(const float* particles, std::size_t count, const VoxelizeFrame& frame,
  const VoxelizeSettings& settings);

/// Throws std::runtime_error naming the largest resolution that fits when a density grid of
/// `bytes` (level 0, one buffer or texture) exceeds `maxBytes` (the GL context's
/// GL_MAX_SHADER_STORAGE_BLOCK_SIZE; 0 = no limit). The GPU voxelizer checks its buffers with it,
/// and the AO scene checks with it before voxelizing on the CPU for a texture of that size.
void CheckDensityGridFits(std::size_t bytes, long long maxBytes, const VoxelGridLayout& voxels);

/// The GPU voxelizer; call with the hash grid's GL context current. Throws std::runtime_error
/// with the reason (GL error, a buffer beyond `maxBufferBytes`).
class VoxelizerGPU
{
public:
  enum class Method
  {
    Gather,
    Scatter,       ///< particles in input order
    ScatterSorted  ///< particles in hash-grid cell order
  };

  VoxelizerGPU();
  ~VoxelizerGPU();
  VoxelizerGPU(const VoxelizerGPU&) = delete;
  VoxelizerGPU& operator=(const VoxelizerGPU&) = delete;

  /// Level 0 density by `method` (then clamped); `atomicFloat` picks the scatter's float
  /// atomics (GL_NV_shader_atomic_float) over its compare-and-swap fallback. Adds the time to
  /// `voxelizeMs`. `multiplicities` (empty: each particle counts once): per particle of `grid`
  /// in its input order, how many identical spheres it stands for (merged duplicates); its
  /// coverage counts that many times.
  void Voxelize(const HashGridGPU& grid, const VoxelizeFrame& frame,
    const VoxelizeSettings& settings, Method method, bool atomicFloat, long long maxBufferBytes,
    double& voxelizeMs, const std::vector<std::uint32_t>& multiplicities = {});
  /// Polydisperse input: gather the small particles through their own (fine) hash grid, scatter
  /// the few large ones from theirs, then clamp. Both frames share one voxel grid.
  void VoxelizeSplit(const HashGridGPU& small, const VoxelizeFrame& smallFrame,
    const HashGridGPU& large, const VoxelizeFrame& largeFrame, const VoxelizeSettings& settings,
    bool atomicFloat, long long maxBufferBytes, double& voxelizeMs);
  /// The mip levels from level 0, on the GPU.
  void BuildPyramid(int levels, double& pyramidMs);
  /// After BuildPyramid: the directional opacity pyramid of the same levels (3 floats per voxel,
  /// as BuildDirectionalPyramidCPU, ParticleAOVoxelGrid.h), on the GPU.
  void BuildDirectionalPyramid(double& pyramidMs);
  /// GL buffer of directional level `i` (0 before BuildDirectionalPyramid).
  unsigned int DirectionalLevelBuffer(std::size_t i) const;
  /// Every level, read back.
  std::vector<std::vector<float>> ReadLevels() const;
  /// Level `i`, read back.
  std::vector<float> ReadLevel(std::size_t i) const;
  /// Dimensions of each level of the last BuildPyramid.
  const std::vector<std::array<int, 3>>& LevelDims() const;
  /// GL buffer of level `i` (float per voxel) for kernels that read it (the AO mapper).
  unsigned int LevelBuffer(std::size_t i) const;
  std::size_t GPUBytes() const;
  /// Passes the last gather needed (1 unless a loop budget split it; 0 for a scatter).
  int GatherPasses() const;
  void Release();

  struct Internals; // defined in ParticleAOVoxelizeGPU.cxx

private:
  std::unique_ptr<Internals> Impl;
};

}

#endif
