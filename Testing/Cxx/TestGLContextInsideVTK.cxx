// The headless context works while a VTK render window's GLX context is current on the calling
// thread (glvnd refuses eglMakeCurrent there), and that context is still current afterwards.
// Needs an X display (Xvfb): without one it reports skipped (125), not passed.
#include "ParticleAOTestUtilities.h"

#include "vtkParticleGLContext.h"
#include "vtkParticleHashGrid.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdlib>

int main()
{
  if (!std::getenv("DISPLAY"))
  {
    std::cout << "No DISPLAY: skipped (run under xvfb-run, as Utilities/test.sh does)\n";
    return paotest::Skip;
  }
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  window->SetSize(64, 64);
  window->SetOffScreenRendering(1);
  window->Render();
  window->MakeCurrent();
  int failures = paotest::Check(window->IsCurrent(), "render window current before");

  auto input = paotest::RandomParticles(50000, 20.0, 0.1, 0.4, 5);
  vtkNew<vtkParticleHashGrid> gpu, cpu;
  gpu->SetDataSet(input);
  cpu->SetDataSet(input);
  gpu->SetBackendToGPU();
  cpu->SetBackendToCPU();
  failures += paotest::Check(gpu->Build() && cpu->Build(), "builds with GLX current");
  failures += paotest::Check(paotest::CellSets(gpu->GetCellStarts(), gpu->GetSortedIds()) ==
      paotest::CellSets(cpu->GetCellStarts(), cpu->GetSortedIds()), "GPU grid equals CPU grid");
  failures += paotest::Check(window->IsCurrent(), "render window still current after");
  window->Render(); // and VTK still renders with it
  std::cout << "headless: " << vtkParticleGLContext::GetGlobal()->GetAPIName()
            << ", render window: " << window->ReportCapabilities() << "\n";
  return failures;
}
