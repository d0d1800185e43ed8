/**
 * @file ParticleAOFrameBuffers.h
 * @brief vtkParticleAOMapper's off-screen buffers: the G-buffer and the AO estimate.
 *
 * G-buffer (one framebuffer of the viewport's size): colour 0 = the shaded impostors (RGBA8),
 * 1 = view-space normal and the point id + 1 (RGBA32F), and depth (32F, 1 where no particle is),
 * from which the estimators rebuild each surface point (24 bytes per pixel). AO estimate: RGBA32F, per pixel (sum
 * of A estimates, their count), filled by the estimator's full-screen pass, with additive blending
 * when rays accumulate over frames. Sparse estimate: RGBA32F, one texel per 2 x 2 pixels (A, 1,
 * which pixel of the block, its point id + 1), that a cone-traced frame estimates first (glsl/ParticleAOEstimatePassFS.glsl).
 * Every method saves and restores the VTK state it changes (framebuffer bindings, viewport,
 * scissor, blending, depth test, clear colour).
 */
#ifndef ParticleAOFrameBuffers_h
#define ParticleAOFrameBuffers_h

#include "vtkNew.h"

#include <cstddef>
#include <functional>
#include <vector>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace particleao
{

class FrameBuffers
{
public:
  FrameBuffers();
  ~FrameBuffers();

  /// (Re)allocate for a viewport of width x height; keeps the buffers when the size is the same.
  void Resize(vtkOpenGLRenderWindow* window, int width, int height);
  /// Run `draw` (the impostors) into the cleared G-buffer.
  void RenderGBuffer(vtkOpenGLRenderWindow* window, const std::function<void()>& draw);
  /// Bind the depth and normal textures to the program's samplers (until Unbind).
  void BindGBufferTextures(vtkShaderProgram* program, const char* depth, const char* normals);
  void UnbindGBufferTextures();
  /// Draw the estimator's full-screen pass into the AO texture: cleared first when `clear`,
  /// added to what is there when `accumulate`, else replacing it.
  void DrawEstimate(
    vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad, bool clear, bool accumulate);
  /// Draw the sparse estimate (one fragment per 2 x 2 block of the viewport) into the sparse
  /// texture (half the viewport's size, rounded up; cleared first).
  void DrawSparseEstimate(vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad);
  /// Draw `quad` over `count` fragments of the sparse framebuffer, in rows of its width (in
  /// chunks of its size; `before(offset, width)` runs before each), with the AO texture bound
  /// as image unit 0 for the shader's imageStore (the attachment's contents are not kept).
  void DrawPacked(vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad, unsigned int count,
    const std::function<void(unsigned int offset, unsigned int width)>& before);
  /// Bind the sparse texture to the program's sampler `name` (until Unbind).
  void BindSparseTexture(vtkShaderProgram* program, const char* name);
  void UnbindSparseTexture();
  /// Draw `quad` (glsl/ParticleAOFrameBuffersCompositeFS.glsl) over the current framebuffer's
  /// viewport with the G-buffer's colour, depth and the AO texture bound to its samplers; depth
  /// test and depth writes on, no blending.
  void Composite(vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad, const int origin[2],
    bool aoOnly);
  ///@{
  /// The AO texture for the impostors' shading pass.
  void ActivateAOTexture();
  void DeactivateAOTexture();
  int AOTextureUnit();
  ///@}
  /// The AO texture read back: 4 floats per pixel (sum, count, 0, 0), row by row from the bottom.
  std::vector<float> ReadAOTexture(vtkOpenGLRenderWindow* window, int size[2]);
  void Release(vtkWindow* window);
  /// Bytes of the textures (colour 4, normals 16, depth 4, AO 16 per pixel, the sparse estimate
  /// 16 per 2 x 2 pixels).
  std::size_t GPUBytes() const;

private:
  vtkNew<vtkOpenGLFramebufferObject> GBuffer;
  vtkNew<vtkOpenGLFramebufferObject> Estimate;
  vtkNew<vtkTextureObject> Colour;
  vtkNew<vtkTextureObject> Normals;
  vtkNew<vtkTextureObject> Depth;
  vtkNew<vtkTextureObject> AO;
  vtkNew<vtkOpenGLFramebufferObject> SparseEstimate;
  vtkNew<vtkTextureObject> Sparse;
  int Size[2] = { 0, 0 };
};

}

#endif
