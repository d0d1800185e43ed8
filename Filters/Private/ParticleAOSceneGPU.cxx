// The AO mapper's GPU structures in the current (render) context: hash grid, density pyramid,
// and the pyramid copied into one mipmapped 3D texture (see ParticleAOSceneGPU.h).
#include "ParticleAOSceneGPU.h"

#include "ParticleAOGLUtilities.h"
#include "ParticleAOHashGridKernels.h"
#include "ParticleAOHeadlessGL.h"
#include "ParticleAOParticles.h"
#include "ParticleAOSoftwareGL.h"
#include "ParticleAOTimer.h"
#include "ParticleAOVoxelizerKernels.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace particleao
{

struct SceneGPU::Internals
{
  HashGridGPU Grid;
  HashGridLayout Layout;
  VoxelizerGPU Voxelizer;
  GLuint Texture = 0;
  GLuint DirTexture = 0; // the directional opacity pyramid (GL_RGB16F, same levels), or 0
  std::size_t TextureBytes = 0;
  double VoxelOrigin[3] = { 0, 0, 0 };
  double VoxelSize = 1.0;
  int Padded[3] = { 1, 1, 1 };
  int Levels = 0;
  std::size_t Count = 0;
  double MaxRadius = 0.0;
  double GridMs = 0, VoxelizeMs = 0, PyramidMs = 0;
  std::string Renderer;
  bool CPUDensity = false; // the last pyramid was voxelized on the CPU
  double UnionFraction = -1.0;

  void ReleaseTexture()
  {
    if (this->Texture)
    {
      glDeleteTextures(1, &this->Texture);
      this->Texture = 0;
      this->TextureBytes = 0;
    }
    if (this->DirTexture)
    {
      glDeleteTextures(1, &this->DirTexture);
      this->DirTexture = 0;
    }
    this->Levels = 0;
  }
};

SceneGPU::SceneGPU()
  : Impl(new Internals)
{
}

SceneGPU::~SceneGPU() = default;

namespace
{
bool HasExtension(const char* name)
{
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i)
  {
    const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
    if (e && std::strcmp(e, name) == 0)
    {
      return true;
    }
  }
  return false;
}

int RoundUp(int value, int multiple)
{
  return ((value + multiple - 1) / multiple) * multiple;
}

// An empty mipmapped 3D texture for the pyramid: trilinear within and between levels, 0 (empty
// space) outside.
GLuint MakePyramidTexture(GLenum internalFormat, int levels, const int padded[3])
{
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_3D, texture);
  glTexStorage3D(GL_TEXTURE_3D, levels, internalFormat, padded[0], padded[1], padded[2]);
  CheckGL("allocating the density pyramid texture (beyond GL_MAX_3D_TEXTURE_SIZE or memory?)");
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, levels - 1);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  const float border[4] = { 0, 0, 0, 0 };
  glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
  for (GLenum wrap : { GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R })
  {
    glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_BORDER);
  }
  return texture;
}

// Mip level `level` of `texture`: zeros (the padding), then the pyramid level's `dims` voxels
// (`format`: GL_RED or GL_RGB floats) from storage buffer `buffer` on the GPU, or else from `data`.
void FillLevel(GLuint texture, int level, GLenum format, const int dims[3], GLuint buffer,
  const float* data)
{
  const float zero[3] = { 0, 0, 0 };
  glBindTexture(GL_TEXTURE_3D, texture);
  glClearTexImage(texture, level, format, GL_FLOAT, zero);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
  glTexSubImage3D(
    GL_TEXTURE_3D, level, 0, 0, 0, dims[0], dims[1], dims[2], format, GL_FLOAT, data);
}

// The clamped density's volume over voxels [first, last) of `level0` (x fastest, edge h).
double CoveredVolume(const std::vector<float>& level0, std::size_t first, std::size_t last, double h)
{
  double covered = 0.0;
  for (std::size_t v = first; v < last; ++v)
  {
    covered += std::min(1.0f, std::max(0.0f, level0[v]));
  }
  return covered * h * h * h;
}

// The sum of the spheres' volumes.
double SpheresVolume(const ParticleSet& particles)
{
  double spheres = 0.0;
  for (std::size_t i = 0; i < particles.Count; ++i)
  {
    const double r = particles.XYZR[4 * i + 3];
    spheres += r * r * r;
  }
  return spheres * 4.0 / 3.0 * 3.14159265358979323846;
}

