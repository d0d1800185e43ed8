/**
 * @class   vtkParticleHashGrid
 * @brief   A hashed uniform grid of spheres, built on the GPU (or the CPU reference).
 *
 * vtkParticleHashGrid bins the spheres of a vtkPointSet (centres = points, radii from a point-data
 * array or one constant) into a uniform grid of cubic cells, in three data-parallel steps:
 * a spatial hash (each particle's cell and its slot in that cell, from an atomic counter), an
 * exclusive prefix sum over all cells (where each cell's particles begin), and a counting sort
 * (particles and their ids written in cell order). The cost is O(particles + cells) on either
 * backend: no comparison sort. It is to spheres what vtkStaticPointLocator is to points, and is
 * what vtkParticleVoxelizer gathers through.
 *
 * The grid covers the spheres' bounds (centre ± radius). A particle's cell is
 * floor((centre − origin) / CellSize) per axis, evaluated in float32 on coordinates made relative
 * to the origin in double (so offsets such as 1e7 lose no precision), as the linear index
 * x + X·(y + Y·z). The automatic cell size is twice the largest radius (so a sphere overlaps at
 * most two cells per axis); with all radii 0 it is the longest edge / cbrt(particle count).
 *
 * The GPU backend runs OpenGL 4.3 compute shaders in a vtkParticleGLContext (by default the
 * shared headless one). Build() returns when the sorted grid is complete on the GPU; the getters
 * read results back on first request and cache them. Where no GL 4.3 context can be made, Auto
 * falls back to the CPU reference with a warning that says why.
 *
 * @warning A huge, mostly empty bounding box (one particle far away) would need billions of
 * cells: the cell count is capped at MaxNumberOfCells (default 2^24); beyond it the cells are
 * enlarged to fit and a warning says so. Results stay exact, searches get slower.
 * @warning Input with non-finite coordinates, or radii that are negative or not finite, is
 * rejected: Build() reports an error naming the first bad point and returns false.
 *
 * @code{.py}
 * grid = particleao.vtkParticleHashGrid()
 * grid.SetDataSet(atoms); grid.SetRadiusArrayName("radius"); grid.Build()
 * print(grid.GetBackendUsed(), grid.GetNumberOfCells(), grid.GetCellStarts().GetValue(1))
 * @endcode
 *
 * @sa vtkParticleGLContext vtkParticleVoxelizer vtkStaticPointLocator
 */
#ifndef vtkParticleHashGrid_h
#define vtkParticleHashGrid_h

#include "particleaoFiltersModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For ivars

#include <cstdint> // For GetMultiplicities
#include <memory> // For the private implementation
#include <string> // For ivars
#include <vector> // For BuildStatus

class vtkIdTypeArray;
class vtkFloatArray;
class vtkParticleGLContext;
class vtkPointSet;

#ifndef __VTK_WRAP__
namespace particleao
{
class HashGridGPU;
struct HashGridCPU;
struct HashGridLayout;
}
#endif

