#include "ParticleAOEstimatePass.h"

#include "ParticleAOEstimator.h"
#include "ParticleAOFrameBuffers.h"
#include "ParticleAOSceneGPU.h"

// The shaders, embedded from glsl/<name>.glsl.
#include "ParticleAOEstimatePassCommon.h"
#include "ParticleAOEstimatePassFS.h"
#include "ParticleAOSceneGPUHashGrid.h"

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

bool EstimatePass::Draw(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act,
  const SceneGPU& scene, FrameBuffers& buffers, AOEstimator& estimator, double aoRadius,
  bool clear, std::string& error)
{
  const std::string source = estimator.FragmentSource();
  if (!this->Quad || this->Source != source)
  {
    const std::string fs = std::string(ParticleAOEstimatePassCommon) +
      ParticleAOSceneGPUHashGrid + source + ParticleAOEstimatePassFS;
    this->Quad.reset(new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
    this->Source = source;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  vtkShaderProgram* program = this->Quad->Program;
  if (!program || !program->GetCompiled())
  {
    error = std::string("Cannot compile the ") + estimator.Name() + " AO shader.";
    return false;
  }
  const double* sceneOrigin = nullptr;
  double scale = 1.0;
  estimator.SceneFrame(scene, sceneOrigin, scale);
  SetViewToScene(program, ren, act, sceneOrigin, scale);
  program->SetUniformf("uAORadius", static_cast<float>(aoRadius * scale));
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
  buffers.DrawEstimate(window, this->Quad.get(), clear, estimator.Accumulates());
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
  if (window && this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
  }
  this->Quad.reset();
  this->Source.clear();
}

}