// The spheres' union volume (the clamped level-0 density summed) over the sum of their volumes
// (1 without spheres).
double UnionFractionOf(const std::vector<float>& level0, double spacing, const ParticleSet& particles)
{
  const double spheres = SpheresVolume(particles);
  return spheres > 0.0 ? CoveredVolume(level0, 0, level0.size(), spacing) / spheres : 1.0;
}

// Where the density is voxelized: PARTICLEAO_SCENE_VOXELIZER=cpu|gpu, else the CPU under a GL
// that runs on the CPU itself (Mesa's llvmpipe, softpipe, swrast; SwiftShader), where the CPU
// kernels (every core, exact coverage by octant volumes) are several times faster than the same
// work as compute shaders; else the GPU.
bool VoxelizeOnCPU(const std::string& renderer)
{
  if (const char* choice = std::getenv("PARTICLEAO_SCENE_VOXELIZER"))
  {
    if (std::strcmp(choice, "cpu") == 0 || std::strcmp(choice, "gpu") == 0)
    {
      return std::strcmp(choice, "cpu") == 0;
    }
  }
  return IsSoftwareGL(renderer);
}
}

void SceneGPU::Build(vtkPointSet* input, const char* radiusArray, double radius, int resolution,
  int levels, bool pyramid, const double* gridBounds, PyramidKind kind)
{
  Internals& impl = *this->Impl;
  // VTK's render context: GLX under glvnd shares EGL's dispatch, so the loader as for EGL.
  EnsureGLLoaded(HeadlessKind::EGLSurfaceless);
  if (!glGetString || !glDispatchCompute)
  {
    throw std::runtime_error("no OpenGL 4.3 entry points in the render context");
  }
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 43)
  {
    throw std::runtime_error("the render window's OpenGL is " + std::to_string(major) + "." +
      std::to_string(minor) + "; ambient occlusion needs 4.3 (compute shaders)");
  }
  impl.Renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  GLint64 maxBlock = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
  // What VTK's state had bound where these kernels bind (restored below).
  GLint oldProgram = 0, oldTexture = 0, oldUnpack = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &oldProgram);
  glGetIntegerv(GL_TEXTURE_BINDING_3D, &oldTexture);
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &oldUnpack);

  ParticleSet particles;
  std::string error;
  if (!ExtractParticles(input, radiusArray, radius, nullptr, particles, error))
  {
    throw std::runtime_error(error);
  }
  HashGridSettings settings;
  std::string warning; // a capped cell count only coarsens the ray caster's cells
  impl.Layout = ComputeHashGridLayout(
    particles.Bounds, particles.MaxRadius, particles.Count, settings, warning);
  impl.Count = particles.Count;
  impl.MaxRadius = particles.MaxRadius;
  HashGridTimes times;
  impl.Grid.Build(particles.XYZR.data(), particles.Count, impl.Layout, maxBlock, times);
  impl.GridMs = times.Total();
  impl.VoxelizeMs = impl.PyramidMs = 0.0;
  impl.UnionFraction = -1.0;
  bool directional = kind == PyramidKind::Directional;
  if (!pyramid)
  {
    impl.ReleaseTexture();
  }
  else
  {
    const VoxelGridLayout voxels = ComputeVoxelGrid(gridBounds ? gridBounds : particles.Bounds, resolution);
    const VoxelizeFrame frame = MakeVoxelizeFrame(voxels, impl.Layout, particles.MaxRadius);
    impl.CPUDensity = VoxelizeOnCPU(impl.Renderer);
    // The same limit whichever side voxelizes (the GPU voxelizer holds level 0 in one storage
    // buffer): checked before the CPU fills gigabytes for a texture the context cannot take.
    CheckDensityGridFits(4 * voxels.NumberOfVoxels(), maxBlock, voxels);
    std::vector<std::vector<float>> cpuLevels; // the CPU's pyramid, uploaded below
    std::vector<std::vector<float>> cpuDirectional; // its directional pyramid (when asked for)
    std::vector<std::array<int, 3>> cpuDims;
    if (impl.CPUDensity)
    {
      // The same density as the GPU's exact ScatterSorted (the tests hold both to 1e-5 of the
      // CPU reference), through a CPU hash grid of the same layout.
      double t = NowMs();
      HashGridCPU cpuGrid;
      HashGridTimes cpuTimes;
      cpuGrid.Build(particles.XYZR.data(), particles.Count, impl.Layout, cpuTimes);
      std::vector<float> level0 = GatherOctantCPU(cpuGrid, frame, nullptr, voxels.Spacing);
      impl.VoxelizeMs = NowMs() - t;
      t = NowMs();
      if (kind == PyramidKind::Automatic)
      {
        impl.UnionFraction = UnionFractionOf(level0, voxels.Spacing, particles);
        directional = UsesDirectional(kind, impl.UnionFraction);
      }
      if (directional)
      {
        cpuDirectional = BuildDirectionalPyramidCPU(level0, voxels.Dims, levels);
      }
      cpuLevels = BuildPyramidCPU(std::move(level0), voxels.Dims, levels);
      cpuDims = PyramidDims(voxels.Dims, levels);
      impl.PyramidMs = NowMs() - t;
    }
    else
    {
      VoxelizeSettings vs;
      vs.LoopBudget = LoopBudgetFor(impl.Renderer);
      vs.SimdLanes = SimdLanesFor(impl.Renderer);
      const bool atomicFloat =
        HasExtension("GL_NV_shader_atomic_float") && !std::getenv("PARTICLEAO_NO_ATOMIC_FLOAT");
      impl.Voxelizer.Voxelize(impl.Grid, frame, vs, VoxelizerGPU::Method::ScatterSorted,
        atomicFloat, maxBlock, impl.VoxelizeMs);
      impl.Voxelizer.BuildPyramid(levels, impl.PyramidMs);
      if (kind == PyramidKind::Automatic)
      {
        impl.UnionFraction =
          UnionFractionOf(impl.Voxelizer.ReadLevel(0), voxels.Spacing, particles);
        directional = UsesDirectional(kind, impl.UnionFraction);
      }
      if (directional)
      {
        impl.Voxelizer.BuildDirectionalPyramid(impl.PyramidMs);
      }
    }

    // One mipmapped texture holding every level: copied on the GPU from the voxelizer's
    // buffers, or uploaded from the CPU's levels.
    const double t0 = FinishAndNowMs();
    const auto& dims = impl.CPUDensity ? cpuDims : impl.Voxelizer.LevelDims();
    const int levelCount = static_cast<int>(dims.size());
    const int multiple = 1 << (levelCount - 1);
    int padded[3];
    for (int a = 0; a < 3; ++a)
    {
      padded[a] = RoundUp(voxels.Dims[a], multiple);
      impl.VoxelOrigin[a] = voxels.Origin[a];
    }
    impl.VoxelSize = voxels.Spacing;
    // A texture of the same size (the next frame of a trajectory, say) is filled again, not
    // made again.
    if (!impl.Texture || impl.Levels != levelCount || !std::equal(padded, padded + 3, impl.Padded) ||
      (directional && !impl.DirTexture))
    {
      impl.ReleaseTexture();
      impl.Texture = MakePyramidTexture(GL_R32F, levelCount, padded);
      if (directional)
      {
        impl.DirTexture = MakePyramidTexture(GL_RGB16F, levelCount, padded);
      }
    }
    else if (!directional && impl.DirTexture)
    {
      glDeleteTextures(1, &impl.DirTexture);
      impl.DirTexture = 0;
    }
    impl.Levels = levelCount;
    std::copy(padded, padded + 3, impl.Padded);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glMemoryBarrier(GL_PIXEL_BUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    impl.TextureBytes = 0;
    for (int l = 0; l < impl.Levels; ++l)
    {
      const int p[3] = { std::max(1, impl.Padded[0] >> l), std::max(1, impl.Padded[1] >> l),
        std::max(1, impl.Padded[2] >> l) };
      const std::size_t texels = std::size_t(p[0]) * p[1] * p[2];
      impl.TextureBytes += 4 * texels;
      FillLevel(impl.Texture, l, GL_RED, dims[l].data(),
        impl.CPUDensity ? 0 : impl.Voxelizer.LevelBuffer(l),
        impl.CPUDensity ? cpuLevels[l].data() : nullptr);
      if (directional)
      {
        impl.TextureBytes += 6 * texels;
        FillLevel(impl.DirTexture, l, GL_RGB, dims[l].data(),
          impl.CPUDensity ? 0 : impl.Voxelizer.DirectionalLevelBuffer(l),
          impl.CPUDensity ? cpuDirectional[l].data() : nullptr);
      }
    }
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    // The storage buffers are no longer needed: the texture holds every level.
    impl.Voxelizer.Release();
    CheckGL("copying the density pyramid into its texture");
    impl.PyramidMs += FinishAndNowMs() - t0;
  }
  glBindTexture(GL_TEXTURE_3D, static_cast<GLuint>(oldTexture));
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(oldUnpack));
  glUseProgram(static_cast<GLuint>(oldProgram));
}

