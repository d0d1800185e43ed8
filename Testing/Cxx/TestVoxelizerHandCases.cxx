// Values known by hand, on every backend and method: one sphere of radius h/2 at a voxel centre
// (that voxel holds pi/6, no other voxel anything), centred on a voxel corner (each of the 8
// voxels around it holds pi/48), centred on a face (2 voxels, pi/12 each); empty input gives a
// 1x1x1 all-zero grid. Bounds are fixed to [0,4]^3 with resolution 4, so h = 1.
// "large": one sphere of radius 30 h (a 61^3 voxel box for a single scatter invocation, far
// beyond llvmpipe's 65,535 loop iterations per invocation unless the kernels split the work):
// sum d h^3 = 4/3 pi r^3 within 1e-5 relative, and voxels deep inside hold exactly 1.
// Usage: TestVoxelizerHandCases centre|corner|face|empty|large
#include "ParticleAOTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkParticleVoxelizer.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstring>
#include <map>

int main(int argc, char* argv[])
{
  const std::string which = argc > 1 ? argv[1] : "centre";
  const double pi = vtkMath::Pi();
  vtkNew<vtkPoints> points;
  std::map<int, double> expected; // voxel index -> value; every other voxel 0
  auto index = [](int i, int j, int k) { return i + 4 * (j + 4 * k); };
  if (which == "centre")
  {
    points->InsertNextPoint(1.5, 2.5, 0.5);
    expected[index(1, 2, 0)] = pi / 6;
  }
  else if (which == "corner")
  {
    points->InsertNextPoint(2, 2, 2);
    for (int k : { 1, 2 })
      for (int j : { 1, 2 })
        for (int i : { 1, 2 })
          expected[index(i, j, k)] = pi / 48;
  }
  else if (which == "face")
  {
    points->InsertNextPoint(2, 1.5, 3.5);
    expected[index(1, 1, 3)] = pi / 12;
    expected[index(2, 1, 3)] = pi / 12;
  }
  else if (which == "large")
  {
    points->InsertNextPoint(32, 32, 32);
  }
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  int failures = 0;
  for (int backend : { vtkParticleVoxelizer::BACKEND_GPU, vtkParticleVoxelizer::BACKEND_CPU })
  {
    for (int method : { vtkParticleVoxelizer::GATHER, vtkParticleVoxelizer::SCATTER,
           vtkParticleVoxelizer::SCATTER_SORTED })
    {
      vtkNew<vtkParticleVoxelizer> vox;
      vtkNew<paotest::MessageCounter> messages;
      messages->Observe(vox);
      vox->SetInputData(input);
      vox->SetRadius(which == "large" ? 30.0 : 0.5);
      vox->SetBackend(backend);
      vox->SetMethod(method);
      if (which == "large")
      {
        vox->SetBounds(0, 64, 0, 64, 0, 64);
        vox->SetResolution(64);
      }
      else if (which != "empty")
      {
        vox->SetBounds(0, 4, 0, 4, 0, 4);
        vox->SetResolution(4);
      }
      vox->Update();
      vtkImageData* image = vox->GetOutput();
      auto* density = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("density"));
      const std::string label = which + " " +
        vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("backend_used"))->GetValue(0) +
        "/" + vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("method_used"))->GetValue(0);
      failures += paotest::Check(messages->Errors == 0 && density, label + ": output");
      if (!density)
      {
        continue;
      }
      if (which == "empty")
      {
        int dims[3];
        image->GetDimensions(dims);
        failures += paotest::Check(dims[0] == 1 && dims[1] == 1 && dims[2] == 1 &&
            density->GetValue(0) == 0.0f, label + ": 1x1x1 zero grid");
        continue;
      }
      if (which == "large")
      {
        double mass = 0.0;
        for (vtkIdType v = 0; v < density->GetNumberOfValues(); ++v)
        {
          mass += density->GetValue(v);
        }
        const double ball = 4.0 / 3.0 * pi * 30.0 * 30.0 * 30.0;
        const double rel = std::abs(mass - ball) / ball;
        failures += paotest::Check(rel <= 1e-5, label + ": mass error " + std::to_string(rel));
        failures += paotest::Check(density->GetValue(32 + 64 * (32 + 64 * 32)) == 1.0f &&
            density->GetValue(10 + 64 * (32 + 64 * 32)) == 1.0f, label + ": inside is 1");
        std::cout << label << ": relative mass error " << rel << "\n";
        continue;
      }
      failures += paotest::Check(density->GetNumberOfValues() == 64, label + ": 4^3 voxels");
      double worst = 0.0;
      for (vtkIdType v = 0; v < density->GetNumberOfValues(); ++v)
      {
        const auto it = expected.find(int(v));
        worst = std::max(worst, std::abs(density->GetValue(v) - (it == expected.end() ? 0.0 : it->second)));
      }
      failures += paotest::Check(worst <= 1e-6, label + ": max error " + std::to_string(worst));
      // The output's point (i,j,k) is the voxel centre.
      double origin[3], spacing[3];
      image->GetOrigin(origin);
      image->GetSpacing(spacing);
      failures += paotest::Check(origin[0] == 0.5 && origin[1] == 0.5 && origin[2] == 0.5 &&
          spacing[0] == 1.0, label + ": origin at the first voxel's centre");
      std::cout << label << ": max error " << worst << "\n";
    }
  }
  return failures;
}
