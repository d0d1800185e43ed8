// GPU voxelizer: gather or scatter into level 0, clamp, then the mip pyramid (compute shaders).
#include "ParticleAOGLUtilities.h"
#include "ParticleAOVoxelizerKernels.h"

#include "ParticleAOCoverage.h"          // embedded glsl/ParticleAOCoverage.glsl
#include "ParticleAOCoverageExact.h"     // embedded glsl/ParticleAOCoverageExact.glsl
#include "ParticleAOFixedPoint.h"        // embedded glsl/ParticleAOFixedPoint.glsl
#include "ParticleAOPyramidDownsample.h" // embedded glsl/ParticleAOPyramidDownsample.glsl
#include "ParticleAOPyramidDownsampleDirectional.h" // glsl/ParticleAOPyramidDownsampleDirectional.glsl
#include "ParticleAOVoxelizeClamp.h"     // embedded glsl/ParticleAOVoxelizeClamp.glsl
#include "ParticleAOVoxelizeGather.h"    // embedded glsl/ParticleAOVoxelizeGather.glsl
#include "ParticleAOVoxelizeScatter.h"   // embedded glsl/ParticleAOVoxelizeScatter.glsl

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace particleao
{

struct VoxelizerGPU::Internals
{
  ComputeProgram Gather;
  ComputeProgram ScatterFloat; // GL_NV_shader_atomic_float
  ComputeProgram ScatterCAS;   // compare-and-swap fallback
  ComputeProgram Clamp;
  ComputeProgram Downsample;
  ComputeProgram DownsampleDirectional;
  std::vector<GLBuffer> Levels;
  std::vector<GLBuffer> DirectionalLevels; // 3 floats per voxel
  std::vector<std::array<int, 3>> Dims;
  GLBuffer More;          // gather: set when a voxel has candidates left for another pass
  GLBuffer Progress;      // gather: per voxel, where the next pass starts
  GLBuffer Multiplicity;  // per particle in input order: the identical spheres it stands for
  bool HaveMultiplicity = false; // Multiplicity holds this voxelization's values
  int GatherPasses = 0;
  long long MaxBufferBytes = 0;
};

VoxelizerGPU::VoxelizerGPU()
  : Impl(new Internals)
{
}

VoxelizerGPU::~VoxelizerGPU() = default;

namespace
{
void SetFrameUniforms(const ComputeProgram& program, const VoxelizeFrame& frame, int samples)
{
  const VoxelGridLayout& v = frame.Voxels;
  glUniform3i(program.Uniform("uVoxelDims"), v.Dims[0], v.Dims[1], v.Dims[2]);
  glUniform3i(program.Uniform("uIndexOffset"), frame.IndexOffset[0], frame.IndexOffset[1],
    frame.IndexOffset[2]);
  glUniform3f(program.Uniform("uVoxelOffset"), frame.VoxelOffset[0], frame.VoxelOffset[1],
    frame.VoxelOffset[2]);
  glUniform1f(program.Uniform("uVoxelSize"), frame.VoxelSize);
  glUniform1i(program.Uniform("uSamplesPerAxis"), samples);
}

}

void CheckDensityGridFits(std::size_t bytes, long long maxBytes, const VoxelGridLayout& v)
{
  if (maxBytes > 0 && bytes > static_cast<std::size_t>(maxBytes))
  {
    // Largest cubic-ish resolution whose level 0 fits: scale the longest axis down.
    const double scale = std::cbrt(double(maxBytes) / double(bytes));
    const int longest = std::max({ v.Dims[0], v.Dims[1], v.Dims[2] });
    std::ostringstream s;
    s << "the density grid " << v.Dims[0] << " x " << v.Dims[1] << " x " << v.Dims[2] << " needs "
      << bytes << " bytes in one buffer, more than this GL context's "
      << "GL_MAX_SHADER_STORAGE_BLOCK_SIZE (" << maxBytes << " bytes). Use a resolution of at "
      << "most " << int(longest * scale) << ".";
    throw std::runtime_error(s.str());
  }
}

// The steps of a voxelization, each one dispatch on level 0 (impl.Levels[0]).
namespace
{

// Gather into level 0 (fixed-point sums, see glsl/ParticleAOFixedPoint.glsl), in passes of bounded work;
// ClampStep(fixedPoint = true) turns the sums into densities.
void GatherStep(VoxelizerGPU::Internals& impl, const HashGridGPU& grid,
  const VoxelizeFrame& frame, const VoxelizeSettings& settings)
{
  impl.Gather.Build("VoxelizeGather",
    { ParticleAOCoverageExact, ParticleAOCoverage, ParticleAOFixedPoint, ParticleAOVoxelizeGather },
    64);
  const std::size_t voxels = frame.Voxels.NumberOfVoxels();
  // Work units per voxel and pass: the budget less the row loop's own iterations.
  GLuint budget = 0;
  if (settings.LoopBudget > 0)
  {
    const double cellsPerAxis =
      std::ceil((frame.VoxelSize + 2.0 * frame.MaxRadius) * frame.Cells.InvCellSize) + 2.0;
    const double rows = 2.0 * cellsPerAxis * cellsPerAxis;
    const double lanes = std::max(1u, settings.SimdLanes);
    budget = static_cast<GLuint>(std::max(1.0 + CoverageLoopIterations(settings.SamplesPerAxis),
      (settings.LoopBudget - rows) / lanes));
  }
  impl.Gather.Use();
  SetFrameUniforms(impl.Gather, frame, settings.SamplesPerAxis);
  glUniform1ui(impl.Gather.Uniform("uCount"), static_cast<GLuint>(voxels));
  glUniform1f(impl.Gather.Uniform("uInvCellSize"), frame.Cells.InvCellSize);
  glUniform3i(impl.Gather.Uniform("uCellDims"), frame.Cells.Dims[0], frame.Cells.Dims[1],
    frame.Cells.Dims[2]);
  glUniform1f(impl.Gather.Uniform("uMaxRadius"), frame.MaxRadius);
  glUniform1ui(impl.Gather.Uniform("uBudget"), budget);
  glUniform1ui(impl.Gather.Uniform("uPerCall"), 1 + CoverageLoopIterations(settings.SamplesPerAxis));
  glUniform1ui(impl.Gather.Uniform("uMultiplicity"), impl.HaveMultiplicity ? 1u : 0u);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, grid.CellStartsBuffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, grid.SortedParticlesBuffer());
  impl.Levels[0].Bind(2);
  if (!impl.More.Name())
  {
    impl.More.Allocate(4);
  }
  impl.More.Bind(3);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, grid.SortedIdsBuffer());
  (impl.HaveMultiplicity ? impl.Multiplicity : impl.More).Bind(6); // More: bound, never read
  if (budget > 0)
  {
    impl.Progress.Allocate(4 * voxels);
    impl.Progress.Bind(4);
  }
  else
  {
    impl.More.Bind(4); // bound but never read
  }
  impl.GatherPasses = 0;
  for (GLuint pass = 0;; ++pass)
  {
    impl.More.Fill(0);
    glUniform1ui(impl.Gather.Uniform("uPass"), pass);
    impl.Gather.DispatchLinear(voxels);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    impl.GatherPasses++;
    GLuint more = 0;
    if (budget > 0)
    {
      impl.More.Read(&more, 4);
    }
    if (!more)
    {
      break;
    }
  }
}