void SceneGPU::Release()
{
  this->Impl->ReleaseTexture();
  this->Impl->Voxelizer.Release();
  this->Impl->Grid.Release();
  this->Impl->Count = 0;
}

const double* SceneGPU::GridOrigin() const
{
  return this->Impl->Layout.Origin;
}
double SceneGPU::CellSize() const
{
  return this->Impl->Layout.CellSize;
}
const int* SceneGPU::CellDims() const
{
  return this->Impl->Layout.Dims;
}
unsigned int SceneGPU::CellStartsBuffer() const
{
  return this->Impl->Grid.CellStartsBuffer();
}
unsigned int SceneGPU::SortedParticlesBuffer() const
{
  return this->Impl->Grid.SortedParticlesBuffer();
}
std::size_t SceneGPU::NumberOfParticles() const
{
  return this->Impl->Count;
}
double SceneGPU::MaxRadius() const
{
  return this->Impl->MaxRadius;
}
unsigned int SceneGPU::PyramidTexture() const
{
  return this->Impl->Texture;
}
unsigned int SceneGPU::DirectionalTexture() const
{
  return this->Impl->DirTexture;
}
double SceneGPU::UnionFraction() const
{
  return this->Impl->UnionFraction;
}
bool SceneGPU::UnionVolumes(vtkPointSet* own, vtkPointSet* counted, const char* radiusArray,
  double radius, const double gridBounds[6], int resolution, const int zRange[2], double& covered,
  double& spheres, std::string& error)
{
  covered = spheres = 0.0;
  ParticleSet mine, near;
  if (!ExtractParticles(own, radiusArray, radius, nullptr, mine, error) ||
    !ExtractParticles(counted, radiusArray, radius, nullptr, near, error))
  {
    return false;
  }
  spheres = SpheresVolume(mine);
  const VoxelGridLayout voxels = ComputeVoxelGrid(gridBounds, resolution);
  if (near.Count == 0 || zRange[0] >= zRange[1])
  {
    return true;
  }
  // Build's CPU path: the hash grid, the exact octant gather on the same voxels.
  HashGridSettings settings;
  std::string warning;
  const HashGridLayout layout =
    ComputeHashGridLayout(near.Bounds, near.MaxRadius, near.Count, settings, warning);
  const VoxelizeFrame frame = MakeVoxelizeFrame(voxels, layout, near.MaxRadius);
  HashGridCPU grid;
  HashGridTimes times;
  grid.Build(near.XYZR.data(), near.Count, layout, times);
  const std::vector<float> density = GatherOctantCPU(grid, frame, nullptr, voxels.Spacing);
  const std::size_t slice = std::size_t(voxels.Dims[0]) * voxels.Dims[1];
  const std::size_t z0 = static_cast<std::size_t>(std::max(0, zRange[0]));
  const std::size_t z1 = static_cast<std::size_t>(std::min(voxels.Dims[2], zRange[1]));
  covered = CoveredVolume(density, z0 * slice, z1 * slice, voxels.Spacing);
  return true;
}

