// Exclusive prefix sums: the GPU scan used by the hash grid, and its CPU counterpart.
#include "ParticleAOGLUtilities.h"
#include "ParticleAOHashGridKernels.h"

#include "ParticleAOPrefixSumAddOffsets.h" // embedded glsl/ParticleAOPrefixSumAddOffsets.glsl
#include "ParticleAOPrefixSumBlocks.h"     // embedded glsl/ParticleAOPrefixSumBlocks.glsl

#include "vtkSMPTools.h"

#include <stdexcept>

namespace particleao
{

namespace
{
constexpr std::size_t BlockSize = 1024; // values per work group of ParticleAOPrefixSumBlocks.glsl

// Dispatch ceil(count / 1024) groups of the block scan (spilling into y like DispatchLinear).
void DispatchBlocks(std::size_t blocks)
{
  const std::size_t x = blocks < 65535 ? blocks : 65535;
  glDispatchCompute(static_cast<GLuint>(x), static_cast<GLuint>((blocks + x - 1) / x), 1);
}
}

std::uint64_t ExclusiveScanCPU(std::uint32_t* values, std::size_t count)
{
  // Two passes over chunks: per-chunk totals in parallel, a short serial scan of the totals,
  // then each chunk scans itself from its offset in parallel.
  const std::size_t chunk = 1 << 16;
  const std::size_t chunks = (count + chunk - 1) / chunk;
  std::vector<std::uint64_t> totals(chunks + 1, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(chunks), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      std::uint64_t sum = 0;
      const std::size_t end = std::min<std::size_t>(count, (c + 1) * chunk);
      for (std::size_t i = c * chunk; i < end; ++i)
      {
        sum += values[i];
      }
      totals[c + 1] = sum;
    }
  });
  for (std::size_t c = 0; c < chunks; ++c)
  {
    totals[c + 1] += totals[c];
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(chunks), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      std::uint64_t running = totals[c];
      const std::size_t end = std::min<std::size_t>(count, (c + 1) * chunk);
      for (std::size_t i = c * chunk; i < end; ++i)
      {
        const std::uint32_t v = values[i];
        values[i] = static_cast<std::uint32_t>(running);
        running += v;
      }
    }
  });
  return totals[chunks];
}

struct PrefixSumGPU::Internals
{
  ComputeProgram Blocks;
  ComputeProgram AddOffsets;
  std::vector<GLBuffer> Levels; // block sums of each level, reused between calls

  // Scan `count` values of `buffer`; recursion depth is log_1024(count) (3 levels for 2^30).
  void Scan(GLuint buffer, std::size_t count, std::size_t level)
  {
    const std::size_t blocks = (count + BlockSize - 1) / BlockSize;
    const bool multi = blocks > 1;
    if (multi && this->Levels.size() <= level)
    {
      this->Levels.resize(level + 1);
    }
    if (multi && this->Levels[level].Bytes() < blocks * 4)
    {
      this->Levels[level].Allocate(blocks * 4);
    }
    this->Blocks.Use();
    glUniform1ui(this->Blocks.Uniform("uCount"), static_cast<GLuint>(count));
    glUniform1ui(this->Blocks.Uniform("uWriteSums"), multi ? 1u : 0u);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, multi ? this->Levels[level].Name() : buffer);
    DispatchBlocks(blocks);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    if (!multi)
    {
      return;
    }
    const GLuint sums = this->Levels[level].Name();
    this->Scan(sums, blocks, level + 1);
    this->AddOffsets.Use();
    glUniform1ui(this->AddOffsets.Uniform("uCount"), static_cast<GLuint>(count));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, sums);
    this->AddOffsets.DispatchLinear(count);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
};

PrefixSumGPU::PrefixSumGPU()
  : Impl(new Internals)
{
}

PrefixSumGPU::~PrefixSumGPU() = default;

void PrefixSumGPU::ExclusiveScan(unsigned int buffer, std::size_t count)
{
  if (count >= (std::size_t(1) << 32))
  {
    throw std::runtime_error("prefix sum over 2^32 or more values");
  }
  this->Impl->Blocks.Build("PrefixSumBlocks", { ParticleAOPrefixSumBlocks }, BlockSize / 2);
  this->Impl->AddOffsets.Build("PrefixSumAddOffsets", { ParticleAOPrefixSumAddOffsets }, 256);
  if (count > 0)
  {
    this->Impl->Scan(buffer, count, 0);
  }
  CheckGL("computing a prefix sum");
}

std::size_t PrefixSumGPU::GPUBytes() const
{
  std::size_t bytes = 0;
  for (const GLBuffer& b : this->Impl->Levels)
  {
    bytes += b.Bytes();
  }
  return bytes;
}

void PrefixSumGPU::Release()
{
  this->Impl->Levels.clear();
}

}
