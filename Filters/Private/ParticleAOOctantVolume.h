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

#include <cstdint>
#include <vector>

namespace particleao
{
/// atan2(y, x) for y, x >= 0 (0 for 0, 0), within 2.3e-16 of the exact value: a degree-10
/// polynomial after two reductions, no libm call and no branch, so that loops of it vectorize.
PARTICLEAOFILTERS_EXPORT double OctantAtan2(double y, double x);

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

/**
 * The coverage of a box of voxels by one ball (the CPU Exact kernel's inner part): the pair
 * terms of V tabulated once over the box's corner lines, V at every corner from them (vectorized
 * loops), then, layer by layer, the inclusion–exclusion of V as three one-axis differences (z,
 * then y, then x) of the corner values, so that a voxel costs a few additions once its layer and
 * row are done.
 * Each voxel's value depends only on the ball and that voxel's own corner lines (every sum in a
 * fixed order, no contraction), not on the box it is computed in.
 */
class PARTICLEAOFILTERS_EXPORT OctantBoxCoverage
{
public:
  /// One voxel along one axis: its coverage as w[0] f(Idx[0]) + w[1] f(Idx[1]) + w[2] f(Idx[2])
  /// of the corner values f along this axis (BallBoxVolume's terms; W[2] = 0 unless the voxel
  /// straddles the centre, Idx into the axis' lines, the last being the centre plane), and its
  /// nearest and farthest |coordinate| from the centre.
  struct AxisVoxel
  {
    int Idx[3];
    double W[3];
    double Near, Far;
  };

  /// The ball of radius r (voxel units) and the box of voxels[a] voxels along axis a, whose
  /// voxels[a] + 1 corner lines lie at lines[a][0..voxels[a]] (increasing, voxel units, relative
  /// to the centre): the axis terms and the pair tables.
  void Set(double r, const double* const lines[3], const int voxels[3]);
  const AxisVoxel& Voxel(int axis, int v) const { return this->Axes[axis].V[v]; }
  /// Layer k of the box (z voxel k): the z-difference of the corners' V over every (x line, y line).
  void Layer(int k);
  /// Adds row (j, k)'s coverages, times `copies`, to sums[0 .. voxels[0] - 1] in the saturating
  /// fixed point of glsl/ParticleAOFixedPoint.glsl (count 2^30 = 1; a voxel wholly inside counts 2^30
  /// exactly, one outside nothing; the rest their coverage clamped to [0, 1], rounded to nearest
  /// even): the order of additions does not change min(1, sum). Forms layer k first if it is
  /// not the current one; a row whose voxels inside the ball are all full is not formed. Returns
  /// how many voxels inside the ball were full already.
  long long AddRow(int j, int k, std::uint64_t copies, std::uint32_t* sums);

private:
  static constexpr std::size_t PadTo = 8;
  std::size_t Pad(std::size_t count);
  struct Axis
  {
    int Voxels = 0;
    std::vector<double> U; // |line| per corner line, then 0 (the centre plane)
    std::vector<AxisVoxel> V;
    std::vector<double> Near2, Far2; // per voxel: Near², Far²
  };
  double R = 0.0;
  int LayerDone = -1; // the layer in Plane
  Axis Axes[3];
  std::vector<double> Hxy, Gxz, Kz; // tables (Gxz: then the y-z pairs' G)
  std::vector<double> PairA, PairB, PairValue; // the pairs inside the disc, their values
  std::vector<std::uint32_t> PairSlot;          // and where they go in the tables
  std::vector<double> Corners, Plane, Line; // V at every corner, a layer's z difference, a row's
};
}

#endif
