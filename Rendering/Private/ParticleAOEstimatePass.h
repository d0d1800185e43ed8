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

#include <cstddef>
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
class SurfaceCache;

/// Column-major floats of a row-major VTK matrix, for glUniformMatrix*fv(..., GL_FALSE, ...).
void ColumnMajor(vtkMatrix4x4* m, float out[16]);

/// The sparse estimate (vtkParticleAOMapper::SparseEstimate; glsl/ParticleAOEstimatePassFS.glsl):
/// one pixel per 2 x 2 block estimated, the others from those on their own surface, the rest
/// packed into a list and estimated together. For estimators that do not accumulate.
struct SparseSettings
{
  bool Enabled = false;
  double LargestRadius = 0.0; ///< the spheres' largest radius, in the input's units
  /// The surface cache (ParticleAOSurfaceCache.h, prepared for this frame), or nullptr: when set
  /// (and the estimator does not accumulate), pixels read A from it instead of the sparse estimate.
  SurfaceCache* Cache = nullptr;
  /// The most fine cache texels this frame estimates (the rest wait for later frames, their
  /// pixels reading the coarse map); 0: no limit.
  unsigned int FineBudget = 0;
};

class EstimatePass
{
public:
  EstimatePass();
  ~EstimatePass();

  /**
   * Draw `estimator`'s estimate with AO radius `aoRadius` (world units) into `buffers`' AO
   * texture (cleared first when `clear`; added to it when the estimator accumulates), sparse
   * when `sparse` says so and the estimator does not accumulate. Returns false with `error` set
   * when a shader does not compile.
   */
  bool Draw(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act, const SceneGPU& scene,
    FrameBuffers& buffers, AOEstimator& estimator, double aoRadius, bool clear,
    const SparseSettings& sparse, std::string& error);
  void Release(vtkOpenGLRenderWindow* window);

private:
  struct Frame; // one Draw's arguments
  static constexpr int Passes = 8;
  // One pass of glsl/ParticleAOEstimatePassFS.glsl (PARTICLEAO_PASS `pass`: 0 every pixel,
  // 1 sparse, 2 fill, 3 the fill's list of `listCount` pixels; with the surface cache 4 request,
  // 5 `listCount` texels of the cache's list from entry `listStart` on, 6 lookup, 7 the pool's
  // tiles given).
  bool DrawPass(int pass, const Frame& frame, bool clear, unsigned int listCount = 0,
    unsigned int listStart = 0);
  // Sparse, fill, then the fill's list.
  bool DrawSparse(const Frame& frame, bool clear);
  // Request, the requested texels, lookup, then the request's list of pixels that estimate for
  // themselves (those of spheres too small on screen for the cache to pay); first, from a pool
  // of tiles, those the view's spheres need (without the cache where the pool cannot hold them).
  bool DrawCached(const Frame& frame, bool clear);
  // Without the cache: sparse, or every pixel.
  bool DrawUncached(const Frame& frame, bool clear);
  // The list of pixels of passes 2-4 (a count, then at most one entry per pixel of the
  // viewport), emptied and bound to binding 3; and its count after the pass that filled it.
  void BindPixelList(const Frame& frame);
  unsigned int PixelListCount();

  std::unique_ptr<vtkOpenGLQuadHelper> Quads[Passes]; // per pass
  std::string Sources[Passes]; // the estimator's part of each program
  unsigned int List = 0;  // storage buffer: the list of pixels to estimate (pass 3)
  std::size_t ListBytes = 0;
};

}

#endif
