/**
 * @file ParticleAOHashGridKernels.h
 * @brief The hashed uniform grid's three steps, on the CPU and on the GPU.
 *
 * Both backends build the same structure from float32 (x, y, z, r) particles relative to the
 * grid origin (see ParticleAOHashGridLayout.h):
 *  1. spatial hash: each particle's cell, and its slot in that cell (the value an atomic counter
 *     of the cell had when the particle incremented it);
 *  2. exclusive prefix sum of the per-cell counts: CellStarts[c] is where cell c's particles begin,
 *     CellStarts[NumberOfCells] is the particle count;
 *  3. counting sort: particle i goes to CellStarts[cell(i)] + slot(i), with its id.
 * Slots depend on the order in which threads reach the counters, so the order *within* a cell
 * varies from run to run and between backends; the set of particles per cell does not.
 */
#ifndef ParticleAOHashGridKernels_h
#define ParticleAOHashGridKernels_h

#include "ParticleAOHashGridLayout.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace particleao
{

/// Wall times of one build, in milliseconds (GPU stages end with glFinish).
struct HashGridTimes
{
  double Upload = 0, Hash = 0, Scan = 0, Sort = 0;
  double Total() const { return this->Upload + this->Hash + this->Scan + this->Sort; }
};

/// The CPU reference (vtkSMPTools).
struct HashGridCPU
{
  std::vector<std::uint32_t> CellStarts; ///< NumberOfCells + 1
  std::vector<std::uint32_t> SortedIds;
  std::vector<float> SortedParticles; ///< 4 floats per particle, in cell order

  void Build(const float* particles, std::size_t count, const HashGridLayout& layout,
    HashGridTimes& times);
};

/// Exclusive prefix sum over `count` values in place, in parallel (vtkSMPTools); returns the total.
std::uint64_t ExclusiveScanCPU(std::uint32_t* values, std::size_t count);

/**
 * The GPU grid. Call every method with a GL 4.3 context current (the same one throughout);
 * its buffers live in that context. Throws std::runtime_error on GL errors or when a buffer
 * exceeds `maxBufferBytes` (GL_MAX_SHADER_STORAGE_BLOCK_SIZE).
 */
class HashGridGPU
{
public:
  HashGridGPU();
  ~HashGridGPU();
  HashGridGPU(const HashGridGPU&) = delete;
  HashGridGPU& operator=(const HashGridGPU&) = delete;

  void Build(const float* particles, std::size_t count, const HashGridLayout& layout,
    long long maxBufferBytes, HashGridTimes& times);

  std::vector<std::uint32_t> ReadCellStarts() const;
  std::vector<std::uint32_t> ReadSortedIds() const;
  std::vector<float> ReadSortedParticles() const;

  /// GL buffer names for kernels that read the grid: CellStarts (uint), SortedParticles (vec4),
  /// SortedIds (uint), and Particles (vec4, input order).
  unsigned int CellStartsBuffer() const;
  unsigned int SortedParticlesBuffer() const;
  unsigned int SortedIdsBuffer() const;
  unsigned int ParticlesBuffer() const;
  std::size_t NumberOfParticles() const;
  std::size_t NumberOfCells() const;
  /// Bytes held on the GPU now.
  std::size_t GPUBytes() const;
  /// Free all buffers (context must be current).
  void Release();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/**
 * GPU exclusive prefix sum of `count` 32-bit values in the storage buffer `buffer`, in place:
 * a work-group scan of 1,024-value blocks, a recursive scan of the block sums, and a pass that
 * adds each block's offset. Any count (up to 2^32 - 1 total).
 */
class PrefixSumGPU
{
public:
  PrefixSumGPU();
  ~PrefixSumGPU();
  PrefixSumGPU(const PrefixSumGPU&) = delete;
  PrefixSumGPU& operator=(const PrefixSumGPU&) = delete;

  void ExclusiveScan(unsigned int buffer, std::size_t count);
  std::size_t GPUBytes() const;
  void Release();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

}

#endif
