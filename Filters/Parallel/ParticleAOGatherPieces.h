/**
 * @file ParticleAOGatherPieces.h
 * @brief Every MPI rank's piece of one voxel grid, joined on rank 0: what vtkPParticleVoxelizer
 * does with its coarse pyramid level and vtkPParticleVDBWriter with the pieces it writes.
 *
 * A piece is an inclusive extent of voxel indices of a grid all ranks share (the same origin and
 * spacing) and its values, x fastest. Collective: every rank of the controller calls it.
 */
#ifndef ParticleAOGatherPieces_h
#define ParticleAOGatherPieces_h

#include "particleaoFiltersParallelModule.h" // For export macro

#include <vector>

class vtkMultiProcessController;

namespace particleao
{

/**
 * Collective: the pieces `extent` / `values` of all ranks on rank 0, in one array over the extent
 * `whole` (x fastest; 0 where no piece is). With `unite`, `whole` is not read but set, on rank 0,
 * to the union of the non-empty pieces (an empty extent, min > max, when all are empty). An empty
 * extent sends nothing; `values` must hold one value per voxel of a non-empty one. The other
 * ranks get an empty array (and `whole` unchanged).
 */
PARTICLEAOFILTERSPARALLEL_EXPORT std::vector<float> GatherPiecesOnRank0(
  vtkMultiProcessController* controller, const int extent[6], const std::vector<float>& values,
  int whole[6], bool unite);

}

#endif
