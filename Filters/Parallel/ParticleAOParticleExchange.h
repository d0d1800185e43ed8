/**
 * @file ParticleAOParticleExchange.h
 * @brief Particles to the MPI ranks whose region they reach: the halo ("ghost particles") that a
 * rank needs to voxelize or shade its share exactly.
 *
 * Every rank names one axis-aligned box; every rank sends each of its particles whose centre lies
 * in a box (closed) to that box's rank, itself included. A rank whose region is R and whose
 * particles have radii up to r_max asks for the box R grown by r_max: it then holds every sphere
 * that touches R. The exchange is written on vtkMultiProcessController's collectives (for each
 * destination rank a gather of the counts, then of the particles: no rank holds more than P
 * counts), not on vtkRedistributeDataSetFilter: in
 * ParaView 5.11 as Debian builds it, that filter's data transfer between ranks fails to parse
 * its own XML ("not well-formed (invalid token)") and drops most of the data it sends.
 *
 * Every function here is collective: all ranks of the controller must call it, with the same
 * number of boxes.
 */
#ifndef ParticleAOParticleExchange_h
#define ParticleAOParticleExchange_h

#include "ParticleAOParticles.h" // For ParticleSet
#include "particleaoFiltersParallelModule.h" // For export macro

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkDataArray;
class vtkMultiProcessController;
class vtkPointSet;
class vtkPolyData;

namespace particleao
{

using Box = std::array<double, 6>; ///< xmin, xmax, ymin, ymax, zmin, zmax (empty: min > max)

/// The figures of all ranks' particles together.
struct GlobalParticles
{
  double SphereBounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< box of all spheres; empty if none
  double MaxRadius = 0.0;
  vtkIdType Count = 0;
};

/**
 * Collective: the union of the ranks' sphere boxes, their largest radius and total count, from
 * each rank's (validated) particles. `ok` is this rank's verdict on its input; the return value
 * is false on every rank when any rank's is false (so that no rank waits for the others in a
 * later collective). `error` is left for the caller to fill.
 */
PARTICLEAOFILTERSPARALLEL_EXPORT bool ReduceParticles(vtkMultiProcessController* controller,
  bool ok, const double sphereBounds[6], double maxRadius, vtkIdType count, GlobalParticles& all);

/// Collective: true on every rank when `ok` is true on all of them.
PARTICLEAOFILTERSPARALLEL_EXPORT bool AllRanksOK(vtkMultiProcessController* controller, bool ok);

/// Collective: every rank's box (`mine` on this rank), rank order.
PARTICLEAOFILTERSPARALLEL_EXPORT std::vector<Box> GatherBoxes(
  vtkMultiProcessController* controller, const Box& mine);

/**
 * Collective: the particles of all ranks whose centre lies in boxes[this rank], as a vtkPolyData
 * of double points and a double point array "radius" (from `radii`, first component, or the
 * constant `radius` when `radii` is nullptr), in rank order and, within a rank, input order.
 * The radius array keeps the name of `radii` ("radius" without one). `fromOthers` is set to how
 * many of the returned particles came from other ranks (the ghost particles).
 */
PARTICLEAOFILTERSPARALLEL_EXPORT vtkSmartPointer<vtkPolyData> ExchangeParticles(
  vtkMultiProcessController* controller, vtkPointSet* local, vtkDataArray* radii, double radius,
  const std::vector<Box>& boxes, vtkIdType& fromOthers);

/**
 * Collective: this rank's particles `local` (radii from `radii`, first component, or the constant
 * `radius`; validated as the hash grid does, ExtractParticles) into `mine`, and the figures of
 * all ranks' into `all`. False on every rank when any rank's particles are invalid (or a rank has
 * no `local`); `error` then says what is wrong with this rank's (empty when it is another's).
 */
PARTICLEAOFILTERSPARALLEL_EXPORT bool ReduceLocalParticles(vtkMultiProcessController* controller,
  vtkPointSet* local, vtkDataArray* radii, double radius, ParticleSet& mine, GlobalParticles& all,
  std::string& error);

/**
 * Collective: the particles of all ranks that can reach this rank's `region` (a box; empty:
 * none): those whose centre lies within `reach` of it, by ExchangeParticles with every rank's
 * region grown by its reach. The occluders a rank's AO needs, the ghost particles its share of
 * the voxels needs.
 */
PARTICLEAOFILTERSPARALLEL_EXPORT vtkSmartPointer<vtkPolyData> ParticlesWithinReach(
  vtkMultiProcessController* controller, vtkPointSet* local, vtkDataArray* radii, double radius,
  const Box& region, double reach, vtkIdType& fromOthers);

}

#endif
