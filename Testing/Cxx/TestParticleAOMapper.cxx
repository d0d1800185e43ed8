// Regression images of vtkParticleAOMapper on real data (Data/1tii.pdb, 5,489 atoms coloured by
// B-factor through a lookup table), beside another actor (a plane cutting through the molecule:
// the impostors' depth must composite with it): AO mode none, ConeTraced, RayCast (converged at
// 64 rays per pixel). Usage: TestParticleAOMapper <none|cone|ray> -V <baseline.png> -T <dir>.
// Needs an X display (Xvfb): without one it reports skipped (125).
#include "ParticleAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLookupTable.h"
#include "vtkParticleAOMapper.h"
#include "vtkParticlePDBReader.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (!std::getenv("DISPLAY"))
  {
    std::cout << "No DISPLAY: skipped (run under xvfb-run, as Utilities/test.sh does)\n";
    return paotest::Skip;
  }
  const std::string mode = argc > 1 ? argv[1] : "none";
  vtkNew<vtkParticlePDBReader> reader;
  reader->SetFileName(paotest::DataFile("1tii.pdb").c_str());
  reader->Update();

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
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? 0 : 1;
}
