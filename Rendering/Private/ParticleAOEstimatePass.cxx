#include "ParticleAOEstimatePass.h"

#include "ParticleAOConeSet.h"
#include "ParticleAOFrameBuffers.h"
#include "ParticleAOSceneGPU.h"

// The shaders, embedded from glsl/<name>.glsl.
#include "ParticleAOConeTracedEstimatorFS.h"
#include "ParticleAOConeTracedEstimatorNearField.h"
#include "ParticleAOEstimatePassCommon.h"
#include "ParticleAOEstimatePassFS.h"
#include "ParticleAORayCastEstimatorFS.h"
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
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureUnitManager.h"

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
  const SceneGPU& scene, FrameBuffers& buffers, const EstimateSettings& settings, bool clear,
  bool& overBudget, std::string& error)
{
  overBudget = false;
  const int nearRays =
    settings.RayCast || settings.NearLength <= 0.0 ? 0 : std::min(32, std::max(0, settings.NearRays));
  const int mode = settings.RayCast ? 1 : 2 + nearRays;
  if (!this->Quad || this->Mode != mode)
  {
    const std::string fs = std::string(ParticleAOEstimatePassCommon) + ParticleAOSceneGPUHashGrid +
      (settings.RayCast ? std::string(ParticleAORayCastEstimatorFS)
                        : "#define PARTICLEAO_NEAR_RAYS " + std::to_string(nearRays) + "\n" +
            (nearRays > 0 ? ParticleAOConeTracedEstimatorNearField : "") +
            ParticleAOConeTracedEstimatorFS) +
      ParticleAOEstimatePassFS;
    this->Quad.reset(new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
    this->Mode = mode;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  vtkShaderProgram* program = this->Quad->Program;
  if (!program || !program->GetCompiled())
  {
    error = std::string("Cannot compile the ") + (settings.RayCast ? "RayCast" : "ConeTraced") +
      " AO shader.";
    return false;
  }
  const double scale = settings.RayCast ? 1.0 : 1.0 / scene.VoxelSize();
  SetViewToScene(program, ren, act, settings.RayCast ? scene.GridOrigin() : scene.VoxelOrigin(),
    scale);
  program->SetUniformf("uAORadius", static_cast<float>(settings.AORadius * scale));
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  const float invSize[2] = { 1.0f / size[0], 1.0f / size[1] };
  program->SetUniform2f("uInvSize", invSize);
  buffers.BindGBufferTextures(program, "uGDepth", "uGNormal");

  vtkTextureUnitManager* units = window->GetTextureUnitManager();
  int pyramidUnit = -1;
  { // The hash grid: the ray caster's scene, and the cones' near field.
    const int* d = scene.CellDims();
    glUniform3i(program->FindUniform("uCellDims"), d[0], d[1], d[2]);
    program->SetUniformf("uInvCellSize", static_cast<float>(1.0 / scene.CellSize()));
    program->SetUniformf("uMaxRadius", static_cast<float>(scene.MaxRadius()));
    glUniform1ui(program->FindUniform("uBudget"), scene.LoopBudget());
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, scene.CellStartsBuffer());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, scene.SortedParticlesBuffer());
  if (settings.RayCast)
  {
    program->SetUniformi("uRays", settings.Rays);
    glUniform1ui(program->FindUniform("uFrame"), settings.Frame);
    const GLuint zero = 0;
    if (!this->OverBudget)
    {
      glGenBuffers(1, &this->OverBudget);
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->OverBudget);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(zero), &zero, GL_DYNAMIC_READ);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, this->OverBudget);
  }
  else
  {
    pyramidUnit = units->Allocate();
    window->GetState()->vtkglActiveTexture(GL_TEXTURE0 + pyramidUnit);
    glBindTexture(GL_TEXTURE_3D, scene.PyramidTexture());
    program->SetUniformi("uPyramid", pyramidUnit);
    const int* d = scene.PaddedDims();
    const float inv[3] = { 1.0f / d[0], 1.0f / d[1], 1.0f / d[2] };
    program->SetUniform3f("uInvPaddedDims", inv);
    const int n = static_cast<int>(settings.Cones->Weights.size());
    program->SetUniformi("uCones", n);
    program->SetUniform3fv("uConeDirs", n, settings.Cones->Directions.data());
    program->SetUniform1fv("uConeWeights", n, settings.Cones->Weights.data());
    program->SetUniformf("uTanHalfAperture", static_cast<float>(settings.TanHalfAperture));
    program->SetUniformf("uMaxLod", static_cast<float>(scene.NumberOfLevels() - 1));
    const double h = scene.VoxelSize();
    program->SetUniformf("uStartOffset", 1.0f); // voxels
    program->SetUniformf("uStepFactor", 0.5f);  // measured: 1.0 is not better overall
    program->SetUniformf("uLodBias", static_cast<float>(settings.LevelBias));
    if (nearRays > 0)
    {
      ConeSet cones = *settings.Cones;
      AddNearRays(cones, nearRays);
      program->SetUniform3fv("uNearDirs", nearRays, cones.NearDirections.data());
      program->SetUniform1iv("uConeRays", n, cones.ConeRays.data());
      program->SetUniformf("uNearLength", static_cast<float>(settings.NearLength));
      // Thick rays half as wide as a ray's share of the hemisphere (a cone of solid angle
      // 2 pi / rays): measured on the suite against 0 (binary rays), 0.35, 0.7 and 1.
      program->SetUniformf(
        "uNearTan", static_cast<float>(0.5 * std::tan(std::acos(1.0 - 1.0 / nearRays))));
    }
    program->SetUniformf(
      "uFarStart", static_cast<float>(nearRays > 0 ? settings.NearLength / h : 0.0)); // voxels
    program->SetUniformf("uVoxelSize", static_cast<float>(h));
    const double* vo = scene.VoxelOrigin();
    const double* go = scene.GridOrigin();
    const float toGrid[3] = { static_cast<float>(vo[0] - go[0]), static_cast<float>(vo[1] - go[1]),
      static_cast<float>(vo[2] - go[2]) };
    program->SetUniform3f("uVoxelToGrid", toGrid);
  }
  buffers.DrawEstimate(window, this->Quad.get(), clear, settings.RayCast);
  for (GLuint b = 0; b < (settings.RayCast ? 3u : 2u); ++b)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, 0);
  }
  if (settings.RayCast)
  {
    GLuint over = 0; // 4 bytes back: the only read of this pass
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->OverBudget);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(over), &over);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    overBudget = over != 0;
  }
  else
  {
    window->GetState()->vtkglActiveTexture(GL_TEXTURE0 + pyramidUnit);
    glBindTexture(GL_TEXTURE_3D, 0);
    units->Free(pyramidUnit);
  }
  buffers.UnbindGBufferTextures();
  return true;
}

void EstimatePass::Release(vtkOpenGLRenderWindow* window)
{
  if (window)
  {
    if (this->OverBudget)
    {
      glDeleteBuffers(1, &this->OverBudget);
    }
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources(window);
    }
  }
  this->OverBudget = 0;
  this->Quad.reset();
  this->Mode = -1;
}

}
