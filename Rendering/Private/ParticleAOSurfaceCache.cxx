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

std::size_t SurfaceCache::TilesIn(std::size_t maxBytes, int edge)
{
  return edge >= 1 ? maxBytes / (sizeof(GLuint) * TileTexels(edge)) : 0;
}

bool SurfaceCache::Fits(std::size_t spheres, int edge, std::size_t maxBytes)
{
  // The G-buffer carries id + 1 in a float: exact below 2^24.
  return edge >= 1 && spheres > 0 && spheres < (std::size_t(1) << 24) && TilesIn(maxBytes, edge) > 0;
}

namespace
{
constexpr GLuint Unknown = 0xffffffffu; // glsl/ParticleAOSurfaceCacheMap.glsl's PARTICLEAO_CACHE_UNKNOWN
constexpr GLuint NoTile = 0xffffffffu;  // and PARTICLEAO_CACHE_NO_TILE

void ClearTexels(unsigned int buffer, std::size_t from, std::size_t bytes)
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
  glClearBufferSubData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, from, bytes, GL_RED_INTEGER,
    GL_UNSIGNED_INT, &Unknown);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}
}

bool SurfaceCache::Prepare(const std::string& key, vtkPolyData* input, const char* radii,
  double radius, const double origin[3], double scale, int edge, std::size_t maxBytes)
{
  const std::size_t count = input ? static_cast<std::size_t>(input->GetNumberOfPoints()) : 0;
  if (!Fits(count, edge, maxBytes))
  {
    this->Key.clear();
    return false;
  }
  if (key == this->Key && edge == this->TileEdge && maxBytes == this->MaxBytes)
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
  Allocate(this->SphereBuffer, this->SphereBytes, sizeof(float) * spheres.size());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->SphereBuffer);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, this->SphereBytes, spheres.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  this->SphereCount = count;
  this->MostTiles = std::min(count, TilesIn(maxBytes, edge));
  // Every sphere's tile where they all fit, else a pool that grows from FirstPoolTiles.
  this->PoolTiles = this->MostTiles < count ? std::min(this->MostTiles, FirstPoolTiles) : count;
  Allocate(this->Texels, this->TexelBytes, sizeof(GLuint) * this->PoolTiles * TileTexels(edge));
  ClearTexels(this->Texels, 0, this->TexelBytes);
  // The slots: the count of tiles given, each sphere's tile, each tile's sphere.
  Allocate(this->Slots, this->SlotBytes, sizeof(GLuint) * (1 + 2 * count));
  this->TileEdge = edge;
  if (this->Pooled())
  {
    this->EmptyPool(0);
  }
  else
  {
    std::vector<GLuint> slots(1 + 2 * count);
    slots[0] = static_cast<GLuint>(count);
    for (std::size_t i = 0; i < count; ++i)
    {
      slots[1 + i] = slots[1 + count + i] = static_cast<GLuint>(i);
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Slots);
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, this->SlotBytes, slots.data());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  }
  this->Key = key;
  this->MaxBytes = maxBytes;
  this->LastPending = false;
  this->LastOverflowed = false;
  return true;
}

void SurfaceCache::EmptyPool(std::size_t used)
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Slots);
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &NoTile);
  const GLuint none = 0;
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(none), &none);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  const std::size_t tileBytes = sizeof(GLuint) * TileTexels(this->TileEdge);
  if (used > 0)
  {
    ClearTexels(this->Texels, 0, std::min(used, this->PoolTiles) * tileBytes);
  }
}

bool SurfaceCache::HoldTiles()
{
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  GLuint given = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Slots);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(given), &given);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  if (given <= this->PoolTiles)
  {
    return true;
  }
  if (given > this->MostTiles)
  {
    this->EmptyPool(given);
    this->LastOverflowed = true;
    return false;
  }
  // Grown by half again what the view needs (a turning camera asks for more), its tiles kept.
  const std::size_t tiles = std::min(this->MostTiles, std::max<std::size_t>(given + given / 2,
    2 * this->PoolTiles));
  const std::size_t bytes = sizeof(GLuint) * tiles * TileTexels(this->TileEdge);
  GLuint grown = 0;
  glGenBuffers(1, &grown);
  glBindBuffer(GL_COPY_WRITE_BUFFER, grown);
  glBufferData(GL_COPY_WRITE_BUFFER, bytes, nullptr, GL_DYNAMIC_COPY);
  glBindBuffer(GL_COPY_READ_BUFFER, this->Texels);
  glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, this->TexelBytes);
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
  ClearTexels(grown, this->TexelBytes, bytes - this->TexelBytes);
  glDeleteBuffers(1, &this->Texels);
  this->Texels = grown;
  this->TexelBytes = bytes;
  this->PoolTiles = tiles;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, this->Texels);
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
  const std::size_t spheres = this->MostTiles;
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
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, this->SphereBuffer);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, this->List);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, this->Slots);
  this->LastOverflowed = false;
}

void SurfaceCache::Unbind()
{
  for (GLuint b = 4; b <= 7; ++b)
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
  for (unsigned int* buffer : { &this->Texels, &this->SphereBuffer, &this->List, &this->Slots })
  {
    if (current && *buffer)
    {
      glDeleteBuffers(1, buffer);
    }
    *buffer = 0;
  }
  this->TexelBytes = this->SphereBytes = this->ListBytes = this->SlotBytes = 0;
  this->FineEntries = 0;
  this->Key.clear();
  this->TileEdge = 0;
  this->MaxBytes = this->SphereCount = this->PoolTiles = this->MostTiles = 0;
}

}
