/**
 * @file ParticleAOEstimatePass.h
 * @brief vtkParticleAOMapper's second pass: A estimated for every covered pixel of the G-buffer,
 * by cone tracing (glsl/ParticleAOConeTracedEstimatorFS.glsl, with its exact near field
 * glsl/ParticleAOConeTracedEstimatorNearField.glsl) or ray casting
 * (glsl/ParticleAORayCastEstimatorFS.glsl).
 *
 * One full-screen quad (VTK's vtkOpenGLQuadHelper) per frame, its program built once per mode
 * (and, for cones, per number of near-field rays, a #define):
 * glsl/ParticleAOEstimatePassCommon.glsl + glsl/ParticleAOSceneGPUHashGrid.glsl + the estimator +
 * glsl/ParticleAOEstimatePassFS.glsl. The view-to-scene transform (view coordinates to the estimator's frame: voxel units for cones, world units from the hash grid's
 * origin for rays) and the inverse projection that rebuilds surface points from depth are
 * composed in double here and reach the shader as float.
 */
#ifndef ParticleAOEstimatePass_h
#define ParticleAOEstimatePass_h

#include <memory>
#include <string>

class vtkActor;
class vtkMatrix4x4;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;

namespace particleao
{
class FrameBuffers;
class SceneGPU;
struct ConeSet;

/// Column-major floats of a row-major VTK matrix, for glUniformMatrix*fv(..., GL_FALSE, ...).
void ColumnMajor(vtkMatrix4x4* m, float out[16]);

struct EstimateSettings
{
  bool RayCast = false;
  double AORadius = 1.0; ///< R, in the input's units
  // ConeTraced
  const ConeSet* Cones = nullptr;
  double TanHalfAperture = 0.0;
  double LevelBias = 0.0;
  /// The near field's rays (0: none; glsl/ParticleAOConeTracedEstimatorNearField.glsl).
  int NearRays = 0;
  double NearLength = 0.0;  ///< the near field's length, in the input's units (<= AORadius)
  // RayCast
  int Rays = 1;            ///< rays per pixel in this frame
  unsigned int Frame = 0;  ///< seeds the random numbers
};

class EstimatePass
{
public:
  EstimatePass();
  ~EstimatePass();

  /**
   * Draw the estimate into `buffers`' AO texture (cleared first when `clear`; ray casting adds
   * to it). Returns false with `error` set when the shader does not compile. `overBudget` is
   * set when the ray caster ran out of its per-pixel loop budget somewhere.
   */
  bool Draw(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act, const SceneGPU& scene,
    FrameBuffers& buffers, const EstimateSettings& settings, bool clear, bool& overBudget,
    std::string& error);
  void Release(vtkOpenGLRenderWindow* window);

private:
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int Mode = -1;              // the estimator Quad was built for (1 rays, 2 + near rays: cones)
  unsigned int OverBudget = 0; // storage buffer: the ray caster's budget flag
};

}

#endif
