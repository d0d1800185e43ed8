/**
 * @file ParticleAONearFieldCover.h
 * @brief The near field's cover table: which of the near-field rays a sphere covers, and how
 * much, from the sphere's direction and angular size as seen from the surface point alone.
 *
 * The near field of cone tracing (glsl/ParticleAOConeTracedEstimatorNearField.glsl) casts n <= 32
 * fixed thick rays in the (b1, b2, n) frame of the surface: ray k is the cone of angular radius
 * atan(T) around d_k. A sphere seen in the unit direction w at angular radius asin(s)
 * (s = r / |centre - p|) covers the fraction of the ray's disc that its own disc overlaps: the
 * two discs' lens, with the angle between d_k and w as the centres' distance, over the ray's disc
 * (flat discs of those angular radii: exact for small ones, and the sphere's disc is exact on the
 * unit sphere of directions). s >= 1 (the point inside the sphere) closes the rays of the half
 * space towards w. T = 0: binary rays (covered where angle(d_k, w) < asin(s)). The ray's openness
 * is 1 - the largest cover of the spheres it meets.
 *
 * The table samples cover over (w, s): w by an octahedral map of the unit sphere
 * (DirectionBins^2 cells, the cell of w as NearCoverDirectionBin computes it), s in SizeBins
 * steps from 0 to 1 (the nearest, NearCoverSizeBin). Each cell holds cover quantised to
 * quarters as 4 bit planes of 32 rays (plane p has bit k where cover_k >= (p + 1/2) / 4), so the
 * largest cover over spheres is the bitwise OR of their cells, and the openness summed over a
 * set of rays m is |m| - (sum over planes of popcount(plane & m)) / 4. One texture fetch and an
 * OR per sphere stand for the per-ray tests: the cost no longer grows with the rays.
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
  static constexpr int Levels = 4;         ///< bit planes (cover in quarters)
  /// 4 words (the planes) per cell; cells x (octahedral u) fastest, then v, then s.
  std::vector<std::uint32_t> Planes;
};

/// The cover of the thick ray `ray` (unit) of half-width tan `tanHalfWidth` by a sphere in the
/// unit direction `w` at s = r / distance (>= 1: the point inside it).
double NearRayCover(const float ray[3], const double w[3], double s, double tanHalfWidth);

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
