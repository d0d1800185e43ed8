#include "ParticleAOEstimatePass.h"

#include "ParticleAOEstimator.h"
#include "ParticleAOFrameBuffers.h"
#include "ParticleAOSceneGPU.h"
#include "ParticleAOSurfaceCache.h"

// The shaders, embedded from glsl/<name>.glsl.
#include "ParticleAOEstimatePassCommon.h"
#include "ParticleAOEstimatePassFS.h"
#include "ParticleAOSceneGPUHashGrid.h"
#include "ParticleAOSurfaceCacheMap.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"

#include "vtk_glew.h"

#include <algorithm>
#include <cmath>


namespace particleao
{

EstimatePass::EstimatePass() = default;
EstimatePass::~EstimatePass() = default;

void ColumnMajor(vtkMatrix4x4* m, float out[16])
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      out[4 * c + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}

namespace
{
// The least radius on screen, in pixels, of a sphere whose pixels read the surface cache; the
// pixels of smaller spheres estimate for themselves. Each pixel needs the four texels around
// it, and on a sphere a few pixels across those are four texels of its own: more than the one
// estimate of the pixel in the frame that fills the cache, and about as many in the frames
// after (a turned sphere's pixels fall between the texels estimated before). Measured on
// 1tii.pdb, turned 5 degrees a frame (RESULTS.md, "Small spheres on screen"): at 256^2 (atoms
// about 5 pixels in radius) the cache's frames took 242-253 ms cold and 77-125 ms turning, the
// pixels' own estimates 88-95 and 84-94; at 512^2 (8-10 pixels) the cache 447-453 and 139-162,
// the pixels' own 322-338 and 229-252.
constexpr float LeastCachePixels = 6.0f;

// View coordinates -> scene coordinates (scale, then minus the scene origin) and its normal
// matrix (the inverse transpose of its linear part), composed in double.
void SetViewToScene(vtkShaderProgram* program, vtkRenderer* ren, vtkActor* act,
  const double origin[3], double scale)
{
  vtkCamera* camera = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> mcvc, vcmc, toScene, vcScene;
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), act->GetMatrix(), mcvc);
  vtkMatrix4x4::Invert(mcvc, vcmc);
  for (int a = 0; a < 3; ++a)
  {
    toScene->SetElement(a, a, scale);
    toScene->SetElement(a, 3, -origin[a] * scale);
  }
  vtkMatrix4x4::Multiply4x4(toScene, vcmc, vcScene);
  float m4[16], m3[9];
  ColumnMajor(vcScene, m4);
  vtkNew<vtkMatrix3x3> linear, inverse;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear->SetElement(r, c, vcScene->GetElement(r, c));
    }
  }
  vtkMatrix3x3::Invert(linear, inverse);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      // N = (L^-1)^T in column-major order: element (row c, column r) of N is L^-1(r, c).
      m3[3 * r + c] = static_cast<float>(inverse->GetElement(r, c));
    }
  }
  program->SetUniformMatrix4x4("uVCToScene", m4);
  program->SetUniformMatrix3x3("uNormalToScene", m3);
  // Window depth -> view coordinates: the inverse of the projection VTK drew the impostors with.
  vtkNew<vtkMatrix4x4> dcvc;
  vtkMatrix4x4::Invert(
    camera->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1), dcvc);
  ColumnMajor(dcvc, m4);
  program->SetUniformMatrix4x4("uDCToVC", m4);
}
}

struct EstimatePass::Frame
{
  vtkOpenGLRenderWindow* Window;
  vtkRenderer* Renderer;
  vtkActor* Actor;
  const SceneGPU& Scene;
  FrameBuffers& Buffers;
  AOEstimator& Estimator;
  double AORadius;
  const SparseSettings& Sparse;
  std::string& Error;
};

bool EstimatePass::Draw(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act,
  const SceneGPU& scene, FrameBuffers& buffers, AOEstimator& estimator, double aoRadius,
  bool clear, const SparseSettings& sparse, std::string& error)
{
  const Frame frame{ window, ren, act, scene, buffers, estimator, aoRadius, sparse, error };
  if (estimator.Accumulates())
  {
    return this->DrawPass(0, frame, clear);
  }
  if (sparse.Cache)
  {
    return this->DrawCached(frame, clear);
  }
  return this->DrawUncached(frame, clear);
}

