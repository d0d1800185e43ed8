/**
 * @file ParticleAOConeSet.h
 * @brief The cones of voxel cone tracing: directions tiling the hemisphere and their weights.
 *
 * n cones (1...32) around the normal z: directions on the hemisphere by a spherical Fibonacci
 * spiral (the i-th at cos(theta) = 1 - (i + 1/2) / n, so each cone's band has the same solid
 * angle 2 pi / n; azimuth i times the golden angle), one cone along the normal when n = 1.
 * Weights are proportional to cos(theta) and sum to 1 (the cosine in A's definition). The
 * automatic aperture (full opening angle) is that of a cone of solid angle 2 pi / n:
 * 2 acos(1 - 1/n), capped at 160 degrees (n = 1 gives 180).
 */
#ifndef ParticleAOConeSet_h
#define ParticleAOConeSet_h

#include <vector>

namespace particleao
{

struct ConeSet
{
  std::vector<float> Directions; ///< 3 floats per cone, unit, z >= 0
  std::vector<float> Weights;    ///< sum to 1
  double ApertureDegrees = 0.0;  ///< full opening angle used
  /// The near field's rays (AddNearRays): 3 floats per ray, unit, z > 0.
  std::vector<float> NearDirections;
  /// Per cone, the bit mask of the near rays closest to its direction (each ray in one cone).
  std::vector<int> ConeRays;
};

/// The cones for `count` (clamped to 1...32) and `apertureDegrees` (0 = automatic).
ConeSet MakeConeSet(int count, double apertureDegrees);

/**
 * Give `set` `count` (clamped to 0...32) near-field rays, cosine-weighted and stratified: a
 * Fibonacci (Vogel) spiral on the unit disc, the k-th at radius sqrt((k + 1/2) / count) and azimuth
 * k times the golden angle, lifted to the hemisphere (Malley); each ray belongs to the cone whose
 * direction is closest. A ray's share of A is 1/count, so a cone weighs as many rays as it has.
 */
void AddNearRays(ConeSet& set, int count);

}

#endif
