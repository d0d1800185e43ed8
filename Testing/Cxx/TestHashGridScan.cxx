// The GPU prefix sum is exact for any cell count: a line of N cells (dims N x 1 x 1) gets a known
// random number of particles per cell, and the cell starts must equal the running sum computed
// here. N = 1, 2, 1023, 1024, 1025 (block edges) and 1,000,001 (three scan levels).
// Usage: TestHashGridScan <cells>
#include "ParticleAOTestUtilities.h"

#include "vtkParticleHashGrid.h"

#include <random>

int main(int argc, char* argv[])
{
  const vtkIdType cells = argc > 1 ? std::atoll(argv[1]) : 1025;
  // Cell edge 1, radius 0.25; particles at x = i + u (u in [0.25, 0.75]) land in cell i. Two
  // anchor particles pin the bounds to [0, cells] so that the grid has exactly `cells` cells.
  std::mt19937 rng(static_cast<unsigned>(cells));
  std::uniform_int_distribution<int> perCell(0, 3);
  std::uniform_real_distribution<double> u(0.25, 0.75);
  std::vector<vtkIdType> expected(cells + 1, 0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType c = 0; c < cells; ++c)
  {
    int k = perCell(rng) + ((c == 0 || c == cells - 1) ? 1 : 0);
    expected[c] = k;
    for (int j = 0; j < k; ++j)
    {
      const double x = (c == 0 && j == 0) ? 0.25 : (c == cells - 1 && j == 0) ? cells - 0.25 : c + u(rng);
      points->InsertNextPoint(x, 0.25, 0.25);
    }
  }
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  vtkIdType running = 0;
  for (vtkIdType c = 0; c <= cells; ++c)
  {
    const vtkIdType n = expected[c];
    expected[c] = running;
    running += n;
  }

  vtkNew<vtkParticleHashGrid> grid;
  grid->SetDataSet(input);
  grid->SetRadius(0.25);
  grid->SetCellSize(1.0);
  grid->SetMaxNumberOfCells(cells + 1);
  grid->SetBackendToGPU();
  int failures = paotest::Check(grid->Build(), "build");
  int dims[3];
  grid->GetDimensions(dims);
  failures += paotest::Check(dims[0] == cells && dims[1] == 1 && dims[2] == 1,
    "grid is a line of " + std::to_string(cells) + " cells, got " + std::to_string(dims[0]));
  vtkIdTypeArray* starts = grid->GetCellStarts();
  vtkIdType wrong = 0, first = -1;
  for (vtkIdType c = 0; c <= cells && starts->GetNumberOfValues() == cells + 1; ++c)
  {
    if (starts->GetValue(c) != expected[c] && wrong++ == 0)
    {
      first = c;
    }
  }
  failures += paotest::Check(starts->GetNumberOfValues() == cells + 1 && wrong == 0,
    std::to_string(wrong) + " wrong cell starts, first at " + std::to_string(first));
  std::cout << cells << " cells, " << input->GetNumberOfPoints() << " particles, scan "
            << grid->GetScanTime() << " ms\n";
  return failures;
}
