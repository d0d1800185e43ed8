// Invalid particles are rejected with a clear error (naming the point and the fix), on both
// backends, without a crash; a later valid input builds again (no stale state).
#include "ParticleAOHashGridTestUtilities.h"

#include <limits>

namespace
{
int Expect(vtkPolyData* input, const char* what, const char* mustSay)
{
  int failures = 0;
  for (int backend : paotest::HashGridBackends)
  {
    paotest::ObservedHashGrid observed(input, backend);
    vtkParticleHashGrid* grid = observed.Grid;
    paotest::MessageCounter* messages = observed.Messages;
    const bool built = grid->Build();
    failures += paotest::Check(!built && messages->Errors == 1, std::string(what) + ": one error");
    failures += paotest::Check(messages->Last.find(mustSay) != std::string::npos &&
        messages->Last.find("Remove them") != std::string::npos,
      std::string(what) + ": message says '" + mustSay + "': " + messages->Last);
    failures += paotest::Check(grid->GetNumberOfCells() == 0 && grid->GetCellStarts() == nullptr,
      std::string(what) + ": no grid");
    std::cout << what << " -> " << messages->Last.substr(messages->Last.find("Cannot")) << "\n";
  }
  return failures;
}
}

int main()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int failures = 0;
  {
    auto input = paotest::RandomParticles(1000, 10, 0.1, 0.5);
    input->GetPoints()->SetPoint(17, nan, 1, 1);
    failures += Expect(input, "NaN coordinate", "point 17");
  }
  {
    auto input = paotest::RandomParticles(1000, 10, 0.1, 0.5);
    input->GetPoints()->SetPoint(3, 1, inf, 1);
    failures += Expect(input, "Inf coordinate", "non-finite coordinate");
  }
  {
    auto input = paotest::RandomParticles(1000, 10, 0.1, 0.5);
    vtkDataArray* r = input->GetPointData()->GetArray("radius");
    r->SetTuple1(5, -1.0);
    r->SetTuple1(9, -2.0);
    failures += Expect(input, "negative radius", "2 of 1000");
  }
  {
    auto input = paotest::RandomParticles(1000, 10, 0.1, 0.5);
    input->GetPointData()->GetArray("radius")->SetTuple1(0, nan);
    failures += Expect(input, "NaN radius", "negative or not finite");
  }
  {
    // The same object recovers when the input is fixed.
    auto input = paotest::RandomParticles(1000, 10, 0.1, 0.5);
    paotest::ObservedHashGrid observed(input);
    vtkParticleHashGrid* grid = observed.Grid;
    input->GetPoints()->SetPoint(0, nan, nan, nan);
    failures += paotest::Check(!grid->Build(), "bad input fails");
    input->GetPoints()->SetPoint(0, 1, 1, 1);
    input->Modified();
    failures += paotest::Check(grid->Build() && grid->GetNumberOfParticles() == 1000,
      "fixed input builds");
  }
  return failures;
}
