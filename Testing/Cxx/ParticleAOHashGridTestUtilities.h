/**
 * @file ParticleAOHashGridTestUtilities.h
 * @brief The set-up the hash-grid tests share: a grid on one backend with its messages counted,
 * and the backends they compare.
 */
#ifndef ParticleAOHashGridTestUtilities_h
#define ParticleAOHashGridTestUtilities_h

#include "ParticleAOTestUtilities.h"

#include "vtkParticleHashGrid.h"

namespace paotest
{

/// The backends the tests build on and compare, GPU first.
constexpr int HashGridBackends[] = { vtkParticleHashGrid::GPU, vtkParticleHashGrid::CPU };

/// A vtkParticleHashGrid over `input` on `backend` (default: the grid's own, Auto) whose errors
/// and warnings Messages counts (so that VTK does not print them). Not built.
struct ObservedHashGrid
{
  explicit ObservedHashGrid(vtkPointSet* input, int backend = vtkParticleHashGrid::AUTO)
  {
    this->Messages->Observe(this->Grid);
    this->Grid->SetDataSet(input);
    this->Grid->SetBackend(backend);
  }
  vtkNew<vtkParticleHashGrid> Grid;
  vtkNew<MessageCounter> Messages;
};

/// A grid over `input` on each of HashGridBackends: `each(grid, messages)` sets it up, builds it
/// and checks it (returns its failures); then the grids' particle sets per cell must be the same
/// (the check `agree`). Returns the failures of all.
template <typename Each>
int OnBothBackends(vtkPointSet* input, Each each, const std::string& agree)
{
  int failures = 0;
  std::vector<std::vector<vtkIdType>> sets[2];
  for (int b = 0; b < 2; ++b)
  {
    ObservedHashGrid observed(input, HashGridBackends[b]);
    failures += each(observed.Grid.GetPointer(), observed.Messages.GetPointer());
    sets[b] = CellSets(observed.Grid->GetCellStarts(), observed.Grid->GetSortedIds());
  }
  return failures + Check(sets[0] == sets[1], agree);
}

}

#endif
