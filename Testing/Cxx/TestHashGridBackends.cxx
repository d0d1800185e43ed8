// GPU and CPU hash grids are the same grid: identical cell starts, identical particle sets per
// cell, and every particle sits in the cell its centre quantizes to.
// Usage: TestHashGridBackends random|<file.pdb in Data/>   (PARTICLEAO_GL picks EGL or OSMesa)
#include "ParticleAOTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkParticleGLContext.h"
#include "vtkParticleHashGrid.h"

#include <cmath>
#include <cstring>

namespace
{
// Every particle's centre lies in its cell (world coordinates, double), up to float rounding.
int CheckCells(vtkParticleHashGrid* grid, vtkPolyData* input, const char* label)
{
  int failures = 0;
  int dims[3];
  double origin[3];
  grid->GetDimensions(dims);
  grid->GetOrigin(origin);
  const double h = grid->GetCellSize();
  vtkIdTypeArray* starts = grid->GetCellStarts();
  vtkIdTypeArray* ids = grid->GetSortedIds();
  vtkFloatArray* sorted = grid->GetSortedParticles();
  vtkDataArray* radius = input->GetPointData()->GetArray("radius");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType ijk[3] = { c % dims[0], (c / dims[0]) % dims[1], c / (vtkIdType(dims[0]) * dims[1]) };
    for (vtkIdType k = starts->GetValue(c); k < starts->GetValue(c + 1); ++k)
    {
      double p[3];
      const vtkIdType id = ids->GetValue(k);
      input->GetPoint(id, p);
      for (int a = 0; a < 3; ++a)
      {
        const double lo = origin[a] + ijk[a] * h, hi = lo + h;
        const double slack = 1e-6 * (std::abs(p[a] - origin[a]) + h); // float32 rounding
        const bool inside = (ijk[a] == 0 || p[a] >= lo - slack) && (ijk[a] == dims[a] - 1 || p[a] <= hi + slack);
        if (!inside && failures++ < 5)
        {
          std::cerr << label << ": particle " << id << " axis " << a << " at " << p[a]
                    << " is not in cell [" << lo << ", " << hi << "]\n";
        }
        if (std::abs(sorted->GetComponent(k, a) - (p[a] - origin[a])) > 1e-5 * (1 + std::abs(p[a] - origin[a])))
        {
          failures += (failures < 1000);
        }
      }
      if (radius && sorted->GetComponent(k, 3) != static_cast<float>(radius->GetComponent(id, 0)))
      {
        failures++;
      }
    }
  }
  return paotest::Check(failures == 0, std::string(label) + ": particles in their cells");
}
}

int main(int argc, char* argv[])
{
  const char* which = argc > 1 ? argv[1] : "random";
  vtkSmartPointer<vtkPolyData> input = std::strcmp(which, "random") == 0
    ? paotest::RandomParticles(200000, 100.0, 0.1, 1.5, 7)
    : paotest::ReadPDB(which);
  if (input->GetNumberOfPoints() == 0)
  {
    std::cerr << "no particles in " << which << "\n";
    return 1;
  }
  vtkParticleGLContext* context = vtkParticleGLContext::GetGlobal();
  if (!context->Initialize())
  {
    std::cerr << "No GL context: " << context->GetFailureReason();
    return 1; // GL must work here (llvmpipe): not a skip
  }
  std::cout << which << ": " << input->GetNumberOfPoints() << " particles, context "
            << context->GetAPIName() << " (" << context->GetRendererString() << ")\n";

  vtkNew<vtkParticleHashGrid> gpu, cpu;
  for (vtkParticleHashGrid* g : { gpu.Get(), cpu.Get() })
  {
    g->SetDataSet(input);
  }
  gpu->SetBackendToGPU();
  cpu->SetBackendToCPU();
  int failures = 0;
  failures += paotest::Check(gpu->Build() && cpu->Build(), "both builds succeed");
  failures += paotest::Check(std::strcmp(gpu->GetBackendUsed(), "GPU") == 0, "GPU used");
  failures += paotest::Check(gpu->GetNumberOfCells() == cpu->GetNumberOfCells() &&
      gpu->GetCellSize() == cpu->GetCellSize(), "same layout");
  vtkIdTypeArray* gs = gpu->GetCellStarts();
  vtkIdTypeArray* cs = cpu->GetCellStarts();
  bool sameStarts = gs->GetNumberOfValues() == cs->GetNumberOfValues();
  for (vtkIdType i = 0; sameStarts && i < gs->GetNumberOfValues(); ++i)
  {
    sameStarts = gs->GetValue(i) == cs->GetValue(i);
  }
  failures += paotest::Check(sameStarts, "identical cell starts");
  failures += paotest::Check(gs->GetValue(gs->GetNumberOfValues() - 1) == input->GetNumberOfPoints(),
    "last cell start is the particle count");
  failures += paotest::Check(paotest::CellSets(gs, gpu->GetSortedIds()) ==
      paotest::CellSets(cs, cpu->GetSortedIds()), "identical particle sets per cell");
  failures += CheckCells(gpu, input, "GPU");
  failures += CheckCells(cpu, input, "CPU");
  std::cout << "cells " << gpu->GetNumberOfCells() << ", cell size " << gpu->GetCellSize()
            << ", GPU ms upload/hash/scan/sort " << gpu->GetUploadTime() << "/" << gpu->GetHashTime()
            << "/" << gpu->GetScanTime() << "/" << gpu->GetSortTime() << "\n";
  return failures;
}
