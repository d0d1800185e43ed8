/**
 * @class   vtkParticleVoxelizer
 * @brief   Voxel density of spheres on the GPU: gather or scatter, exact coverage, mip pyramid.
 *
 * vtkParticleVoxelizer turns particles (points = sphere centres, radii from a point-data array or
 * one constant) into the voxel density d(v) = min(1, Σ_p |sphere(p) ∩ cube(v)| / h³) on a uniform
 * grid, and its mip pyramid (each coarser voxel the mean of its 2×2×2 children). It first bins the
 * particles in a vtkParticleHashGrid, then fills the voxels by one of:
 * - Gather: one GPU invocation per voxel; it reads only the hash-grid cells that its cube grown by
 *   the largest radius reaches. No atomics. The coverages are summed in fixed point (units of
 *   2^-30, saturating; glsl/ParticleAOFixedPoint.glsl), so the density has the same bits whatever the order
 *   of the particles: run to run, on either backend's hash grid, and over MPI ranks
 *   (vtkPParticleVoxelizer).
 * - Scatter: one invocation per particle, in input order, adding to the voxels its sphere touches
 *   with atomic float adds (GL_NV_shader_atomic_float where present, else a compare-and-swap loop).
 * - ScatterSorted: the same over the hash grid's counting-sorted particles (coalesced writes).
 * - Auto: the cheaper of gather and scatter by an estimate of the work each does (see
 *   SetMethodToAuto).
 * The CPU backend is the reference implementation (gather through the CPU hash grid with
 * vtkSMPTools, or a one-thread scatter when Scatter is asked for or Auto estimates it cheaper) and
 * the fallback where no GL 4.3 context exists; both backends compile one coverage formula.
 *
 * Work per GPU invocation is bounded where the GL implementation needs it: Mesa's llvmpipe stops
 * every loop of an invocation after 65,535 iterations in total, silently. There, gather runs in
 * passes over each voxel's candidates and scatter in tiles of each particle's voxel box, so the
 * result is exact whatever the particle sizes (PARTICLEAO_LOOP_BUDGET overrides the budget).
 *
 * Grid: bounds = box of all spheres unless SetBounds() is used; h = longest edge / Resolution;
 * dims = ceil(edge / h). The output image's point (i,j,k) is the centre of voxel (i,j,k) (origin
 * = bounds minimum + h/2, spacing h), so volume mappers and image filters use it directly.
 *
 * Outputs: port 0 = level 0 (vtkImageData, float point scalars "density"); port 1 = every level
 * as a vtkMultiBlockDataSet (block i = level i). Field data on both: per-stage wall times in ms
 * (`time_hash_ms` (includes preparing and uploading particles), `time_scan_ms`, `time_sort_ms`,
 * `time_voxelize_ms`, `time_pyramid_ms`, `time_readback_ms`, `time_total_ms`), `method_used`,
 * `backend_used`, `backend_reason`, `gpu_bytes`.
 *
 * @warning Empty input (no points) gives a 1×1×1 all-zero grid, not an error. Invalid particles
 * (non-finite coordinates or radii, negative radii) are rejected with an error.
 * @warning A level-0 grid larger than the GL context's largest storage buffer
 * (GL_MAX_SHADER_STORAGE_BLOCK_SIZE; 128 MiB on llvmpipe, i.e. about 320³) fails with an error
 * naming the resolution that fits; use it, or the CPU backend.
 *
 * @code{.py}
 * vox = particleao.vtkParticleVoxelizer()
 * vox.SetInputConnection(reader.GetOutputPort()); vox.SetResolution(128)
 * vox.SetMethodToGather(); vox.SetCoverageToExact(); vox.Update()
 * density = vox.GetOutput()            # level 0
 * pyramid = vox.GetOutputDataObject(1) # all levels
 * @endcode
 *
 * @sa vtkParticleHashGrid vtkPointDensityFilter vtkPParticleVoxelizer
 */
#ifndef vtkParticleVoxelizer_h
#define vtkParticleVoxelizer_h

#include "particleaoFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For MakeLevelImage

#include <array>  // For Result
#include <memory> // For the private implementation
#include <string> // For Result
#include <vector> // For Result

class vtkFieldData;
class vtkImageData;
class vtkMultiBlockDataSet;
class vtkParticleGLContext;
class vtkPointSet;
#ifndef __VTK_WRAP__
namespace particleao
{
struct VoxelGridLayout; // ParticleAOVoxelGrid.h
}
#endif

class PARTICLEAOFILTERS_EXPORT vtkParticleVoxelizer : public vtkImageAlgorithm
{
public:
  static vtkParticleVoxelizer* New();
  vtkTypeMacro(vtkParticleVoxelizer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Name of the point-data radius array (first component); same as
   * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name).
   * Default is "radius".
   */
  void SetRadiusArrayName(const char* name);