bool EstimatePass::DrawUncached(const Frame& frame, bool clear)
{
  return frame.Sparse.Enabled ? this->DrawSparse(frame, clear) : this->DrawPass(0, frame, clear);
}

bool EstimatePass::DrawSparse(const Frame& frame, bool clear)
{
  if (!this->DrawPass(1, frame, true))
  {
    return false;
  }
  this->BindPixelList(frame);
  bool ok = this->DrawPass(2, frame, clear);
  if (ok)
  {
    const unsigned int count = this->PixelListCount();
    ok = count == 0 || this->DrawPass(3, frame, false, count);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, 0);
  return ok;
}

void EstimatePass::BindPixelList(const Frame& frame)
{
  int size[2], origin[2];
  frame.Renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  const std::size_t bytes = sizeof(GLuint) * (1 + std::size_t(size[0]) * size[1]);
  if (!this->List)
  {
    glGenBuffers(1, &this->List);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->List);
  if (bytes != this->ListBytes)
  {
    glBufferData(GL_SHADER_STORAGE_BUFFER, bytes, nullptr, GL_DYNAMIC_COPY);
    this->ListBytes = bytes;
  }
  GLuint count = 0;
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(count), &count);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, this->List);
}

unsigned int EstimatePass::PixelListCount()
{
  // The count (4 bytes back) sizes pass 3; the framebuffer writes and the list's stores before
  // it are done before pass 3 reads the list and stores into the AO texture.
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  GLuint count = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->List);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(count), &count);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return count;
}

bool EstimatePass::DrawCached(const Frame& frame, bool clear)
{
  SurfaceCache& cache = *frame.Sparse.Cache;
  int size[2], origin[2];
  frame.Renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  const unsigned int budget = frame.Sparse.FineBudget;
  cache.ReserveList(std::size_t(size[0]) * size[1], budget ? budget : ~std::size_t(0));
  cache.Bind();
  if (cache.Pooled())
  {
    if (!this->DrawPass(7, frame, false))
    {
      cache.Unbind();
      return false;
    }
    if (!cache.HoldTiles())
    {
      // This view's spheres need more tiles than the cache may take: the pool starts again
      // empty at the next frame, and this one goes without it.
      cache.Unbind();
      cache.SetLastFrame(0, false);
      return this->DrawUncached(frame, clear);
    }
  }
  this->BindPixelList(frame);
  bool ok = this->DrawPass(4, frame, false);
  unsigned int asked = 0, coarse = 0;
  if (ok)
  {
    cache.ListCounts(asked, coarse);
  }
  // The fine texels past the list's fine part wait for a later frame.
  const unsigned int fine = std::min(asked, cache.FineCapacity());
  cache.SetLastFrame(fine + coarse, asked > fine);
  if (ok && fine > 0)
  {
    ok = this->DrawPass(5, frame, false, fine);
  }
  if (ok && coarse > 0)
  {
    ok = this->DrawPass(5, frame, false, coarse, cache.FineCapacity());
  }
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  ok = ok && this->DrawPass(6, frame, clear);
  if (ok)
  {
    const unsigned int pixels = this->PixelListCount();
    ok = pixels == 0 || this->DrawPass(3, frame, false, pixels);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, 0);
  cache.Unbind();
  return ok;
}

