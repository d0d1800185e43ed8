/**
 * @file ParticleAOSceneGPU.h
 * @brief The GPU structures the AO mapper reads, built in the GL context current on the calling
 * thread (a VTK render window's): the hash grid and the density pyramid as one mipmapped 3D
 * texture.
 *
 * This is the voxelizer's pipeline (ParticleAOHashGridKernels.h, ParticleAOVoxelizerKernels.h)
 * run in the render context, so nothing returns to the CPU:
 *  1. particles (validated, relative to their bounds' minimum, ParticleAOParticles.h) → hash grid;
 *  2. level 0 density by ScatterSorted (the fastest GPU method on every llvmpipe measurement;
 *     RESULTS.md), clamped; the mip pyramid (only `levels` levels: those the cones can reach).
 *     Under a GL that runs on the CPU (llvmpipe...), the CPU's exact gather on every core and
 *     its pyramid instead (faster there), uploaded; PARTICLEAO_SCENE_VOXELIZER=cpu|gpu chooses;
 *     Optionally the directional opacity pyramid of the same levels, on the same side;
 *  3. each level copied on the GPU (pixel-unpack from its storage buffer) into mip level L of one
 *     GL_R32F 3D texture. The texture's level 0 is the grid padded with zero voxels to a multiple
 *     of 2^(levels-1) per axis, so that GL's mip dimensions (floor(D / 2^L)) hold the pyramid's
 *     (ceil(d / 2^L)) and the padding is the "child outside counts 0" of DESIGN.md: hardware
 *     trilinear filtering within a level and linear filtering between levels read exactly the
 *     pyramid. Outside the texture the border colour is 0 (empty space).
 * A header of ParticleAO::Filters for ParticleAO::Rendering (installed): the mapper's contract with
 * the scene. The kernel headers named above are private to Filters (Filters/Private/).
 */
#ifndef ParticleAOSceneGPU_h
#define ParticleAOSceneGPU_h

#include "particleaoFiltersModule.h" // For export macro

#include <memory>
#include <string>

class vtkPointSet;

namespace particleao
{

/// Which pyramids SceneGPU::Build makes: the mean density's always; the directional opacity's
/// too for Directional, and for Automatic when the spheres hardly overlap (a packing:
/// UsesDirectional below).
enum class PyramidKind
{
  Mean,
  Directional,
  Automatic
};

class PARTICLEAOFILTERS_EXPORT SceneGPU
{
public:
  SceneGPU();
  ~SceneGPU();
  SceneGPU(const SceneGPU&) = delete;
  SceneGPU& operator=(const SceneGPU&) = delete;

  /**
   * Build from `input` (radius: point-data array `radiusArray`, else `radius`). `resolution`
   * and `levels` (0 = all) are the voxelizer's; `pyramid` false builds only the hash grid (what
   * ray casting needs). Call with a GL 4.3 context current; throws std::runtime_error with the
   * reason (invalid particles, a grid beyond GL limits, a GL error). `gridBounds` (nullptr =
   * the box of the input's spheres) is the box the voxel grid is laid over. `kind` says whether
   * the directional opacity pyramid (DirectionalTexture) is built next to the density's.
   */
  void Build(vtkPointSet* input, const char* radiusArray, double radius, int resolution,
    int levels, bool pyramid, const double* gridBounds = nullptr,
    PyramidKind kind = PyramidKind::Mean);
  /// Free every GL object (the context must be current).
  void Release();

  ///@{
  /// The hash grid: origin (double, world), cell edge, cells per axis, and its storage buffers
  /// (CellStarts: uint, NumberOfCells + 1; SortedParticles: vec4 relative to the origin).
  const double* GridOrigin() const;
  double CellSize() const;
  const int* CellDims() const;
  unsigned int CellStartsBuffer() const;
  unsigned int SortedParticlesBuffer() const;
  std::size_t NumberOfParticles() const;
  double MaxRadius() const;
  ///@}

  ///@{
  /// The pyramid texture (0 when not built): voxel (0,0,0)'s min corner in world coordinates,
  /// voxel edge h, padded level-0 dimensions D, and the number of levels in it.
  unsigned int PyramidTexture() const;
  /// The directional opacity pyramid (0 unless Build was asked for it): the same levels and
  /// sampling as PyramidTexture, GL_RGB16F, each texel the opacity of a traversal of that voxel
  /// along x, y and z (BuildDirectionalPyramidCPU in ParticleAOVoxelGrid.h; on the GPU
  /// glsl/ParticleAOPyramidDownsampleDirectional.glsl).
  unsigned int DirectionalTexture() const;
  /// The last pyramid's union fraction: the clamped level-0 density's volume (sum of min(1, d)
  /// times h^3: the spheres' union, but for voxels they cover partly, where overlaps still add
  /// up) over the sum of the spheres' volumes; 1 when no two overlap, about 0.4-0.8 for
  /// molecules (atoms overlap their bonded neighbours). Computed for Automatic only (else -1).
  double UnionFraction() const;
  /// Automatic's rule: the directional pyramid for spheres whose union fraction is at least
  /// this (spheres that hardly overlap: a granular or colloidal packing, porous at the scale of
  /// a few spheres, where a crossing's opacity compounds; the mean density for molecules, whose
  /// overlapping atoms make a solid with a surface). Measured: il2, adk, 1tii, rho.pdb,
  /// adk_oplsaa.gro 0.41-0.76; the drum 1.00.
  static constexpr double DirectionalUnionFraction = 0.9;
  static bool UsesDirectional(PyramidKind kind, double unionFraction);
  /**
   * A share of the two volumes whose ratio is the union fraction, on the CPU (no GL needed),
   * on the voxel grid of `gridBounds` at `resolution` (Build's grid for the same arguments;
   * radii as for Build): `covered`, the clamped density of `counted`'s spheres summed over the
   * voxels whose z index lies in [zRange[0], zRange[1]), times h^3, and `spheres`, the sum of
   * `own`'s spheres' volumes. `counted` must hold every sphere that reaches those voxels. Under
   * MPI each rank counts one slab of the grid (with the particles of all ranks that reach it)
   * and its own particles' volumes: the sums over the ranks are the whole scene's volumes, so
   * every rank decides Automatic by the same fraction, as one process would. Returns false (both
   * 0) when the particles are invalid (ExtractParticles' error in `error`).
   */
  static bool UnionVolumes(vtkPointSet* own, vtkPointSet* counted, const char* radiusArray,
    double radius, const double gridBounds[6], int resolution, const int zRange[2],
    double& covered, double& spheres, std::string& error);
  const double* VoxelOrigin() const;
  double VoxelSize() const;
  const int* PaddedDims() const;
  int NumberOfLevels() const;
  ///@}

  ///@{
  /// Wall times of the last Build in ms (each stage ends with glFinish) and GPU bytes held.
  double GridMs() const;
  double VoxelizeMs() const;
  double PyramidMs() const;
  std::size_t GPUBytes() const;
  ///@}
  /// GL_RENDERER of the context of the last Build.
  const std::string& Renderer() const;
  /// Whether the last pyramid was voxelized on the CPU (a GL that runs on the CPU, or
  /// PARTICLEAO_SCENE_VOXELIZER=cpu) and uploaded, rather than voxelized by compute shaders.
  bool DensityOnCPU() const;
  /// The most loop iterations one shader invocation of that renderer should run (0 = no limit):
  /// ParticleAOVoxelizerKernels.h's LoopBudgetFor / SimdLanesFor, for kernels with lanes in
  /// lockstep (llvmpipe stops every loop of an invocation after 65,535 iterations).
  unsigned int LoopBudget() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

}

#endif
