// One particle far away must not allocate billions of cells: the cell count is capped at
// MaxNumberOfCells with a warning, and the (coarser) grid is still exact on both backends.
#include "ParticleAOHashGridTestUtilities.h"

int main()
{
  auto input = paotest::RandomParticles(20000, 10.0, 0.05, 0.1, 11);
  input->GetPoints()->SetPoint(0, 1.0e6, -2.0e6, 3.0e5); // ~1e19 cells at the automatic size
  auto each = [](vtkParticleHashGrid* grid, paotest::MessageCounter* messages)
  {
    grid->SetMaxNumberOfCells(1 << 20);
    int failures = paotest::Check(grid->Build(), "build");
    failures += paotest::Check(messages->Warnings == 1 &&
        messages->Last.find("MaxNumberOfCells") != std::string::npos, "one warning naming the cap");
    failures += paotest::Check(grid->GetNumberOfCells() <= (1 << 20) &&
        grid->GetNumberOfCells() > (1 << 19), "cells within the cap: " + std::to_string(grid->GetNumberOfCells()));
    failures += paotest::Check(grid->GetCellStarts()->GetValue(grid->GetNumberOfCells()) == 20000,
      "all particles binned");
    std::cout << grid->GetBackendUsed() << ": " << messages->Last << "\n";
    return failures;
  };
  return paotest::OnBothBackends(input, each, "GPU and CPU agree");
}
