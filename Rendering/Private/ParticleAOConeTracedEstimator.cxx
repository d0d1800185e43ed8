#include "ParticleAOConeTracedEstimator.h"

#include "ParticleAONearFieldCover.h"
#include "ParticleAOSceneGPU.h"

// The shaders, embedded from glsl/<name>.glsl.
#include "ParticleAOConeTracedEstimatorFS.h"
#include "ParticleAOConeTracedEstimatorNearField.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureUnitManager.h"

#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

namespace particleao
{

ConeTracedEstimator::ConeTracedEstimator()
  : AOEstimator("ConeTraced", false)
{
}

void ConeTracedEstimator::SetSettings(const ConeTracedSettings& settings)
{
  this->Settings = settings;
  this->NearRays =
    settings.NearLength <= 0.0 ? 0 : std::min(32, std::max(0, settings.NearRays));
  if (this->NearRays > 0)
  {
    AddNearRays(this->Settings.Cones, this->NearRays);
  }
}

std::string ConeTracedEstimator::FragmentSource() const
{
  return "#define PARTICLEAO_NEAR_RAYS " + std::to_string(this->NearRays) + "\n" +
    "#define PARTICLEAO_NEAR_DIRECTION_BINS " + std::to_string(NearCoverTable::DirectionBins) +
    "\n#define PARTICLEAO_NEAR_SIZE_BINS " + std::to_string(NearCoverTable::SizeBins) + "\n" +
    "#define PARTICLEAO_DIRECTIONAL " + (this->Settings.Directional ? "1\n" : "0\n") +
    (this->NearRays > 0 ? ParticleAOConeTracedEstimatorNearField : "") +
    ParticleAOConeTracedEstimatorFS;
}

double ConeTracedEstimator::NearTanHalfWidth(int rays)
{
  // Thick rays half as wide as a ray's share of the hemisphere (a cone of solid angle
  // 2 pi / rays). Measured on the suite: with the linear ramp of old against 0 (binary rays),
  // 0.35, 0.7 and 1; with the discs' overlap (ParticleAONearFieldCover.h) against the whole
  // share, which blurs the small radius (il2 / drum worst RMSE 0.019 / 0.022 -> 0.028 / 0.037).
  return 0.5 * std::tan(std::acos(1.0 - 1.0 / rays));
}

void ConeTracedEstimator::UploadNearCover()
{
  unsigned int& texture = this->NearCoverTextures[this->NearRays];
  if (texture)
  {
    glBindTexture(GL_TEXTURE_3D, texture);
    return;
  }
  const NearCoverTable table =
    MakeNearCoverTable(this->Settings.Cones.NearDirections, NearTanHalfWidth(this->NearRays));
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_3D, texture);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const int d = NearCoverTable::DirectionBins;
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32UI, d, d, NearCoverTable::SizeBins, 0, GL_RGBA_INTEGER,
    GL_UNSIGNED_INT, table.Planes.data());
}

void ConeTracedEstimator::SceneFrame(
  const SceneGPU& scene, const double*& origin, double& scale) const
{
  origin = scene.VoxelOrigin();
  scale = 1.0 / scene.VoxelSize();
}

void ConeTracedEstimator::Bind(
  vtkOpenGLRenderWindow* window, vtkShaderProgram* program, const SceneGPU& scene)
{
  const ConeTracedSettings& s = this->Settings;
  this->PyramidUnit = window->GetTextureUnitManager()->Allocate();
  window->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->PyramidUnit);
  // The scene holds the directional pyramid whenever the settings ask for it (the mapper builds
  // the scene with them); without one the far field would read empty space.
  glBindTexture(GL_TEXTURE_3D, s.Directional ? scene.DirectionalTexture() : scene.PyramidTexture());
  program->SetUniformi("uPyramid", this->PyramidUnit);
  const int* d = scene.PaddedDims();
  const float inv[3] = { 1.0f / d[0], 1.0f / d[1], 1.0f / d[2] };
  program->SetUniform3f("uInvPaddedDims", inv);
  const int n = static_cast<int>(s.Cones.Weights.size());
  program->SetUniformi("uCones", n);
  program->SetUniform3fv("uConeDirs", n, s.Cones.Directions.data());
  program->SetUniform1fv("uConeWeights", n, s.Cones.Weights.data());
  program->SetUniformf("uTanHalfAperture", static_cast<float>(s.TanHalfAperture));
  program->SetUniformf("uMaxLod", static_cast<float>(scene.NumberOfLevels() - 1));
  const double h = scene.VoxelSize();
  program->SetUniformf("uStartOffset", 1.0f); // voxels
  program->SetUniformf("uStepFactor", 0.5f);  // measured: 1.0 is not better overall
  program->SetUniformf("uLodBias", static_cast<float>(s.LevelBias));
  const int nearRays = this->NearRays;
  if (nearRays > 0)
  {
    this->NearCoverUnit = window->GetTextureUnitManager()->Allocate();
    window->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->NearCoverUnit);
    this->UploadNearCover();
    program->SetUniformi("uNearCover", this->NearCoverUnit);
    program->SetUniform1iv("uConeRays", n, s.Cones.ConeRays.data());
    program->SetUniformf("uNearLength", static_cast<float>(s.NearLength));
  }
  program->SetUniformf(
    "uFarStart", static_cast<float>(nearRays > 0 ? s.NearLength / h : 0.0)); // voxels
  program->SetUniformf("uVoxelSize", static_cast<float>(h));
  const double* vo = scene.VoxelOrigin();
  const double* go = scene.GridOrigin();
  const float toGrid[3] = { static_cast<float>(vo[0] - go[0]), static_cast<float>(vo[1] - go[1]),
    static_cast<float>(vo[2] - go[2]) };
  program->SetUniform3f("uVoxelToGrid", toGrid);
}

void ConeTracedEstimator::Unbind(vtkOpenGLRenderWindow* window)
{
  for (int* unit : { &this->PyramidUnit, &this->NearCoverUnit })
  {
    if (*unit >= 0)
    {
      window->GetState()->vtkglActiveTexture(GL_TEXTURE0 + *unit);
      glBindTexture(GL_TEXTURE_3D, 0);
      window->GetTextureUnitManager()->Free(*unit);
      *unit = -1;
    }
  }
}

void ConeTracedEstimator::Release(vtkOpenGLRenderWindow* window)
{
  for (auto& entry : this->NearCoverTextures)
  {
    if (window && entry.second)
    {
      glDeleteTextures(1, &entry.second);
    }
  }
  this->NearCoverTextures.clear();
}

}
