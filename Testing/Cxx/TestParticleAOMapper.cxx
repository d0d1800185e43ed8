// Regression images of vtkParticleAOMapper on real data (Data/1tii.pdb, 5,489 atoms coloured by
// B-factor through a lookup table), beside another actor (a plane cutting through the molecule:
// the impostors' depth must composite with it): AO mode none, ConeTraced, RayCast (converged at
// 64 rays per pixel). Usage:
//   TestParticleAOMapper <none|cone|ray> -V <baseline.png> -T <dir>
//                        [--a-baseline <baseline A .vti>] [--write-a <new A baseline .vti>]
// Two comparisons: the PNG with VTK's vtkRegressionTestImage (colours, the plane composited with
// the impostors; its default threshold is lax: a cone image scaled by 0.8 passes it), and, with
// --a-baseline, the float accessibility A of every pixel (GetAOImage) against a stored float
// baseline, strict enough to see a 5 % error in A (CompareA below; the same comparison is checked to fail
// for the image's A scaled by 0.95). RayCast is deterministic for a fixed sequence of frames
// (the rays are seeded by pixel and frame number), so its baseline is exact, not a noise level.
// Needs an X display (Xvfb): without one it reports skipped (125).
#include "ParticleAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkParticleAOMapper.h"
#include "vtkParticlePDBReader.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

namespace
{
// Tolerances of the A comparison, per pixel covered in both images (A in [0, 1]). Measured
// (Release, Mesa 22.3 llvmpipe, 3 runs each, and with LP_NUM_THREADS=1 and 4): RayCast gives
// the same A bit for bit, ConeTraced within 1.2e-7 (RMSE 2e-9: the order of the voxelizer's
// atomic float adds), the covered pixels are the same. A 5 % error (A x 0.95) gives RMSE 0.038
// (cone) and 0.036 (ray), mean difference -0.035 and -0.034 (this program prints it every run).
// The limits leave room for another GL implementation's rounding (float sums in another order,
// rays grazing a sphere turning from hit to miss, another rasterizer's silhouettes) and still
// fail a 5 % error by a factor of 3.5 (RMSE) and 7 (mean).
constexpr double MaxRMSE = 0.01;          // root mean square of A - A_baseline
constexpr double MaxMeanDifference = 0.005; // |mean(A - A_baseline)|: a bias, however spread
constexpr double MaxCoverageMismatch = 0.002; // fraction of pixels covered in one image only

struct AOError
{
  double RMSE = 0.0, Mean = 0.0, MaxAbs = 0.0, CoverageMismatch = 0.0;
  bool Pass() const
  {
    return this->RMSE <= MaxRMSE && std::abs(this->Mean) <= MaxMeanDifference &&
      this->CoverageMismatch <= MaxCoverageMismatch;
  }
};

// A (with `change` applied to each covered pixel's value) against the baseline.
AOError CompareA(vtkFloatArray* a, vtkFloatArray* base, const std::function<double(double)>& change)
{
  AOError e;
  long long both = 0, mismatch = 0;
  double sum = 0.0, sum2 = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    const double x = a->GetValue(i), y = base->GetValue(i);
    if (std::isnan(x) != std::isnan(y))
    {
      ++mismatch;
      continue;
    }
    if (std::isnan(x))
    {
      continue;
    }
    const double d = change(x) - y;
    sum += d;
    sum2 += d * d;
    e.MaxAbs = std::max(e.MaxAbs, std::abs(d));
    ++both;
  }
  e.RMSE = both ? std::sqrt(sum2 / both) : 1.0;
  e.Mean = both ? sum / both : 1.0;
  e.CoverageMismatch = double(mismatch) / std::max<vtkIdType>(1, a->GetNumberOfValues());
  return e;
}

void Print(const char* what, const AOError& e)
{
  std::printf("  %-22s RMSE %.5f  mean %+.5f  max |d| %.4f  coverage mismatch %.5f  -> %s\n",
    what, e.RMSE, e.Mean, e.MaxAbs, e.CoverageMismatch, e.Pass() ? "passes" : "fails");
}

