// Gather = Scatter = ScatterSorted (GPU) = CPU reference, within 1e-5 per voxel, for Exact and
// Sampled coverage, on real data; and every level of the GPU pyramid equals the CPU pyramid.
// On data.powerlaw (radii 0.5..82) the GPU Gather splits (gathers the small, scatters the large)
// and the CPU reference scatters (gathering would read every particle for every voxel).
// Usage: TestVoxelizerMethods drum.lammpstrj|rho.pdb|data.powerlaw [resolution]
// (PARTICLEAO_GL: egl, osmesa)
#include "ParticleAOTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkParticleVoxelizer.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstring>

namespace
{
struct Run
{
  std::string Label;
  vtkSmartPointer<vtkMultiBlockDataSet> Levels;
};

Run Voxelize(vtkPolyData* input, int resolution, int backend, int method, int coverage)
{
  vtkNew<vtkParticleVoxelizer> vox;
  vox->SetInputData(input);
  vox->SetResolution(resolution);
  vox->SetBackend(backend);
  vox->SetMethod(method);
  vox->SetCoverage(coverage);
  vox->SetSamplesPerAxis(3);
  vox->Update();
  Run run;
  run.Levels = vtkMultiBlockDataSet::SafeDownCast(vox->GetOutputDataObject(1));
  vtkFieldData* fd = vox->GetOutput()->GetFieldData();
  run.Label = std::string(fd->GetAbstractArray("backend_used") ? vtkStringArray::SafeDownCast(
    fd->GetAbstractArray("backend_used"))->GetValue(0) : "?") + "/" +
    vtkStringArray::SafeDownCast(fd->GetAbstractArray("method_used"))->GetValue(0);
  std::cout << run.Label << (coverage ? " sampled" : " exact") << ": voxelize "
            << fd->GetArray("time_voxelize_ms")->GetTuple1(0) << " ms, total "
            << fd->GetArray("time_total_ms")->GetTuple1(0) << " ms, gpu_bytes "
            << fd->GetArray("gpu_bytes")->GetTuple1(0) << "\n";
  return run;
}

int Compare(const Run& a, const Run& b, double tolerance)
{
  int failures = paotest::Check(a.Levels->GetNumberOfBlocks() == b.Levels->GetNumberOfBlocks() &&
      a.Levels->GetNumberOfBlocks() > 1, a.Label + " vs " + b.Label + ": level count");
  for (unsigned l = 0; !failures && l < a.Levels->GetNumberOfBlocks(); ++l)
  {
    auto* x = vtkFloatArray::SafeDownCast(vtkImageData::SafeDownCast(a.Levels->GetBlock(l))->GetPointData()->GetScalars());
    auto* y = vtkFloatArray::SafeDownCast(vtkImageData::SafeDownCast(b.Levels->GetBlock(l))->GetPointData()->GetScalars());
    double worst = 0.0, sum = 0.0;
    for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
    {
      worst = std::max(worst, double(std::abs(x->GetValue(i) - y->GetValue(i))));
      sum += x->GetValue(i);
    }
    if (l == 0)
    {
      std::cout << "  " << a.Label << " vs " << b.Label << ": level 0 max |diff| " << worst
                << ", mean density " << sum / x->GetNumberOfValues() << "\n";
    }
    failures += paotest::Check(x->GetNumberOfValues() == y->GetNumberOfValues() && worst <= tolerance,
      a.Label + " vs " + b.Label + " level " + std::to_string(l) + ": max diff " + std::to_string(worst));
    failures += paotest::Check(l > 0 || sum > 0.0, "level 0 is not all zero");
  }
  return failures;
}
}

int main(int argc, char* argv[])
{
  const char* which = argc > 1 ? argv[1] : "drum.lammpstrj";
  const int resolution = argc > 2 ? std::atoi(argv[2]) : 64;
  const bool polydisperse = std::strstr(which, "data.") == which;
  vtkSmartPointer<vtkPolyData> input = std::strstr(which, ".lammpstrj")
    ? paotest::ReadLAMMPSDumpLastFrame(which)
    : polydisperse ? paotest::ReadLAMMPSDataSpheres(which)
                   : paotest::ReadPDB(which);
  std::cout << which << ": " << input->GetNumberOfPoints() << " particles, resolution "
            << resolution << "\n";
  int failures = paotest::Check(input->GetNumberOfPoints() > 1000, "data read");
  for (int coverage : { vtkParticleVoxelizer::EXACT, vtkParticleVoxelizer::SAMPLED })
  {
    const Run cpu = Voxelize(input, resolution, vtkParticleVoxelizer::BACKEND_CPU,
      polydisperse ? vtkParticleVoxelizer::SCATTER : vtkParticleVoxelizer::GATHER, coverage);
    failures += paotest::Check(cpu.Label == (polydisperse ? "CPU/Scatter" : "CPU/Gather"), "CPU run: " + cpu.Label);
    for (int method : { vtkParticleVoxelizer::GATHER, vtkParticleVoxelizer::SCATTER,
           vtkParticleVoxelizer::SCATTER_SORTED })
    {
      const Run gpu = Voxelize(input, resolution, vtkParticleVoxelizer::BACKEND_GPU, method, coverage);
      failures += paotest::Check(gpu.Label.rfind("GPU/", 0) == 0, "GPU run: " + gpu.Label);
      if (polydisperse && method == vtkParticleVoxelizer::GATHER)
      {
        failures += paotest::Check(gpu.Label == "GPU/Gather+ScatterLarge", "split used: " + gpu.Label);
      }
      failures += Compare(gpu, cpu, 1e-5);
    }
  }
  return failures;
}
