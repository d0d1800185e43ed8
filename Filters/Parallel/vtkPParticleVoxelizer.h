/**
 * @class   vtkPParticleVoxelizer
 * @brief   vtkParticleVoxelizer over MPI ranks: one global grid, a share of it per rank.
 *
 * Each rank brings its piece of the particles (any split: a reader's pieces, all on rank 0, ...).
 * The ranks agree on the grid first: the box of all spheres (an all-reduce; or the fixed
 * Bounds), the largest radius and the particle count, so the grid, its voxel size and the hash
 * grid's layout are the ones a single process would use. Each rank then computes the voxels of
 * its share of the grid: its piece of the whole extent as VTK's extent translator splits it
 * (pieces share their boundary points, as VTK's structured pieces do; an explicit UPDATE_EXTENT
 * request gets that extent), also when a time step's grid is not the one advertised, with the
 * particles of every rank whose centre lies within the share grown by the largest radius (ghost
 * particles, ParticleAOParticleExchange.h). Output port 0 is a distributed vtkImageData (extent
 * per rank, WHOLE_EXTENT the global grid) that ParaView's volume rendering, filters and parallel
 * writers take as it is.
 *
 * The pyramid: levels 1..K stay distributed (each level split by the extent translator); a rank
 * computes level 0 over its share widened to multiples of 2^K, so its coarse voxels are means of
 * the same children as in one process. From the first level with at most GatherVoxels voxels (or
 * where a share would be narrower than 2^K) the pieces are gathered on rank 0, which builds the
 * coarse levels; other ranks hold empty images there. Port 1's block i is level i's piece.
 *
 * Same result as one process: Gather sums in fixed point (glsl/ParticleAOFixedPoint.glsl), so every voxel
 * of the distributed output has the bits of the serial vtkParticleVoxelizer's voxel, on either
 * backend (tested with 2 and 3 ranks). Scatter adds floats with atomics in a varying order (it
 * does so in one process too) and agrees to float rounding. The polydisperse split
 * (SplitLargeParticles) is not used across ranks: it would be decided on a part of the data.
 *
 * Errors are collective: when one rank's particles are invalid or its GPU fails, every rank
 * reports an error and returns, none waits for the others.
 *
 * Extra field data: `time_reduce_ms` (agreeing on the grid), `time_exchange_ms` (ghost
 * particles), `time_gather_ms` (coarse levels), `ghost_particles` (received from other ranks),
 * `distributed_levels` (K + 1), `number_of_ranks`. With one process (or no controller) it is
 * vtkParticleVoxelizer.
 *
 * @code{.sh}
 * mpiexec -n 4 pvbatch --symmetric script.py   # script.py uses ParticleAO's "Particle Voxelizer"
 * @endcode
 *
 * @sa vtkParticleVoxelizer vtkMultiProcessController vtkExtentTranslator
 */
#ifndef vtkPParticleVoxelizer_h
#define vtkPParticleVoxelizer_h

#include "particleaoFiltersParallelModule.h" // For export macro
#include "vtkParticleVoxelizer.h"

class vtkMultiProcessController;

class PARTICLEAOFILTERSPARALLEL_EXPORT vtkPParticleVoxelizer : public vtkParticleVoxelizer
{
public:
  static vtkPParticleVoxelizer* New();
  vtkTypeMacro(vtkPParticleVoxelizer, vtkParticleVoxelizer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The ranks. Default is vtkMultiProcessController::GetGlobalController() (pvbatch's and
   * pvserver's MPI controller); nullptr or one process = serial.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * Levels with at most this many voxels (in the whole grid) are gathered on rank 0.
   * Default is 32768 (32³).
   */
  vtkSetClampMacro(GatherVoxels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(GatherVoxels, vtkIdType);
  ///@}

protected:
  vtkPParticleVoxelizer();
  ~vtkPParticleVoxelizer() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkMultiProcessController* Controller = nullptr;
  vtkIdType GatherVoxels = 32768;

private:
  vtkPParticleVoxelizer(const vtkPParticleVoxelizer&) = delete;
  void operator=(const vtkPParticleVoxelizer&) = delete;

  bool IsParallel();
};

#endif
