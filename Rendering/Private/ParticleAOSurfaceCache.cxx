#include "ParticleAOSurfaceCache.h"

#include "ParticleAOParticles.h"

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

bool SurfaceCache::Fits(std::size_t spheres, int edge)
{
  const std::size_t side = static_cast<std::size_t>(edge) + 2;
  // The G-buffer carries id + 1 in a float: exact below 2^24.
  return edge >= 1 && spheres > 0 && spheres < (std::size_t(1) << 24) &&
    spheres <= MaxTexels / (side * side);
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
  const std::size_t side = static_cast<std::size_t>(edge) + 2;
  Allocate(this->Texels, this->TexelBytes, sizeof(GLuint) * count * side * side);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Texels);
  const GLuint unknown = 0xffffffffu; // glsl/ParticleAOSurfaceCacheMap.glsl's PARTICLEAO_CACHE_UNKNOWN
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &unknown);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  this->Key = key;
  this->TileEdge = edge;
  return true;
}

void SurfaceCache::ReserveList(std::size_t pixels)
{
  const std::size_t texels = this->TexelBytes / sizeof(GLuint);
  const std::size_t entries = std::min(texels, 4 * pixels);
  Allocate(this->List, this->ListBytes, sizeof(GLuint) * (1 + entries));
}

void SurfaceCache::Bind()
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->List);
  const GLuint zero = 0;
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), &zero);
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

unsigned int SurfaceCache::ListCount()
{
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  GLuint count = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->List);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(count), &count);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return count;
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
  this->Key.clear();
  this->TileEdge = 0;
}

}