bool EstimatePass::DrawPass(
  int pass, const Frame& frame, bool clear, unsigned int listCount, unsigned int listStart)
{
  vtkOpenGLRenderWindow* window = frame.Window;
  vtkRenderer* ren = frame.Renderer;
  vtkActor* act = frame.Actor;
  const SceneGPU& scene = frame.Scene;
  FrameBuffers& buffers = frame.Buffers;
  AOEstimator& estimator = frame.Estimator;
  const std::string source = estimator.FragmentSource();
  std::unique_ptr<vtkOpenGLQuadHelper>& quad = this->Quads[pass];
  if (!quad || this->Sources[pass] != source)
  {
    const std::string fs = std::string(ParticleAOEstimatePassCommon) +
      ParticleAOSceneGPUHashGrid + (pass >= 4 ? ParticleAOSurfaceCacheMap : "") + source +
      "#define PARTICLEAO_PASS " + std::to_string(pass) + "\n" + ParticleAOEstimatePassFS;
    quad.reset(new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
    this->Sources[pass] = source;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  }
  vtkShaderProgram* program = quad->Program;
  if (!program || !program->GetCompiled())
  {
    const char* passes[Passes] = { "", " (sparse pass)", " (fill pass)", " (list pass)",
      " (surface cache: request pass)", " (surface cache: estimate pass)",
      " (surface cache: lookup pass)", " (surface cache: tiles pass)" };
    frame.Error = std::string("Cannot compile the ") + estimator.Name() + " AO shader" +
      passes[pass] + ".";
    return false;
  }
  const double* sceneOrigin = nullptr;
  double scale = 1.0;
  estimator.SceneFrame(scene, sceneOrigin, scale);
  SetViewToScene(program, ren, act, sceneOrigin, scale);
  program->SetUniformf("uAORadius", static_cast<float>(frame.AORadius * scale));
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  const float invSize[2] = { 1.0f / size[0], 1.0f / size[1] };
  program->SetUniform2f("uInvSize", invSize);
  buffers.BindGBufferTextures(program, "uGDepth", "uGNormal");
  { // The hash grid: the ray caster's scene, and the cones' near field.
    const int* d = scene.CellDims();
    glUniform3i(program->FindUniform("uCellDims"), d[0], d[1], d[2]);
    program->SetUniformf("uInvCellSize", static_cast<float>(1.0 / scene.CellSize()));
    program->SetUniformf("uMaxRadius", static_cast<float>(scene.MaxRadius()));
    glUniform1ui(program->FindUniform("uBudget"), scene.LoopBudget());
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, scene.CellStartsBuffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, scene.SortedParticlesBuffer());
  estimator.Bind(window, program, scene);
  if (pass == 2)
  {
    buffers.BindSparseTexture(program, "uSparse");
    // View units per input unit: the actor's scale (the camera's transform is rigid).
    const double actorScale = std::cbrt(std::abs(act->GetMatrix()->Determinant()));
    const double radius = frame.Sparse.LargestRadius * actorScale;
    // Measured on TestAOSparse's views against 6 and 10 pixels.
    program->SetUniformf("uLeastPixels2", 8.0f * 8.0f);
    program->SetUniformf("uRadius2", static_cast<float>(radius * radius));
  }
  if (pass == 4 || pass == 7)
  {
    program->SetUniformf("uLeastPixels2", LeastCachePixels * LeastCachePixels);
  }
  if (pass >= 4)
  {
    const int edge = frame.Sparse.Cache->Edge();
    glUniform1i(program->FindUniform("uTileEdge"), edge);
    glUniform1i(program->FindUniform("uCoarseEdge"), SurfaceCache::CoarseEdge(edge));
    glUniform1ui(program->FindUniform("uCacheSpheres"),
      static_cast<GLuint>(frame.Sparse.Cache->Spheres()));
  }
  if (pass == 4)
  {
    glUniform1ui(program->FindUniform("uFineCapacity"), frame.Sparse.Cache->FineCapacity());
    glUniform1i(program->FindUniform("uFineLimited"), frame.Sparse.FineBudget > 0 ? 1 : 0);
  }
  if (pass == 1)
  {
    buffers.DrawSparseEstimate(window, quad.get());
  }
  else if (pass == 3 || pass == 5)
  {
    buffers.DrawPacked(window, quad.get(), listCount,
      [program, pass, listCount, listStart](unsigned int offset, unsigned int width) {
        glUniform1ui(program->FindUniform("uListOffset"), listStart + offset);
        glUniform1ui(program->FindUniform("uListWidth"), width);
        if (pass == 5)
        {
          glUniform1ui(program->FindUniform("uListEnd"), listStart + listCount);
        }
      });
  }
  else
  {
    buffers.DrawEstimate(window, quad.get(), clear, estimator.Accumulates());
  }
  if (pass == 2)
  {
    buffers.UnbindSparseTexture();
  }
  for (GLuint b = 0; b < 2; ++b)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, 0);
  }
  estimator.Unbind(window);
  buffers.UnbindGBufferTextures();
  return true;
}

void EstimatePass::Release(vtkOpenGLRenderWindow* window)
{
  for (int pass = 0; pass < Passes; ++pass)
  {
    if (window && this->Quads[pass])
    {
      this->Quads[pass]->ReleaseGraphicsResources(window);
    }
    this->Quads[pass].reset();
    this->Sources[pass].clear();
  }
  if (window && this->List)
  {
    glDeleteBuffers(1, &this->List);
  }
  this->List = 0;
  this->ListBytes = 0;
}

}
