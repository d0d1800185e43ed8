/**
 * @file ParticleAORayCastEstimator.h
 * @brief vtkParticleAOMapper's RayCast estimator (the ground truth): cosine-weighted random rays
 * through the hash grid with exact ray-sphere tests (glsl/ParticleAORayCastEstimatorFS.glsl).
 *
 * Scene coordinates are world units from the hash grid's origin. Each draw adds (visible rays,
 * rays traced) per pixel to the AO texture, so that rays accumulate over frames. A pixel whose
 * walk through the grid exceeds the GPU's loop budget keeps the rays it finished and sets a flag
 * in a one-word storage buffer, read back after the draw (OverBudget).
 */
#ifndef ParticleAORayCastEstimator_h
#define ParticleAORayCastEstimator_h

#include "ParticleAOEstimator.h"

namespace particleao
{

struct RayCastSettings
{
  int Rays = 1;           ///< rays per pixel in this draw
  unsigned int Frame = 0; ///< seeds the random numbers
};

class RayCastEstimator : public AOEstimator
{
public:
  RayCastEstimator();
  void SetSettings(const RayCastSettings& settings) { this->Settings = settings; }

  std::string FragmentSource() const override;
  void SceneFrame(const SceneGPU& scene, const double*& origin, double& scale) const override;
  void Bind(
    vtkOpenGLRenderWindow* window, vtkShaderProgram* program, const SceneGPU& scene) override;
  void Unbind(vtkOpenGLRenderWindow* window) override;
  void Release(vtkOpenGLRenderWindow* window) override;

private:
  RayCastSettings Settings;
  unsigned int OverBudgetBuffer = 0; // storage buffer: the shader's budget flag
};

}

#endif
