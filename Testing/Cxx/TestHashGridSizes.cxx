// 0, 1 and 10^6 particles: both backends agree, counts add up, an empty input is an empty grid
// (one cell, no particles), not an error.
// Usage: TestHashGridSizes <particles>
#include "ParticleAOHashGridTestUtilities.h"

int main(int argc, char* argv[])
{
  const vtkIdType n = argc > 1 ? std::atoll(argv[1]) : 1;
  vtkSmartPointer<vtkPolyData> input = paotest::RandomParticles(n, 50.0, 0.2, 0.6, 3);
  auto each = [n](vtkParticleHashGrid* grid, paotest::MessageCounter* messages)
  {
    int failures = paotest::Check(grid->Build(), "build");
    failures += paotest::Check(messages->Errors == 0 && messages->Warnings == 0, "no messages");
    vtkIdTypeArray* starts = grid->GetCellStarts();
    failures += paotest::Check(grid->GetNumberOfParticles() == n &&
        starts->GetNumberOfValues() == grid->GetNumberOfCells() + 1 &&
        starts->GetValue(starts->GetNumberOfValues() - 1) == n &&
        grid->GetSortedIds()->GetNumberOfValues() == n, "counts");
    if (n == 0)
    {
      failures += paotest::Check(grid->GetNumberOfCells() == 1, "empty input: one empty cell");
    }
    std::cout << grid->GetBackendUsed() << ": " << n << " particles, " << grid->GetNumberOfCells()
              << " cells, " << grid->GetBuildTime() << " ms\n";
    return failures;
  };
  return paotest::OnBothBackends(input, each, "GPU and CPU particle sets per cell");
}
