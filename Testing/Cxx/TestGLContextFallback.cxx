// When no GL 4.3 context can be made, Auto falls back to the CPU with a warning that says why,
// and an explicit GPU request fails with an error naming the way out. ctest runs this with EGL
// forced and glvnd pointed at no vendor, so that EGL really fails here.
#include "ParticleAOHashGridTestUtilities.h"

#include "vtkParticleGLContext.h"

int main()
{
  vtkParticleGLContext* context = vtkParticleGLContext::GetGlobal();
  if (context->Initialize())
  {
    std::cerr << "expected no context, got " << context->GetAPIName() << "\n";
    return 1;
  }
  auto input = paotest::RandomParticles(1000, 10.0, 0.1, 0.3);
  int failures = 0;
  {
    paotest::ObservedHashGrid observed(input);
    vtkParticleHashGrid* grid = observed.Grid;
    paotest::MessageCounter* messages = observed.Messages;
    failures += paotest::Check(grid->Build(), "auto builds");
    failures += paotest::Check(std::string(grid->GetBackendUsed()) == "CPU", "on the CPU");
    failures += paotest::Check(messages->Warnings == 1 &&
        messages->Last.find("No OpenGL 4.3 context") != std::string::npos &&
        messages->Last.find("EGL surfaceless:") != std::string::npos, "warning says why: " + messages->Last);
  }
  {
    paotest::ObservedHashGrid observed(input, vtkParticleHashGrid::GPU);
    vtkParticleHashGrid* grid = observed.Grid;
    paotest::MessageCounter* messages = observed.Messages;
    failures += paotest::Check(!grid->Build() && messages->Errors == 1 &&
        messages->Last.find("SetBackendToCPU") != std::string::npos, "GPU request: error " + messages->Last);
  }
  std::cout << "failure reason:\n" << context->GetFailureReason();
  return failures;
}
