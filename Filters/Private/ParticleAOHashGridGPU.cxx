// GPU hashed uniform grid: upload, spatial hash, prefix sum, counting sort (compute shaders).
#include "ParticleAOGLUtilities.h"
#include "ParticleAOHashGridKernels.h"

#include "ParticleAOHashGridHash.h" // embedded glsl/ParticleAOHashGridHash.glsl
#include "ParticleAOHashGridSort.h" // embedded glsl/ParticleAOHashGridSort.glsl

#include <sstream>
#include <stdexcept>

namespace particleao
{

struct HashGridGPU::Internals
{
  ComputeProgram Hash;
  ComputeProgram Sort;
  PrefixSumGPU Scan;
  GLBuffer Particles;       // input order, vec4
  GLBuffer CellStarts;      // counts, then (after the scan) exclusive starts; cells + 1
  GLBuffer SortedParticles; // vec4 in cell order
  GLBuffer SortedIds;       // uint in cell order
  std::size_t Count = 0;
  std::size_t Cells = 0;
};

HashGridGPU::HashGridGPU()
  : Impl(new Internals)
{
}

HashGridGPU::~HashGridGPU() = default;

namespace
{
void CheckFits(const char* what, std::size_t bytes, long long maxBytes)
{
  if (maxBytes > 0 && bytes > static_cast<std::size_t>(maxBytes))
  {
    std::ostringstream s;
    s << "the hash grid's " << what << " buffer needs " << bytes
      << " bytes, more than this GL context's GL_MAX_SHADER_STORAGE_BLOCK_SIZE (" << maxBytes
      << " bytes). Use fewer particles per grid or larger cells (SetCellSize).";
    throw std::runtime_error(s.str());
  }
}
}

void HashGridGPU::Build(const float* particles, std::size_t count, const HashGridLayout& layout,
  long long maxBufferBytes, HashGridTimes& times)
{
  Internals& impl = *this->Impl;
  const std::size_t cells = layout.NumberOfCells();
  // Plan the memory before allocating any of it.
  CheckFits("particle", 16 * count, maxBufferBytes);
  CheckFits("cell start", 4 * (cells + 1), maxBufferBytes);
  if (count >= (std::size_t(1) << 32) || cells >= (std::size_t(1) << 32) - 1)
  {
    throw std::runtime_error("the GPU hash grid indexes particles and cells with 32 bits");
  }
  impl.Hash.Build("HashGridHash", { ParticleAOHashGridHash }, 256);
  impl.Sort.Build("HashGridSort", { ParticleAOHashGridSort }, 256);
  impl.Count = count;
  impl.Cells = cells;

  double t0 = FinishAndNowMs();
  impl.Particles.Allocate(16 * count, particles);
  GLBuffer cellOf, slotOf;
  cellOf.Allocate(4 * count);
  slotOf.Allocate(4 * count);
  impl.CellStarts.Allocate(4 * (cells + 1));
  impl.CellStarts.Fill(0);
  double t1 = FinishAndNowMs();
  times.Upload = t1 - t0;

  // 1. Spatial hash.
  impl.Hash.Use();
  glUniform1ui(impl.Hash.Uniform("uCount"), static_cast<GLuint>(count));
  glUniform3f(impl.Hash.Uniform("uInvCellSize"), layout.InvCellSize, layout.InvCellSize,
    layout.InvCellSize);
  glUniform3i(impl.Hash.Uniform("uDims"), layout.Dims[0], layout.Dims[1], layout.Dims[2]);
  impl.Particles.Bind(0);
  impl.CellStarts.Bind(1);
  cellOf.Bind(2);
  slotOf.Bind(3);
  impl.Hash.DispatchLinear(count);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  double t2 = FinishAndNowMs();
  times.Hash = t2 - t1;

  // 2. Exclusive prefix sum over cells + 1 values: the last becomes the particle count.
  impl.Scan.ExclusiveScan(impl.CellStarts.Name(), cells + 1);
  double t3 = FinishAndNowMs();
  times.Scan = t3 - t2;

  // 3. Counting sort.
  impl.SortedParticles.Allocate(16 * count);
  impl.SortedIds.Allocate(4 * count);
  impl.Sort.Use();
  glUniform1ui(impl.Sort.Uniform("uCount"), static_cast<GLuint>(count));
  impl.Particles.Bind(0);
  impl.CellStarts.Bind(1);
  cellOf.Bind(2);
  slotOf.Bind(3);
  impl.SortedParticles.Bind(4);
  impl.SortedIds.Bind(5);
  impl.Sort.DispatchLinear(count);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  // The unsorted copy is kept: Scatter reads particles in input order.
  CheckGL("building the hash grid");
  times.Sort = FinishAndNowMs() - t3;
}

std::vector<std::uint32_t> HashGridGPU::ReadCellStarts() const
{
  std::vector<std::uint32_t> out(this->Impl->Cells + 1);
  this->Impl->CellStarts.Read(out.data(), 4 * out.size());
  return out;
}

std::vector<std::uint32_t> HashGridGPU::ReadSortedIds() const
{
  std::vector<std::uint32_t> out(this->Impl->Count);
  this->Impl->SortedIds.Read(out.data(), 4 * out.size());
  return out;
}

std::vector<float> HashGridGPU::ReadSortedParticles() const
{
  std::vector<float> out(4 * this->Impl->Count);
  this->Impl->SortedParticles.Read(out.data(), 4 * out.size());
  return out;
}

unsigned int HashGridGPU::CellStartsBuffer() const
{
  return this->Impl->CellStarts.Name();
}

unsigned int HashGridGPU::SortedParticlesBuffer() const
{
  return this->Impl->SortedParticles.Name();
}

unsigned int HashGridGPU::SortedIdsBuffer() const
{
  return this->Impl->SortedIds.Name();
}

unsigned int HashGridGPU::ParticlesBuffer() const
{
  return this->Impl->Particles.Name();
}

std::size_t HashGridGPU::NumberOfParticles() const
{
  return this->Impl->Count;
}

std::size_t HashGridGPU::NumberOfCells() const
{
  return this->Impl->Cells;
}

std::size_t HashGridGPU::GPUBytes() const
{
  const Internals& impl = *this->Impl;
  return impl.Particles.Bytes() + impl.CellStarts.Bytes() + impl.SortedParticles.Bytes() +
    impl.SortedIds.Bytes() + impl.Scan.GPUBytes();
}

void HashGridGPU::Release()
{
  Internals& impl = *this->Impl;
  impl.Particles.Release();
  impl.CellStarts.Release();
  impl.SortedParticles.Release();
  impl.SortedIds.Release();
  impl.Scan.Release();
  impl.Count = 0;
  impl.Cells = 0;
}

}
