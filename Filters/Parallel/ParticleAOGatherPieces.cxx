#include "ParticleAOGatherPieces.h"

#include "vtkMultiProcessController.h"

#include <algorithm>
#include <cstddef>

namespace particleao
{

std::vector<float> GatherPiecesOnRank0(vtkMultiProcessController* c, const int extent[6],
  const std::vector<float>& values, int whole[6], bool unite)
{
  const int ranks = c->GetNumberOfProcesses();
  const bool empty = extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5];
  // Each rank sends its extent (6 floats: exact, extents < 2^24), then its values.
  std::vector<float> send(extent, extent + 6);
  if (!empty)
  {
    send.insert(send.end(), values.begin(), values.end());
  }
  vtkIdType length = static_cast<vtkIdType>(send.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  c->Gather(&length, lengths.data(), 1, 0);
  vtkIdType total = 0;
  for (int r = 0; r < ranks; ++r)
  {
    offsets[r] = total;
    total += lengths[r];
  }
  const bool root = c->GetLocalProcessId() == 0;
  std::vector<float> received(root ? static_cast<std::size_t>(total) : 0);
  c->GatherV(send.data(), root ? received.data() : nullptr, length, lengths.data(),
    offsets.data(), 0);
  if (!root)
  {
    return {};
  }
  auto extentOf = [&](int r, int e[6]) {
    const float* p = received.data() + offsets[r];
    std::transform(p, p + 6, e, [](float v) { return int(v); });
    return !(e[0] > e[1] || e[2] > e[3] || e[4] > e[5]);
  };
  if (unite)
  {
    bool any = false;
    for (int r = 0; r < ranks; ++r)
    {
      int e[6];
      if (!extentOf(r, e))
      {
        continue;
      }
      for (int a = 0; a < 3; ++a)
      {
        whole[2 * a] = any ? std::min(whole[2 * a], e[2 * a]) : e[2 * a];
        whole[2 * a + 1] = any ? std::max(whole[2 * a + 1], e[2 * a + 1]) : e[2 * a + 1];
      }
      any = true;
    }
    if (!any)
    {
      std::fill(whole, whole + 6, 0);
      whole[1] = whole[3] = whole[5] = -1;
      return {};
    }
  }
  const std::size_t nx = std::size_t(whole[1] - whole[0] + 1), ny = std::size_t(whole[3] - whole[2] + 1);
  std::vector<float> joined(nx * ny * std::size_t(whole[5] - whole[4] + 1), 0.0f);
  for (int r = 0; r < ranks; ++r)
  {
    int e[6];
    if (!extentOf(r, e))
    {
      continue;
    }
    const float* p = received.data() + offsets[r] + 6;
    const int n = e[1] - e[0] + 1;
    for (int k = e[4]; k <= e[5]; ++k)
    {
      for (int j = e[2]; j <= e[3]; ++j)
      {
        std::copy(p, p + n,
          joined.begin() + (std::size_t(e[0] - whole[0]) + nx * (std::size_t(j - whole[2]) +
            ny * std::size_t(k - whole[4]))));
        p += n;
      }
    }
  }
  return joined;
}

}
