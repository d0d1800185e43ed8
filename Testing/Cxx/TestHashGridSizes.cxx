// 0, 1 and 10^6 particles: both backends agree, counts add up, an empty input is an empty grid
// (one cell, no particles), not an error.
// Usage: TestHashGridSizes <particles>
#include "ParticleAOTestUtilities.h"

#include "vtkParticleHashGrid.h"

int main(int argc, char* argv[])
{
  const vtkIdType n = argc > 1 ? std::atoll(argv[1]) : 1;
  vtkSmartPointer<vtkPolyData> input = paotest::RandomParticles(n, 50.0, 0.2, 0.6, 3);
  int failures = 0;
  std::vector<std::vector<vtkIdType>> sets[2];
  int b = 0;
  for (int backend : { vtkParticleHashGrid::GPU, vtkParticleHashGrid::CPU })
  {
    vtkNew<vtkParticleHashGrid> grid;
    vtkNew<paotest::MessageCounter> messages;
    messages->Observe(grid);
    grid->SetDataSet(input);
    grid->SetBackend(backend);
    failures += paotest::Check(grid->Build(), "build");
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
    sets[b++] = paotest::CellSets(starts, grid->GetSortedIds());
    std::cout << grid->GetBackendUsed() << ": " << n << " particles, " << grid->GetNumberOfCells()
              << " cells, " << grid->GetBuildTime() << " ms\n";
  }
  failures += paotest::Check(sets[0] == sets[1], "GPU and CPU particle sets per cell");
  return failures;
}