class PARTICLEAOFILTERS_EXPORT vtkParticleHashGrid : public vtkObject
{
public:
  static vtkParticleHashGrid* New();
  vtkTypeMacro(vtkParticleHashGrid, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The particles: point coordinates are the sphere centres. Default is none.
   */
  void SetDataSet(vtkPointSet* points);
  vtkPointSet* GetDataSet();
  ///@}

  ///@{
  /**
   * Point-data array holding each particle's radius (first component). Default is "radius".
   * When the data set has no such array, every particle has radius Radius.
   */
  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  ///@}

  ///@{
  /**
   * The radius of every particle when there is no radius array. Default is 1.0.
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * Requested cell edge length in world units; 0 = automatic (twice the largest radius).
   * Default is 0. GetCellSize() below returns the edge the last Build() used.
   */
  vtkSetClampMacro(CellSize, double, 0.0, VTK_DOUBLE_MAX);
  double GetRequestedCellSize() { return this->CellSize; }
  ///@}

  ///@{
  /**
   * Most cells the grid may have (see the class warning). Default is 16,777,216 (2^24, 64 MiB of
   * cell starts).
   */
  vtkSetClampMacro(MaxNumberOfCells, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaxNumberOfCells, vtkIdType);
  ///@}

  ///@{
  /**
   * Lay the grid out for a larger set of particles than the data set holds: the box of all its
   * spheres, its largest radius and its particle count (vtkPParticleVoxelizer passes those of
   * all MPI ranks). The grid then has the origin, the cells and the float particle coordinates
   * that a grid of the whole set would have, so kernels reading it compute the same numbers;
   * particles outside the box go to the border cells. ClearLayoutHint() returns to a grid of
   * the data set's own particles (the default).
   */
  void SetLayoutHint(const double sphereBounds[6], double maxRadius, vtkIdType count);
  void ClearLayoutHint();
  ///@}

  enum Backends
  {
    AUTO = 0,
    GPU = 1,
    CPU = 2
  };

  ///@{
  /**
   * Where to build. AUTO uses the GPU when a GL 4.3 context can be made, else the CPU (with a
   * warning); GPU reports an error when it cannot. Default is AUTO.
   */
  vtkSetClampMacro(Backend, int, AUTO, CPU);
  vtkGetMacro(Backend, int);
  void SetBackendToAuto() { this->SetBackend(AUTO); }
  void SetBackendToGPU() { this->SetBackend(GPU); }
  void SetBackendToCPU() { this->SetBackend(CPU); }
  ///@}

  ///@{
  /**
   * Merge identical spheres (same four floats: centre relative to the origin, radius) before the
   * GPU sees them, for kernels that weigh each sphere by its multiplicity (vtkParticleVoxelizer's
   * GPU path): the GPU grid then holds one sphere per set of identical ones (the first in the
   * CPU counting sort's order), GetMultiplicities() says how many each stands for, and
   * GetCellStarts(), GetSortedIds() (input ids of the kept spheres) and GetSortedParticles() list
   * the kept spheres only. Costs a CPU counting sort and a per-cell sort on the host. No effect
   * on the CPU backend. Default off.
   */
  vtkSetMacro(MergeDuplicates, bool);
  vtkGetMacro(MergeDuplicates, bool);
  vtkBooleanMacro(MergeDuplicates, bool);
  /// Spheres of the last Build() merged into an identical one (0 unless MergeDuplicates).
  vtkIdType GetMergedDuplicates();
  ///@}

  ///@{
  /**
   * The GL context the GPU backend runs in. Default is vtkParticleGLContext::GetGlobal().
   */
  void SetContext(vtkParticleGLContext* context);
  vtkParticleGLContext* GetContext();
  ///@}

  /**
   * Build the grid (if the data or a setting changed since the last build). Returns false, with
   * an error, on invalid input or when the requested backend cannot run.
   */
  bool Build();

  ///@{
  /**
   * The grid of the last Build(): cells per axis, origin (the spheres' bounds minimum), cell
   * edge, cell count.
   */
  void GetDimensions(int dims[3]);
  void GetOrigin(double origin[3]);
  double GetCellSize();
  vtkIdType GetNumberOfCells();
  vtkIdType GetNumberOfParticles();
  ///@}

  /**
   * NumberOfCells + 1 exclusive prefix sums of the per-cell particle counts: cell c's particles
   * are SortedIds[CellStarts[c] .. CellStarts[c+1]). Read back from the GPU on first request.
   */
  vtkIdTypeArray* GetCellStarts();

  /**
   * Input point ids in cell order (within a cell, in the order their atomic increments happened).
   */
  vtkIdTypeArray* GetSortedIds();

  /**
   * The particles in cell order: 4 components (x, y, z relative to the origin, radius), float.
   */
  vtkFloatArray* GetSortedParticles();

  /**
   * "GPU" or "CPU": the backend of the last Build() ("" before any).
   */
  const char* GetBackendUsed() { return this->BackendUsed.c_str(); }

  ///@{
  /**
   * Wall times of the last Build() in ms: preparing and uploading the particles, the spatial
   * hash, the prefix sum and the counting sort (GPU stages end with glFinish).
   */
  vtkGetMacro(UploadTime, double);
  vtkGetMacro(HashTime, double);
  vtkGetMacro(ScanTime, double);
  vtkGetMacro(SortTime, double);
  double GetBuildTime() { return this->UploadTime + this->HashTime + this->ScanTime + this->SortTime; }
  ///@}

  /**
   * Bytes the grid holds on the GPU (0 for the CPU backend).
   */
  vtkIdType GetGPUBytes();

  /**
   * Release GPU buffers and cached arrays.
   */
  void ReleaseResources();

#ifndef __VTK_WRAP__
  /**
   * The GPU grid of the last Build() (nullptr unless the GPU backend was used), for kernels that
   * read it inside GetContext()->Run().
   */
  particleao::HashGridGPU* GetGPUGrid();
  /// The CPU grid of the last Build() (nullptr unless the CPU backend was used).
  const particleao::HashGridCPU* GetCPUGrid();
  /// The layout of the last Build().
  const particleao::HashGridLayout& GetLayout();
  /// With MergeDuplicates, per particle of GetGPUGrid() in its input order, how many identical
  /// spheres it stands for; empty when nothing was merged (each counts once).
  const std::vector<std::uint32_t>& GetMultiplicities();

  /// What a Build(BuildStatus&) had to say: the error of a failed build, the warnings of any.
  struct BuildStatus
  {
    std::string Error;                 ///< empty unless the build failed
    std::vector<std::string> Warnings; ///< in the order they arose
  };
  /**
   * Build() for a caller that reports in its own name (vtkParticleVoxelizer): the error and the
   * warnings go into `status` (each message as Build() would report it) instead of this object's
   * error and warning events.
   */
  bool Build(BuildStatus& status);
#endif

  /**
   * The largest radius of the last Build()'s particles (or the layout hint's, when larger).
   */
  double GetMaxRadius();

  /**
   * The box of all spheres (centre ± radius) of the last Build(): xmin, xmax, ymin, ... (an
   * empty box, min > max, when there were no particles).
   */
  void GetParticleBounds(double bounds[6]);

protected:
  vtkParticleHashGrid();
  ~vtkParticleHashGrid() override;

  std::string RadiusArrayName = "radius";
  double Radius = 1.0;
  double CellSize = 0.0;
  vtkIdType MaxNumberOfCells = vtkIdType(1) << 24;
  int Backend = AUTO;
  bool UseLayoutHint = false;
  bool MergeDuplicates = false;
  double HintBounds[6] = { 0, -1, 0, -1, 0, -1 };
  double HintMaxRadius = 0.0;
  vtkIdType HintCount = 0;
  std::string BackendUsed;
  double UploadTime = 0, HashTime = 0, ScanTime = 0, SortTime = 0;

private:
  vtkParticleHashGrid(const vtkParticleHashGrid&) = delete;
  void operator=(const vtkParticleHashGrid&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