  ///@{
  /**
   * Radius of every particle when the input has no radius array. Default is 1.0.
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * Voxels along the longest edge of the bounds. Default is 128.
   */
  vtkSetClampMacro(Resolution, int, 1, 4096);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Fixed bounds (xmin, xmax, ymin, ymax, zmin, zmax), e.g. one grid across time steps; spheres
   * outside contribute only their part inside. Unset (the default) = the box of all spheres.
   */
  void SetBounds(const double bounds[6]);
  void SetBounds(double xmin, double xmax, double ymin, double ymax, double zmin, double zmax);
  void UnsetBounds();
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /**
   * Whether the Bounds above are used (SetBounds turns it on, UnsetBounds off). Default is off.
   */
  vtkSetMacro(UseBounds, bool);
  vtkGetMacro(UseBounds, bool);
  vtkBooleanMacro(UseBounds, bool);
  ///@}

  enum Methods
  {
    AUTO = 0,
    GATHER = 1,
    SCATTER = 2,
    SCATTER_SORTED = 3
  };

  ///@{
  /**
   * How voxels are filled on the GPU (see the class description). Auto estimates the work of
   * each: gather visits voxels × (cells per voxel) × (particles per cell), scatter visits
   * Σ_p (voxels the sphere's box touches) with an atomic each; it picks Gather when
   * gather work ≤ AutoGatherFactor × scatter work. On the CPU backend with Exact coverage,
   * Gather (and Auto, always) runs the octant-volume tiles on every core (GatherOctantCPU in
   * ParticleAOVoxelizerKernels.h: exact, deterministic, the fastest CPU path); with Sampled
   * coverage Auto compares the gather's work on all cores with the one-thread scatter's. Field
   * data method_reason says why the method was chosen. Default is AUTO.
   */
  vtkSetClampMacro(Method, int, AUTO, SCATTER_SORTED);
  vtkGetMacro(Method, int);
  void SetMethodToAuto() { this->SetMethod(AUTO); }
  void SetMethodToGather() { this->SetMethod(GATHER); }
  void SetMethodToScatter() { this->SetMethod(SCATTER); }
  void SetMethodToScatterSorted() { this->SetMethod(SCATTER_SORTED); }
  ///@}

  enum Backends
  {
    BACKEND_AUTO = 0,
    BACKEND_GPU = 1,
    BACKEND_CPU = 2
  };

  ///@{
  /**
   * Where to compute: Auto = the GPU where it is known faster: a GL 4.3 context that is not a
   * GL running on the CPU itself (GL_RENDERER llvmpipe, softpipe, swrast, SwiftShader: there
   * the CPU kernels on every core are faster); else the CPU (without any context, with a
   * warning). GPU (error when impossible; on a software GL too), CPU (the reference). Field data
   * backend_reason says why. Default is Auto.
   */
  vtkSetClampMacro(Backend, int, BACKEND_AUTO, BACKEND_CPU);
  vtkGetMacro(Backend, int);
  void SetBackendToAuto() { this->SetBackend(BACKEND_AUTO); }
  void SetBackendToGPU() { this->SetBackend(BACKEND_GPU); }
  void SetBackendToCPU() { this->SetBackend(BACKEND_CPU); }
  ///@}

  enum CoverageMethods
  {
    EXACT = 0,
    SAMPLED = 1
  };

  ///@{
  /**
   * Coverage of a voxel by a sphere: Exact (closed-form intersection volume) or Sampled (fraction
   * of SamplesPerAxis³ regular sub-samples inside the sphere). Default is Exact.
   */
  vtkSetClampMacro(Coverage, int, EXACT, SAMPLED);
  vtkGetMacro(Coverage, int);
  void SetCoverageToExact() { this->SetCoverage(EXACT); }
  void SetCoverageToSampled() { this->SetCoverage(SAMPLED); }
  ///@}

  ///@{
  /**
   * Sub-samples per axis for Sampled coverage. Default is 4.
   */
  vtkSetClampMacro(SamplesPerAxis, int, 1, 16);
  vtkGetMacro(SamplesPerAxis, int);
  ///@}

  ///@{
  /**
   * Number of pyramid levels (level 0 included); 0 = down to 1×1×1. Default is 0.
   */
  vtkSetClampMacro(NumberOfLevels, int, 0, 32);
  vtkGetMacro(NumberOfLevels, int);
  ///@}

  ///@{
  /**
   * Auto's bias: Gather is chosen when its estimated work is at most this times the scatter's.
   * Default is 1.0.
   */
  vtkSetClampMacro(AutoGatherFactor, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AutoGatherFactor, double);
  ///@}

