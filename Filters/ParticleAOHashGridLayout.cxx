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
    // Grow the cell until the grid fits: start from the volume estimate, then step up.
    const double requested = cellSize;
    const std::size_t requestedCells = cells;
    double volume = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      volume *= std::max(edge[a], cellSize);
    }
    cellSize = std::max(cellSize, std::cbrt(volume / double(maxCells)));
    while ((cells = CellsFor(edge, cellSize, layout.Dims)) > maxCells)
    {
      cellSize *= 1.01;
    }
    std::ostringstream s;
    s << "The particles' bounds (" << edge[0] << " x " << edge[1] << " x " << edge[2]
      << ") need " << requestedCells << " hash-grid cells of size " << requested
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
