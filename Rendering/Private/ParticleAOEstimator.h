/**
 * @file ParticleAOEstimator.h
 * @brief The interface of vtkParticleAOMapper's AO estimators (strategies): cone tracing
 * (ParticleAOConeTracedEstimator.h) and ray casting (ParticleAORayCastEstimator.h).
 *
 * EstimatePass (ParticleAOEstimatePass.h) draws one full-screen quad whose fragment shader is
 * glsl/ParticleAOEstimatePassCommon.glsl + glsl/ParticleAOSceneGPUHashGrid.glsl + the estimator's
 * FragmentSource() (which defines `vec4 ParticleAOEstimate(vec3 p, vec3 n, ivec2 pixel)`: the
 * estimate's (sum, count) for the surface point p with normal n, in the estimator's scene
 * coordinates) + glsl/ParticleAOEstimatePassFS.glsl. The pass sets what every estimator reads (the
 * transforms from view to scene coordinates, R, the G-buffer, the hash grid); the estimator sets
 * its own uniforms and bindings before the draw (Bind) and undoes them after it (Unbind). Each
 * estimator takes its settings as its own struct.
 */
#ifndef ParticleAOEstimator_h
#define ParticleAOEstimator_h

#include <string>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;

namespace particleao
{
class SceneGPU;

class AOEstimator
{
public:
  /// `name` for messages; `accumulates`: each draw adds its estimate to the AO texture (rays
  /// over frames) instead of replacing it.
  AOEstimator(const char* name, bool accumulates)
    : EstimatorName(name)
    , AddsUp(accumulates)
  {
  }
  virtual ~AOEstimator() = default;
  AOEstimator(const AOEstimator&) = delete;
  AOEstimator& operator=(const AOEstimator&) = delete;

  const char* Name() const { return this->EstimatorName; }
  bool Accumulates() const { return this->AddsUp; }
  /// Whether the last draw ran out of the GPU's per-pixel loop budget at some pixel.
  bool OverBudget() const { return this->LastOverBudget; }

  /// The estimator's part of the fragment shader (the pass builds a new program when it changes).
  virtual std::string FragmentSource() const = 0;
  /// The estimator's scene coordinates: (world - origin) x scale.
  virtual void SceneFrame(const SceneGPU& scene, const double*& origin, double& scale) const = 0;
  /// Before the draw, with `program` bound: the estimator's uniforms, textures and buffers.
  virtual void Bind(
    vtkOpenGLRenderWindow* window, vtkShaderProgram* program, const SceneGPU& scene) = 0;
  /// After the draw: what Bind bound is unbound (and OverBudget known).
  virtual void Unbind(vtkOpenGLRenderWindow* window) = 0;
  /// The estimator's GL objects deleted (`window` current), or forgotten (nullptr: no context).
  virtual void Release(vtkOpenGLRenderWindow* window) { (void)window; }

protected:
  bool LastOverBudget = false;

private:
  const char* EstimatorName;
  bool AddsUp;
};

}

#endif
