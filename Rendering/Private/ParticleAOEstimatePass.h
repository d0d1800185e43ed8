/**
 * @file ParticleAOEstimatePass.h
 * @brief vtkParticleAOMapper's second pass: A estimated for every covered pixel of the G-buffer,
 * by one of the estimators (ParticleAOEstimator.h): cone tracing
 * (ParticleAOConeTracedEstimator.h) or ray casting (ParticleAORayCastEstimator.h).
 *
 * One full-screen quad (VTK's vtkOpenGLQuadHelper) per frame, its program built again only when
 * the estimator's part changes (the estimator, or for cones the number of near-field rays):
 * glsl/ParticleAOEstimatePassCommon.glsl + glsl/ParticleAOSceneGPUHashGrid.glsl + the
 * estimator's + glsl/ParticleAOEstimatePassFS.glsl. The pass sets what every estimator reads: the
 * view-to-scene transform (view coordinates to the estimator's scene frame) and the inverse
 * projection that rebuilds surface points from depth, composed in double here and reaching the
 * shader as float; R in scene units; the G-buffer; the hash grid.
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
class AOEstimator;
class FrameBuffers;
class SceneGPU;

/// Column-major floats of a row-major VTK matrix, for glUniformMatrix*fv(..., GL_FALSE, ...).
void ColumnMajor(vtkMatrix4x4* m, float out[16]);

class EstimatePass
{
public:
  EstimatePass();
  ~EstimatePass();

  /**
   * Draw `estimator`'s estimate with AO radius `aoRadius` (world units) into `buffers`' AO
   * texture (cleared first when `clear`; added to it when the estimator accumulates). Returns
   * false with `error` set when the shader does not compile.
   */
  bool Draw(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act, const SceneGPU& scene,
    FrameBuffers& buffers, AOEstimator& estimator, double aoRadius, bool clear,
    std::string& error);
  void Release(vtkOpenGLRenderWindow* window);

private:
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::string Source; // the estimator's part of Quad's program
};

}

#endif
