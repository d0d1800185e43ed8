#include "ParticleAORayCastEstimator.h"

#include "ParticleAOSceneGPU.h"

// The shader, embedded from glsl/<name>.glsl.
#include "ParticleAORayCastEstimatorFS.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"

#include "vtk_glew.h"

namespace particleao
{

RayCastEstimator::RayCastEstimator()
  : AOEstimator("RayCast", true)
{
}

std::string RayCastEstimator::FragmentSource() const
{
  return ParticleAORayCastEstimatorFS;
}

void RayCastEstimator::SceneFrame(const SceneGPU& scene, const double*& origin, double& scale) const
{
  origin = scene.GridOrigin();
  scale = 1.0;
}

void RayCastEstimator::Bind(
  vtkOpenGLRenderWindow* window, vtkShaderProgram* program, const SceneGPU& scene)
{
  (void)window;
  (void)scene;
  program->SetUniformi("uRays", this->Settings.Rays);
  glUniform1ui(program->FindUniform("uFrame"), this->Settings.Frame);
  const GLuint zero = 0;
  if (!this->OverBudgetBuffer)
  {
    glGenBuffers(1, &this->OverBudgetBuffer);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->OverBudgetBuffer);
  glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(zero), &zero, GL_DYNAMIC_READ);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, this->OverBudgetBuffer);
  this->LastOverBudget = false;
}

void RayCastEstimator::Unbind(vtkOpenGLRenderWindow* window)
{
  (void)window;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, 0);
  GLuint over = 0; // 4 bytes back: the only read of this pass
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->OverBudgetBuffer);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(over), &over);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  this->LastOverBudget = over != 0;
}

void RayCastEstimator::Release(vtkOpenGLRenderWindow* window)
{
  if (window && this->OverBudgetBuffer)
  {
    glDeleteBuffers(1, &this->OverBudgetBuffer);
  }
  this->OverBudgetBuffer = 0;
  this->LastOverBudget = false;
}

}
