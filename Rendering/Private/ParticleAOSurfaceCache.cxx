#include "ParticleAOSurfaceCache.h"

#include "ParticleAOParticles.h"
#include "ParticleAOViewMatrix.h"

#include "vtkPolyData.h"

#include "vtk_glew.h"

#include <algorithm>
#include <vector>

namespace particleao
{

namespace
{
// A storage buffer of `bytes` (made or grown; its contents undefined).
void Allocate(unsigned int& buffer, std::size_t& have, std::size_t bytes)
{
  if (!buffer)
  {
    glGenBuffers(1, &buffer);
  }
  if (bytes != have)
  {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, bytes, nullptr, GL_DYNAMIC_COPY);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    have = bytes;
  }
}
}

std::size_t SurfaceCache::TileTexels(int edge)
{
  const std::size_t fine = static_cast<std::size_t>(edge) + 2;
  const std::size_t coarse = static_cast<std::size_t>(CoarseEdge(edge)) + 2;
  return fine * fine + coarse * coarse;
}

bool SurfaceCache::Fits(std::size_t spheres, int edge)
{
  // The G-buffer carries id + 1 in a float: exact below 2^24.
  return edge >= 1 && spheres > 0 && spheres < (std::size_t(1) << 24) &&
    spheres <= MaxTexels / TileTexels(edge);
}

bool SurfaceCache::Prepare(const std::string& key, vtkPolyData* input, const char* radii,
  double radius, const double origin[3], double scale, int edge)
{
  const std::size_t count = input ? static_cast<std::size_t>(input->GetNumberOfPoints()) : 0;
  if (!Fits(count, edge))
  {
    this->Key.clear();
    return false;
  }
  if (key == this->Key && edge == this->TileEdge)
  {
    return true;
  }
  ParticleSet particles;
  std::string error;
  if (!ExtractParticles(input, radii, radius, origin, particles, error))
  {
    // The scene build reports the input's error; nothing is cached.
    this->Key.clear();
    return false;
  }
  std::vector<float> spheres(particles.XYZR.size());
  std::transform(particles.XYZR.begin(), particles.XYZR.end(), spheres.begin(),
    [scale](float v) { return static_cast<float>(v * scale); });
  Allocate(this->Spheres, this->SphereBytes, sizeof(float) * spheres.size());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Spheres);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, this->SphereBytes, spheres.data());
  Allocate(this->Texels, this->TexelBytes, sizeof(GLuint) * count * TileTexels(edge));
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Texels);
  const GLuint unknown = 0xffffffffu; // glsl/ParticleAOSurfaceCacheMap.glsl's PARTICLEAO_CACHE_UNKNOWN
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &unknown);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  this->Key = key;
  this->TileEdge = edge;
  this->LastPending = false;
  return true;
}

bool SurfaceCache::SkipFirstView(const std::string& key, const double modelView[16], bool interactive)
{
  if (key != this->EstimatedKey)
  {
    this->EstimatedKey = key;
    std::copy(modelView, modelView + 16, this->FirstView);
    this->SkippingKey = true;
  }
  this->SkippingKey = this->SkippingKey && !interactive &&
    SameViewMatrix(modelView, this->FirstView); // as the mapper compares views
  return this->SkippingKey;
}

void SurfaceCache::ReserveList(std::size_t pixels, std::size_t fineBudget)
{
  // Each texel is listed at most once a frame, and each pixel lists at most 4 of each map.
  const std::size_t spheres = this->TexelBytes / sizeof(GLuint) / TileTexels(this->TileEdge);
  const std::size_t side = static_cast<std::size_t>(this->TileEdge) + 2;
  const std::size_t coarseSide = static_cast<std::size_t>(CoarseEdge(this->TileEdge)) + 2;
  const std::size_t fine = std::min({ fineBudget, 4 * pixels, spheres * side * side });
  const std::size_t coarse = std::min(4 * pixels, spheres * coarseSide * coarseSide);
  this->FineEntries = static_cast<unsigned int>(fine);
  Allocate(this->List, this->ListBytes, sizeof(GLuint) * (2 + fine + coarse));
}

void SurfaceCache::Bind()
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->List);
  const GLuint zero[2] = { 0, 0 };
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), zero);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, this->Texels);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, this->Spheres);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, this->List);
}

void SurfaceCache::Unbind()
{
  for (GLuint b = 4; b <= 6; ++b)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, 0);
  }
}

void SurfaceCache::ListCounts(unsigned int& fine, unsigned int& coarse)
{
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  GLuint counts[2] = { 0, 0 };
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->List);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(counts), counts);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  fine = counts[0];
  coarse = counts[1];
}

void SurfaceCache::Release(bool current)
{
  for (unsigned int* buffer : { &this->Texels, &this->Spheres, &this->List })
  {
    if (current && *buffer)
    {
      glDeleteBuffers(1, buffer);
    }
    *buffer = 0;
  }
  this->TexelBytes = this->SphereBytes = this->ListBytes = 0;
  this->FineEntries = 0;
  this->Key.clear();
  this->TileEdge = 0;
}

}