// Scatter `particles` (a vec4 buffer of `count`) into level 0 with atomics.
// `ids` (sorted particles: the grid's SortedIds, else 0) maps them to the multiplicities.
void ScatterStep(VoxelizerGPU::Internals& impl, GLuint particles, GLuint ids, std::size_t count,
  const VoxelizeFrame& frame, const VoxelizeSettings& settings, bool atomicFloat)
{
  ComputeProgram& scatter = atomicFloat ? impl.ScatterFloat : impl.ScatterCAS;
  scatter.Build(atomicFloat ? "VoxelizeScatter (atomic float)" : "VoxelizeScatter (CAS)",
    { ParticleAOCoverageExact, ParticleAOCoverage, ParticleAOVoxelizeScatter }, 64,
    atomicFloat ? "#extension GL_NV_shader_atomic_float : require\n#define PARTICLEAO_ATOMIC_FLOAT 1\n"
                : "#define PARTICLEAO_ATOMIC_FLOAT 0\n");
  // Tiles of each particle's voxel box, so that no invocation runs more loop iterations than the
  // budget; the largest box (of the largest radius, clipped to the grid) sets the tile count.
  GLuint tileSize = 0, tiles = 1;
  if (settings.LoopBudget > 0)
  {
    tileSize = std::max(1u, settings.LoopBudget / (1u + CoverageLoopIterations(settings.SamplesPerAxis)));
    double box = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      box *= std::min(double(frame.Voxels.Dims[a]), std::floor(2.0 * frame.MaxRadius / frame.VoxelSize) + 2.0);
    }
    tiles = static_cast<GLuint>(std::ceil(box / tileSize));
  }
  if (double(count) * tiles >= 4294967295.0)
  {
    throw std::runtime_error("the scatter needs more than 2^32 invocations; use Gather");
  }
  scatter.Use();
  SetFrameUniforms(scatter, frame, settings.SamplesPerAxis);
  glUniform1ui(scatter.Uniform("uCount"), static_cast<GLuint>(count * tiles));
  glUniform1ui(scatter.Uniform("uTiles"), tiles);
  glUniform1ui(scatter.Uniform("uTileSize"), tileSize);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, particles);
  impl.Levels[0].Bind(1);
  if (!impl.More.Name())
  {
    impl.More.Allocate(4);
  }
  glUniform1ui(scatter.Uniform("uMultiplicity"), !impl.HaveMultiplicity ? 0u : ids ? 2u : 1u);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, ids ? ids : impl.More.Name()); // More: never read
  (impl.HaveMultiplicity ? impl.Multiplicity : impl.More).Bind(3);
  scatter.DispatchLinear(count * tiles);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

