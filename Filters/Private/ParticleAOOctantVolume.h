/**
 * @file ParticleAOOctantVolume.h
 * @brief The octant volume of a ball, and the exact sphere/voxel coverage as its 8-corner
 * difference (the CPU's fast Exact path, ParticleAOVoxelizeCPU.cxx).
 *
 * For the ball of radius r about the origin:
 *   V(a, b, c) = |ball ∩ {X > a, Y > b, Z > c}|,  W(x, y, z) = |ball ∩ {X < x, Y < y, Z < z}| = V(-x, -y, -z).
 * For a, b, c >= 0 with a² + b² + c² < r² (else V = 0):
 *   V = H(a, b) + G(a, c) + G(b, c) + K(c) - abc,
 * every transcendental term a function of one pair of coordinates (derivation in the .cxx), so that
 * a sphere's corners on a grid need O(n²) transcendental evaluations for O(n³) corners. A negative
 * argument reflects: V(a, b, c) = 2 V(0, b, c) - V(-a, b, c) (the ball is symmetric in X). The
 * coverage of a box is the inclusion–exclusion of V over its corners, per axis on the side of the
 * centre the box lies on, so that the terms are volumes beyond the box (small near the surface).
 */
#ifndef ParticleAOOctantVolume_h
#define ParticleAOOctantVolume_h

#include "particleaoFiltersModule.h" // For export macro

namespace particleao
{
/// The pair terms of V for radius r (a, b, c >= 0, a² + b² < r² for H, a² + c² < r² for G).
double OctantPairH(double a, double b, double r);
double OctantPairG(double a, double c, double r);
/// K(c) = -(pi/4)(r² c - c³/3).
double OctantK(double c, double r);

/// V(a, b, c) for any signs (reflections as above); 0 outside the ball, exact to rounding.
PARTICLEAOFILTERS_EXPORT double OctantVolumeBeyond(double a, double b, double c, double r);

/// W(x, y, z) = |ball(0, r) ∩ {X < x, Y < y, Z < z}|.
PARTICLEAOFILTERS_EXPORT double OctantVolume(double x, double y, double z, double r);

/// |ball(0, r) ∩ [lo, hi]| by inclusion–exclusion of V (lo <= hi componentwise).
PARTICLEAOFILTERS_EXPORT double BallBoxVolume(const double lo[3], const double hi[3], double r);
}

#endif