// The A comparison, and the check that it sees a 5 % error. Returns the number of failures.
int CheckA(vtkParticleAOMapper* mapper, const char* baselineFile, const char* writeFile)
{
  vtkNew<vtkFloatArray> a;
  int size[2];
  if (!mapper->GetAOImage(a, size))
  {
    return paotest::Check(false, "GetAOImage: no AO image");
  }
  if (writeFile)
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(size[0], size[1], 1);
    a->SetName("A");
    image->GetPointData()->SetScalars(a);
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(writeFile);
    writer->SetInputData(image);
    writer->SetCompressorTypeToZLib();
    writer->Write();
    std::cout << "wrote the A baseline " << writeFile << "\n";
  }
  if (!baselineFile)
  {
    return 0;
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(baselineFile);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  auto* base = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("A"));
  int dims[3];
  image->GetDimensions(dims);
  if (!base || dims[0] != size[0] || dims[1] != size[1])
  {
    return paotest::Check(false, std::string("A baseline ") + baselineFile +
        ": missing, without a float array \"A\", or not " + std::to_string(size[0]) + " x " +
        std::to_string(size[1]));
  }
  std::printf("A against %s (pass: RMSE <= %.3f, |mean| <= %.3f, coverage mismatch <= %.3f)\n",
    baselineFile, MaxRMSE, MaxMeanDifference, MaxCoverageMismatch);
  const AOError real = CompareA(a, base, [](double x) { return x; });
  Print("rendered A", real);
  // The comparison must see a 5 % error (and, for the record, the errors VTK's PNG threshold
  // misses).
  const AOError scaled95 = CompareA(a, base, [](double x) { return 0.95 * x; });
  Print("A x 0.95", scaled95);
  Print("A x 0.8", CompareA(a, base, [](double x) { return 0.8 * x; }));
  Print("A + 40/255", CompareA(a, base, [](double x) { return std::min(1.0, x + 40.0 / 255.0); }));
  int failures = paotest::Check(real.Pass(), "the rendered A differs from the A baseline");
  failures += paotest::Check(!scaled95.Pass(), "the A comparison does not see A x 0.95");
  return failures;
}
}

int main(int argc, char* argv[])
{
  if (!std::getenv("DISPLAY"))
  {
    std::cout << "No DISPLAY: skipped (run under xvfb-run, as Utilities/test.sh does)\n";
    return paotest::Skip;
  }
  const std::string mode = argc > 1 ? argv[1] : "none";
  const char* baselineA = nullptr;
  const char* writeA = nullptr;
  for (int i = 2; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--a-baseline"))
    {
      baselineA = argv[i + 1];
    }
    else if (!std::strcmp(argv[i], "--write-a"))
    {
      writeA = argv[i + 1];
    }
  }
  if (mode != "none" && mode != "cone" && mode != "ray")
  {
    std::cerr << "TestParticleAOMapper: unknown mode '" << mode << "' (none, cone or ray)\n";
    return 1;
  }
  vtkNew<vtkParticlePDBReader> reader;
  reader->SetFileName(paotest::DataFile("1tii.pdb").c_str());
  reader->Update();
  if (!reader->GetOutput()->GetPointData()->GetArray("bfactor"))
  {
    std::cerr << "FAIL: no atoms read from " << paotest::DataFile("1tii.pdb")
              << " (set PARTICLEAO_DATA to the project's Data/, as ctest does)\n";
    return 1;
  }

  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.6, 0.0);
  lut->SetTableRange(reader->GetOutput()->GetPointData()->GetArray("bfactor")->GetRange());
  vtkNew<vtkParticleAOMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("bfactor");
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  if (mode == "cone")
  {
    mapper->SetAOModeToConeTraced();
  }
  else if (mode == "ray")
  {
    mapper->SetAOModeToRayCast();
    mapper->SetRaysPerFrame(8);
    mapper->SetTotalRays(64);
  }
  vtkNew<vtkActor> atoms;
  atoms->SetMapper(mapper);
  atoms->GetProperty()->SetAmbient(0.3);
  atoms->GetProperty()->SetDiffuse(0.7);

  // A plane through the molecule's centre: half the atoms show in front of it.
  double b[6];
  reader->GetOutput()->GetBounds(b);
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(b[0] - 5, b[2] - 5, 0.5 * (b[4] + b[5]));
  plane->SetPoint1(b[1] + 5, b[2] - 5, 0.5 * (b[4] + b[5]));
  plane->SetPoint2(b[0] - 5, b[3] + 5, 0.5 * (b[4] + b[5]));
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> planeActor;
  planeActor->SetMapper(planeMapper);
  planeActor->GetProperty()->SetColor(0.85, 0.85, 0.8);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(atoms);
  renderer->AddActor(planeActor);
  renderer->SetBackground(0.1, 0.1, 0.15);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->SetSize(300, 300);
  window->SetOffScreenRendering(1);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35);
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();
  window->Render();
  while (mode == "ray" && !mapper->IsConverged())
  {
    window->Render();
  }
  int failures = mode == "none" ? 0 : CheckA(mapper, baselineA, writeA);
  const int result = vtkRegressionTestImage(window);
  failures += paotest::Check(result == vtkRegressionTester::PASSED, "the PNG differs from its baseline");
  return failures ? 1 : 0;
}