// d = min(1, d) over level 0; fixedPoint: level 0 holds a gather's fixed-point sums.
void ClampStep(VoxelizerGPU::Internals& impl, std::size_t voxels, bool fixedPoint)
{
  impl.Clamp.Build("VoxelizeClamp", { ParticleAOFixedPoint, ParticleAOVoxelizeClamp }, 256);
  impl.Clamp.Use();
  glUniform1ui(impl.Clamp.Uniform("uCount"), static_cast<GLuint>(voxels));
  glUniform1i(impl.Clamp.Uniform("uFixedPoint"), fixedPoint ? 1 : 0);
  impl.Levels[0].Bind(0);
  impl.Clamp.DispatchLinear(voxels);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

// Level 0 allocated (and zeroed: 0.0f is all bits zero) for one voxel grid.
void Begin(VoxelizerGPU::Internals& impl, const VoxelGridLayout& voxels, long long maxBytes)
{
  const std::size_t count = voxels.NumberOfVoxels();
  CheckDensityGridFits(4 * count, maxBytes, voxels);
  impl.MaxBufferBytes = maxBytes;
  impl.Levels.resize(1);
  impl.Dims = { { voxels.Dims[0], voxels.Dims[1], voxels.Dims[2] } };
  impl.Levels[0].Allocate(4 * count);
  impl.Levels[0].Fill(0);
}
}

void VoxelizerGPU::Voxelize(const HashGridGPU& grid, const VoxelizeFrame& frame,
  const VoxelizeSettings& settings, Method method, bool atomicFloat, long long maxBufferBytes,
  double& voxelizeMs, const std::vector<std::uint32_t>& multiplicities)
{
  Internals& impl = *this->Impl;
  Begin(impl, frame.Voxels, maxBufferBytes);
  if (!multiplicities.empty())
  {
    if (multiplicities.size() != grid.NumberOfParticles())
    {
      throw std::runtime_error("the multiplicities do not match the hash grid's particles");
    }
    impl.Multiplicity.Allocate(4 * multiplicities.size(), multiplicities.data());
  }
  impl.HaveMultiplicity = !multiplicities.empty();
  const double t0 = FinishAndNowMs();
  if (method == Method::Gather)
  {
    GatherStep(impl, grid, frame, settings);
    ClampStep(impl, frame.Voxels.NumberOfVoxels(), true);
  }
  else
  {
    const bool sorted = method == Method::ScatterSorted;
    ScatterStep(impl, sorted ? grid.SortedParticlesBuffer() : grid.ParticlesBuffer(),
      sorted ? grid.SortedIdsBuffer() : 0, grid.NumberOfParticles(), frame, settings, atomicFloat);
    ClampStep(impl, frame.Voxels.NumberOfVoxels(), false);
  }
  CheckGL("voxelizing");
  impl.Progress.Release();
  impl.Multiplicity.Release();
  impl.HaveMultiplicity = false;
  voxelizeMs += FinishAndNowMs() - t0;
}

void VoxelizerGPU::VoxelizeSplit(const HashGridGPU& small, const VoxelizeFrame& smallFrame,
  const HashGridGPU& large, const VoxelizeFrame& largeFrame, const VoxelizeSettings& settings,
  bool atomicFloat, long long maxBufferBytes, double& voxelizeMs)
{
  Internals& impl = *this->Impl;
  Begin(impl, smallFrame.Voxels, maxBufferBytes);
  impl.HaveMultiplicity = false;
  const double t0 = FinishAndNowMs();
  // min(1, min(1, G) + S) = min(1, G + S) for S >= 0: the gathered part is clamped first.
  GatherStep(impl, small, smallFrame, settings);
  ClampStep(impl, smallFrame.Voxels.NumberOfVoxels(), true);
  ScatterStep(impl, large.SortedParticlesBuffer(), large.SortedIdsBuffer(), large.NumberOfParticles(),
    largeFrame, settings, atomicFloat);
  ClampStep(impl, smallFrame.Voxels.NumberOfVoxels(), false);
  CheckGL("voxelizing (split gather and scatter)");
  impl.Progress.Release();
  voxelizeMs += FinishAndNowMs() - t0;
}

