/**
 * @file ParticleAOParticles.h
 * @brief From a vtkPointSet to the kernels' particles: validated float32 (x, y, z, r) relative
 * to an origin.
 *
 * The one place where VTK data becomes kernel input, shared by the hash grid and the voxelizer.
 * Coordinates are made relative to the origin in double before they are rounded to float, so data
 * far from the world origin keeps float32's relative precision around its own bounds.
 * A header of ParticleAO::Filters for other modules (installed): Filters/Parallel and the AO
 * representation read their particles through it, and the AO mapper and representation take the
 * largest radius from LargestRadius.
 */
#ifndef ParticleAOParticles_h
#define ParticleAOParticles_h

#include "particleaoFiltersModule.h" // For export macro

#include <cstddef>
#include <string>
#include <vector>

class vtkPointSet;

namespace particleao
{

struct ParticleSet
{
  std::vector<float> XYZR; ///< 4 floats per particle, relative to Origin
  std::size_t Count = 0;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< box of all spheres (centre ± r); empty if none
  double MaxRadius = 0.0;
  double Origin[3] = { 0, 0, 0 };
};

/**
 * Read centres and radii (point-data array `radiusArray`, first component, else the constant
 * `radius`). Returns false with `error` set when a coordinate or radius is not finite or a radius
 * is negative (the message names the first bad point and how many there are). `origin` may be
 * nullptr: then the spheres' bounds minimum is the origin.
 */
PARTICLEAOFILTERS_EXPORT bool ExtractParticles(vtkPointSet* input, const char* radiusArray, double radius,
  const double* origin, ParticleSet& out, std::string& error);

/**
 * The largest radius of `input`'s particles, as ExtractParticles reads the radii: the maximum of
 * the first component of point-data array `radiusArray` when `input` has that array with at least
 * one tuple, else the constant `radius` (also for a null or empty `radiusArray`). Not validated
 * (vtkDataArray::GetRange's maximum): the AO mapper's bounds and AO radius, the representation's
 * bounds.
 */
PARTICLEAOFILTERS_EXPORT double LargestRadius(
  vtkPointSet* input, const char* radiusArray, double radius);

}

#endif