bool SceneGPU::UsesDirectional(PyramidKind kind, double unionFraction)
{
  return kind == PyramidKind::Directional ||
    (kind == PyramidKind::Automatic && unionFraction >= DirectionalUnionFraction);
}
const double* SceneGPU::VoxelOrigin() const
{
  return this->Impl->VoxelOrigin;
}
double SceneGPU::VoxelSize() const
{
  return this->Impl->VoxelSize;
}
const int* SceneGPU::PaddedDims() const
{
  return this->Impl->Padded;
}
int SceneGPU::NumberOfLevels() const
{
  return this->Impl->Levels;
}
double SceneGPU::GridMs() const
{
  return this->Impl->GridMs;
}
double SceneGPU::VoxelizeMs() const
{
  return this->Impl->VoxelizeMs;
}
double SceneGPU::PyramidMs() const
{
  return this->Impl->PyramidMs;
}
std::size_t SceneGPU::GPUBytes() const
{
  return this->Impl->Grid.GPUBytes() + this->Impl->TextureBytes;
}
const std::string& SceneGPU::Renderer() const
{
  return this->Impl->Renderer;
}
bool SceneGPU::DensityOnCPU() const
{
  return this->Impl->CPUDensity;
}
unsigned int SceneGPU::LoopBudget() const
{
  return LoopBudgetFor(this->Impl->Renderer) / std::max(1u, SimdLanesFor(this->Impl->Renderer));
}

}