  ///@{
  /**
   * Polydisperse input on the GPU: when Gather is used (or Auto picks it) and a few particles are
   * much larger than the rest (largest radius > 4 x the median), gather the small particles
   * through a hash grid of their own (cells of twice the split radius) and scatter the large
   * ones, at the split radius with the least estimated work (ParticleAORadiusSplit.h). The
   * result is the same density; method_used says "Gather+ScatterLarge" and field data
   * split_radius and large_particles tell where it split. Default is on.
   */
  vtkSetMacro(SplitLargeParticles, bool);
  vtkGetMacro(SplitLargeParticles, bool);
  vtkBooleanMacro(SplitLargeParticles, bool);
  ///@}

  ///@{
  /**
   * The GL context of the GPU backend. Default is vtkParticleGLContext::GetGlobal().
   */
  void SetContext(vtkParticleGLContext* context);
  vtkParticleGLContext* GetContext();
  ///@}

  /**
   * W(x, y, z) = |ball(0, r) ∩ {X < x, Y < y, Z < z}|, the octant volume behind the CPU backend's
   * Exact coverage (ParticleAOOctantVolume.h); exposed for tests.
   */
  static double OctantVolume(double x, double y, double z, double r);

  /**
   * Release the GPU buffers of the last run.
   */
  void ReleaseResources();

protected:
  vtkParticleVoxelizer();
  ~vtkParticleVoxelizer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

#ifndef __VTK_WRAP__
  /// What one voxelization made, for RequestData here and in vtkPParticleVoxelizer.
  struct Result
  {
    double Grid[7] = { 0, 0, 0, 1, 1, 1, 1 }; ///< origin o (3), h, dims (3) of the whole grid
    std::vector<std::vector<float>> Values;   ///< each level of the box, x fastest
    std::vector<std::array<int, 3>> Dims;     ///< their dimensions
    std::string Method, Atomics;
    std::string MethodReason; ///< why this method (and kernel), for field data method_reason
    std::string BackendReason; ///< why this backend, for field data backend_reason
    std::string CPUPositions; ///< the CPU Exact kernel's positions: "float" or "double"
    double CPUThreads = 0, MergedDuplicates = 0, SaturatedSkips = 0; ///< the CPU Exact kernel's
    bool GPU = false;
    bool Split = false;
    double SplitRadius = 0, LargeParticles = 0, GatherPasses = 0, GPUBytes = 0;
    double VoxelizeMs = 0, PyramidMs = 0, ReadbackMs = 0;
  };
  /// The whole set of particles when the input is a part of it (an MPI rank's share).
  struct WholeSet
  {
    double SphereBounds[6];
    double MaxRadius;
    vtkIdType Count;
  };
  /**
   * RequestData's steps: the hash grid of `input`, then the density of the voxels `box`
   * (inclusive extent into the grid; nullptr = all of it) of the grid laid over `gridBounds`
   * (nullptr = the box of the input's spheres) and `levels` pyramid levels of that box. With
   * `whole`, the hash grid is laid out and Auto decides as for the whole set, and the
   * polydisperse split is off (it would decide on a part). Returns false after an error.
   */
  bool VoxelizeBox(vtkPointSet* input, const double gridBounds[6], const int box[6], int levels,
    const WholeSet* whole, Result& result);
  /// The image information of the voxel grid `grid` (whole extent, origin at the first voxel's
  /// centre, spacing, one float scalar), for this filter's and vtkPParticleVoxelizer's output.
  static void SetGridInformation(vtkInformation* info, const particleao::VoxelGridLayout& grid);
  /// The field data of the class description for `result`, on `output`.
  void AddFieldData(vtkDataObject* output, const Result& result, double totalMs);
  /// Level `level` of the grid `grid` (as Result::Grid) as an image holding the voxels `extent`
  /// (inclusive; the point (i,j,k) at the centre of the level's voxel), values x fastest.
  static vtkSmartPointer<vtkImageData> MakeLevelImage(
    const double grid[7], int level, const int extent[6], const std::vector<float>& values);
  /// Block `level` of the pyramid output `levels`, named as the class description says; level
  /// 0 is also the `output` of port 0.
  static void SetLevel(vtkMultiBlockDataSet* levels, vtkImageData* output, unsigned int level,
    vtkImageData* image);
  /// A one-value double array `name` in `fd`.
  static void AddFieldValue(vtkFieldData* fd, const char* name, double value);
#endif

  double Radius = 1.0;
  int Resolution = 128;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  bool UseBounds = false;
  int Method = AUTO;
  int Backend = BACKEND_AUTO;
  int Coverage = EXACT;
  int SamplesPerAxis = 4;
  int NumberOfLevels = 0;
  double AutoGatherFactor = 1.0;
  bool SplitLargeParticles = true;

private:
  vtkParticleVoxelizer(const vtkParticleVoxelizer&) = delete;
  void operator=(const vtkParticleVoxelizer&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