void VoxelizerGPU::BuildPyramid(int levels, double& pyramidMs)
{
  Internals& impl = *this->Impl;
  const double t0 = FinishAndNowMs();
  impl.Downsample.Build("PyramidDownsample", { ParticleAOPyramidDownsample }, 64);
  const int dims0[3] = { impl.Dims[0][0], impl.Dims[0][1], impl.Dims[0][2] };
  impl.Dims = PyramidDims(dims0, levels);
  impl.Levels.resize(impl.Dims.size());
  impl.DirectionalLevels.clear(); // they were another level 0's
  impl.Downsample.Use();
  for (std::size_t l = 1; l < impl.Dims.size(); ++l)
  {
    const std::array<int, 3>& f = impl.Dims[l - 1];
    const std::array<int, 3>& c = impl.Dims[l];
    const std::size_t count = std::size_t(c[0]) * c[1] * c[2];
    impl.Levels[l].Allocate(4 * count);
    glUniform1ui(impl.Downsample.Uniform("uCount"), static_cast<GLuint>(count));
    glUniform3i(impl.Downsample.Uniform("uFineDims"), f[0], f[1], f[2]);
    glUniform3i(impl.Downsample.Uniform("uCoarseDims"), c[0], c[1], c[2]);
    impl.Levels[l - 1].Bind(0);
    impl.Levels[l].Bind(1);
    impl.Downsample.DispatchLinear(count);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  }
  CheckGL("building the density pyramid");
  pyramidMs = FinishAndNowMs() - t0;
}

void VoxelizerGPU::BuildDirectionalPyramid(double& pyramidMs)
{
  Internals& impl = *this->Impl;
  const double t0 = FinishAndNowMs();
  ComputeProgram& program = impl.DownsampleDirectional;
  program.Build("PyramidDownsampleDirectional", { ParticleAOPyramidDownsampleDirectional }, 64);
  program.Use();
  impl.DirectionalLevels.resize(impl.Dims.size());
  for (std::size_t l = 0; l < impl.Dims.size(); ++l)
  {
    // Level 0 expands the density into 3 components; each coarser level reads the one before.
    const std::array<int, 3>& f = impl.Dims[l == 0 ? 0 : l - 1];
    const std::array<int, 3>& c = impl.Dims[l];
    const std::size_t count = std::size_t(c[0]) * c[1] * c[2];
    impl.DirectionalLevels[l].Allocate(12 * count);
    glUniform1ui(program.Uniform("uCount"), static_cast<GLuint>(count));
    glUniform3i(program.Uniform("uFineDims"), f[0], f[1], f[2]);
    glUniform3i(program.Uniform("uCoarseDims"), c[0], c[1], c[2]);
    glUniform1i(program.Uniform("uFineComponents"), l <= 1 ? 1 : 3);
    glUniform1i(program.Uniform("uExpand"), l == 0 ? 1 : 0);
    (l <= 1 ? impl.Levels[0] : impl.DirectionalLevels[l - 1]).Bind(0);
    impl.DirectionalLevels[l].Bind(1);
    program.DispatchLinear(count);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  }
  CheckGL("building the directional opacity pyramid");
  pyramidMs += FinishAndNowMs() - t0;
}

unsigned int VoxelizerGPU::DirectionalLevelBuffer(std::size_t i) const
{
  return i < this->Impl->DirectionalLevels.size() ? this->Impl->DirectionalLevels[i].Name() : 0;
}

std::vector<std::vector<float>> VoxelizerGPU::ReadLevels() const
{
  std::vector<std::vector<float>> out;
  for (std::size_t l = 0; l < this->Impl->Levels.size(); ++l)
  {
    out.push_back(this->ReadLevel(l));
  }
  return out;
}

std::vector<float> VoxelizerGPU::ReadLevel(std::size_t i) const
{
  const std::array<int, 3>& d = this->Impl->Dims[i];
  std::vector<float> out(std::size_t(d[0]) * d[1] * d[2]);
  this->Impl->Levels[i].Read(out.data(), 4 * out.size());
  return out;
}

const std::vector<std::array<int, 3>>& VoxelizerGPU::LevelDims() const
{
  return this->Impl->Dims;
}

unsigned int VoxelizerGPU::LevelBuffer(std::size_t i) const
{
  return i < this->Impl->Levels.size() ? this->Impl->Levels[i].Name() : 0;
}

int VoxelizerGPU::GatherPasses() const
{
  return this->Impl->GatherPasses;
}

std::size_t VoxelizerGPU::GPUBytes() const
{
  std::size_t bytes = 0;
  for (const auto* levels : { &this->Impl->Levels, &this->Impl->DirectionalLevels })
  {
    for (const GLBuffer& b : *levels)
    {
      bytes += b.Bytes();
    }
  }
  return bytes;
}

void VoxelizerGPU::Release()
{
  this->Impl->Levels.clear();
  this->Impl->DirectionalLevels.clear();
  this->Impl->Dims.clear();
}

}
