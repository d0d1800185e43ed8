#include "ParticleAOHashGridLayout.h"

#include <sstream>

namespace particleao
{

namespace
{
std::size_t CellsFor(const double edge[3], double cellSize, int dims[3])
{
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a)
  {
    // Guard the double before converting: an outlier can ask for more cells than int holds.
    const double n = std::max(1.0, std::ceil(edge[a] / cellSize));
    dims[a] = n > 2e9 ? 2000000000 : static_cast<int>(n);
    cells = (n > 1e18 || double(cells) * n > 1e18) ? std::size_t(1e18) : cells * std::size_t(n);
  }
  return cells;
}
}

HashGridLayout ComputeHashGridLayout(const double bounds[6], double maxRadius,
  std::size_t numberOfParticles, const HashGridSettings& settings, std::string& warning)
{
  HashGridLayout layout;
  double edge[3];
  double longest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    layout.Origin[a] = bounds[2 * a];
    edge[a] = std::max(0.0, bounds[2 * a + 1] - bounds[2 * a]);
    longest = std::max(longest, edge[a]);
  }
  double cellSize = settings.CellSize;
  if (cellSize <= 0.0)
  {
    cellSize = 2.0 * maxRadius;
    if (cellSize <= 0.0)
    {
      const double n = static_cast<double>(std::max<std::size_t>(numberOfParticles, 1));
      cellSize = longest / std::cbrt(n);
    }
  }
  if (!(cellSize > 0.0) || !std::isfinite(cellSize))
  {
    cellSize = longest > 0.0 ? longest : 1.0; // all particles at one point with radius 0
  }
  const std::size_t maxCells = std::max<std::size_t>(settings.MaxNumberOfCells, 1);
  std::size_t cells = CellsFor(edge, cellSize, layout.Dims);
  if (cells > maxCells)
  {
    // The smallest cell that fits: the count falls monotonically as the cell grows, so bisect
    // (in log space) between the requested size and one cell spanning the longest edge.
    const double requested = cellSize;
    const std::size_t requestedCells = cells;
    double lo = cellSize, hi = std::max(longest, cellSize) * 1.000001;
    for (int iteration = 0; iteration < 100 && hi > lo * (1 + 1e-9); ++iteration)
    {
      const double mid = std::sqrt(lo * hi);
      (CellsFor(edge, mid, layout.Dims) > maxCells ? lo : hi) = mid;
    }
    cellSize = hi;
    cells = CellsFor(edge, cellSize, layout.Dims);
    std::ostringstream s;
    s << "The particles' bounds (" << edge[0] << " x " << edge[1] << " x " << edge[2]
      << ") need " << (requestedCells >= std::size_t(1e18) ? "over 10^18" : std::to_string(requestedCells))
      << " hash-grid cells of size " << requested
      << ", more than MaxNumberOfCells = " << maxCells << "; using cells of size " << cellSize
      << " (" << cells << " cells) instead. Searches get slower; if a few outlying particles "
      << "cause this, remove them, or raise MaxNumberOfCells.";
    warning = s.str();
  }
  layout.CellSize = cellSize;
  layout.InvCellSize = static_cast<float>(1.0 / cellSize);
  return layout;
}

}
