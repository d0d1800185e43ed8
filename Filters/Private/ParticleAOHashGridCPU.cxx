// CPU reference of the hashed uniform grid: the same three steps as the GPU, with vtkSMPTools.
#include "ParticleAOHashGridKernels.h"
#include "ParticleAOTimer.h"

#include "vtkSMPTools.h"

#include <atomic>

namespace particleao
{

void HashGridCPU::Build(
  const float* particles, std::size_t count, const HashGridLayout& layout, HashGridTimes& times)
{
  const std::size_t cells = layout.NumberOfCells();
  const vtkIdType n = static_cast<vtkIdType>(count);
  double t0 = NowMs();

  // 1. Spatial hash: cell of each particle and its slot (the counter's value before increment).
  std::vector<std::atomic<std::uint32_t>> counts(cells + 1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(cells + 1), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      counts[c].store(0, std::memory_order_relaxed);
    }
  });
  std::vector<std::uint32_t> cellOf(count), slotOf(count);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      const std::uint32_t c = layout.CellIndex(particles + 4 * i);
      cellOf[i] = c;
      slotOf[i] = counts[c].fetch_add(1, std::memory_order_relaxed);
    }
  });
  double t1 = NowMs();
  times.Upload = 0.0; // nothing to upload
  times.Hash = t1 - t0;

  // 2. Exclusive prefix sum over all cells (plus one: the total).
  this->CellStarts.resize(cells + 1);
  vtkSMPTools::For(0, static_cast<vtkIdType>(cells + 1), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      this->CellStarts[c] = counts[c].load(std::memory_order_relaxed);
    }
  });
  ExclusiveScanCPU(this->CellStarts.data(), cells + 1);
  double t2 = NowMs();
  times.Scan = t2 - t1;

  // 3. Counting sort: scatter each particle to its cell's start plus its slot.
  this->SortedIds.resize(count);
  this->SortedParticles.resize(4 * count);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      const std::uint32_t dst = this->CellStarts[cellOf[i]] + slotOf[i];
      this->SortedIds[dst] = static_cast<std::uint32_t>(i);
      for (int k = 0; k < 4; ++k)
      {
        this->SortedParticles[4 * std::size_t(dst) + k] = particles[4 * i + k];
      }
    }
  });
  times.Sort = NowMs() - t2;
}

}
