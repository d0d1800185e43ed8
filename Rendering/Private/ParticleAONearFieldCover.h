/**
 * @file ParticleAONearFieldCover.h
 * @brief The near field's cover table: which parts of the near-field rays a sphere covers, from
 * the sphere's direction and angular size as seen from the surface point alone.
 *
 * The near field of cone tracing (glsl/ParticleAOConeTracedEstimatorNearField.glsl) casts n <= 32
 * fixed thick rays in the (b1, b2, n) frame of the surface: ray k is the cone of angular radius
 * atan(T) around d_k. Its disc of directions is cut into 4 quarters about d_k: quarter p spans
 * the azimuths [p, p + 1) x 90 degrees from e1 towards e2, where e1 is the x axis (the y axis
 * where |d_k,x| >= 0.6) made orthogonal to d_k and e2 = d_k x e1. Each quarter is sampled by
 * SectorSamples directions (4 rings of equal area x 4 azimuths). A sphere seen in the unit
 * direction w at angular radius asin(s) (s = r / |centre - p|) covers a quarter where at least
 * SectorThreshold of its samples point into the sphere.
 * s >= 1 (the point inside the sphere) closes the rays of the half space towards w. T = 0:
 * binary rays (every quarter covered where angle(d_k, w) < asin(s)).
 *
 * The table samples this over (w, s): w by an octahedral map of the unit sphere
 * (DirectionBins^2 cells, the cell of w as NearCoverDirectionBin computes it), s in SizeBins
 * steps from 0 to 1 (the nearest, NearCoverSizeBin). Each cell holds 4 bit planes of 32 rays
 * (plane p has bit k where the sphere covers quarter p of ray k), so the spheres' union is the
 * bitwise OR of their cells: a ray half covered by one sphere and half by another is closed,
 * as the ray caster sees it (a layer of overlapping spheres closes every ray that crosses it).
 * The openness summed over a set of rays m is |m| - (sum over planes of popcount(plane & m)) / 4.
 * One texture fetch and an OR per sphere stand for the per-ray tests: the cost does not grow
 * with the rays.
 *
 * SectorThreshold (9 of 16) was chosen on the AO accuracy suite; the quarters' former
 * alternative, each ray's largest single-sphere cover in quarters, missed unions (a closed shell
 * one sphere thick traced by the near field: A 0.17 inside against 0.00 now) and was no better
 * elsewhere (RESULTS.md, "The near field's union").
 */
#ifndef ParticleAONearFieldCover_h
#define ParticleAONearFieldCover_h

#include <cstdint>
#include <vector>

namespace particleao
{

struct NearCoverTable
{
  static constexpr int DirectionBins = 64; ///< octahedral cells per axis
  static constexpr int SizeBins = 64;      ///< s = 0, 1/63, ..., 1
  static constexpr int Levels = 4;         ///< bit planes (the rays' quarters)
  static constexpr int SectorSamples = 16;  ///< sample directions per quarter of a ray
  static constexpr int SectorThreshold = 9; ///< samples in the sphere that cover a quarter
  /// 4 words (the planes) per cell; cells x (octahedral u) fastest, then v, then s.
  std::vector<std::uint32_t> Planes;
};

/// The octahedral cell (u, v) of the unit direction w: as the shader computes it.
void NearCoverDirectionBin(const double w[3], int& u, int& v);
/// The unit direction at the centre of cell (u, v).
void NearCoverDirectionOfBin(int u, int v, double w[3]);
/// The size cell of s (clamped to 0...1).
int NearCoverSizeBin(double s);

/// The table for `rays` (3 floats each, at most 32) of half-width tan `tanHalfWidth`.
NearCoverTable MakeNearCoverTable(const std::vector<float>& rays, double tanHalfWidth);

}

#endif
