// The octant volume of a ball (ParticleAOOctantVolume.h).
//
// Derivation. Ball of radius r about 0; a, b, c >= 0, a² + b² + c² < r².
// 1. The disc of radius ρ cut by X > a, Y > b (a² + b² < ρ²): with F(X) = (X √(ρ²-X²) + ρ² asin(X/ρ))/2,
//      A(a, b, ρ) = ∫_a^{√(ρ²-b²)} (√(ρ²-X²) - b) dX = ab - (a √(ρ²-a²) + b √(ρ²-b²))/2
//                   + (ρ²/2)(π/2 - asin(a/ρ) - asin(b/ρ)).
// 2. V = ∫_c^{zm} A(a, b, ρ(Z)) dZ, ρ² = r² - Z², zm = √(r² - a² - b²) (A = 0 above zm). With
//    s_a² = r² - a² (so ρ² - a² = s_a² - Z²) and P(Z) = r² Z - Z³/3 (P' = ρ²):
//    * ∫ ab = ab (zm - c);
//    * ∫ a √(s_a² - Z²) = (a/2)[Z √(s_a² - Z²) + s_a² asin(Z/s_a)], where √(s_a² - zm²) = b;
//    * ∫ (ρ²/2)(π/2) = (π/4)[P];
//    * ∫ ρ² asin(a/ρ) = [P asin(a/ρ)] - ∫ P d asin(a/ρ), d asin(a/ρ)/dZ = a Z / (ρ² √(s_a² - Z²)), and
//      P Z / ρ² = (Z² - 2r²)/3 + 2r⁴ / (3 ρ²), so ∫ P d asin(a/ρ) = (1/3) ∫ a [Z² - 2r² + 2r⁴/ρ²] / √(s_a² - Z²):
//      ∫ Z²/√(s²-Z²) = (s² asin(Z/s) - Z √(s²-Z²))/2, ∫ 1/√(s²-Z²) = asin(Z/s), and with Z = s sin θ,
//      ∫ 1/((r²-Z²) √(s²-Z²)) = ∫ dθ / (r² - s² sin² θ) = atan(a tan θ / r) / (r a) (r² - s² = a²).
//      Hence a ∫ (...) = J(a, Z, w) := (1/3)[a (s_a²/2 - 2r²) atan2(Z, w) - a Z w / 2 + 2r³ atan2(a Z, r w)],
//      w = √(s_a² - Z²) (no division by a: the 1/a of the atan term cancels against the factor a).
//    Collecting the terms at the upper limit (functions of a, b: zm, w = b or a) and at the lower one
//    (functions of a, c or b, c: w = √(r² - a² - c²)):
//      H(a, b) = ab zm/2 - (a s_a² atan2(zm, b) + b s_b² atan2(zm, a))/4 + (π/4) P(zm)
//                - (P(zm)/2)(atan2(a, b) + atan2(b, a)) + (J(a, zm, b) + J(b, zm, a))/2,
//        where asin(a/ρ(zm)) = atan2(a, b) and atan2(a, b) + atan2(b, a) = π/2 unless a = b = 0 (then 0);
//      G(a, c) = (a/4)(c w + s_a² atan2(c, w)) + (P(c)/2) atan2(a, w) - J(a, c, w)/2;
//      K(c) = -(π/4) P(c), and the ab(zm - c) term leaves -abc.
//    Checks: V(0, 0, 0) = (π/4) P(r) = π r³/6; Testing/Python/TestOctantVolume.py compares W with
//    `overlap` at random and degenerate points.
// Precision (double): the terms are O(r³) and V near the surface is small, so a voxel's coverage
// carries about 1e-16 r³ of rounding: 2e-7 at r/h = 1000 against a 40-digit evaluation.
#include "ParticleAOOctantVolume.h"

#include <algorithm>
#include <cmath>

namespace particleao
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double P(double z, double r)
{
  return r * r * z - z * z * z / 3.0;
}

// J(a, Z, w) of the derivation; atanZW = atan2(Z, w).
double J(double a, double z, double w, double r, double atanZW)
{
  const double sa2 = (r - a) * (r + a);
  return (a * (0.5 * sa2 - 2.0 * r * r) * atanZW - 0.5 * a * z * w +
           2.0 * r * r * r * std::atan2(a * z, r * w)) / 3.0;
}
}

double OctantPairH(double a, double b, double r)
{
  a += 0.0; // -0 -> +0: atan2 must see w >= 0
  b += 0.0;
  const double zm = std::sqrt(std::max((r - a) * (r + a) - b * b, 0.0));
  const double sa2 = (r - a) * (r + a), sb2 = (r - b) * (r + b);
  const double pz = P(zm, r);
  const double tb = std::atan2(zm, b), ta = std::atan2(zm, a); // shared with J(a, zm, b), J(b, zm, a)
  double h = 0.5 * a * b * zm - 0.25 * (a * sa2 * tb + b * sb2 * ta);
  h += (a == 0.0 && b == 0.0) ? 0.25 * Pi * pz : 0.0; // (π/4) P - (P/2)(π/2) otherwise
  // J(a, zm, b) + J(b, zm, a); their atan terms share the factor 2r³/3 and add up by
  // tan(α + β) = (x + y)/(1 - xy), x = a zm/(r b), y = b zm/(r a), 1 - xy = (a² + b²)/r²:
  // atan2(a zm, r b) + atan2(b zm, r a) = atan2(r zm, a b) (both 0 when a = b = 0).
  const double pairAtan = (a == 0.0 && b == 0.0) ? 0.0 : std::atan2(r * zm, a * b);
  const double js = (a * (0.5 * sa2 - 2.0 * r * r) * tb - 0.5 * a * zm * b +
                      b * (0.5 * sb2 - 2.0 * r * r) * ta - 0.5 * b * zm * a +
                      2.0 * r * r * r * pairAtan) / 3.0;
  return h + 0.5 * js;
}

double OctantPairG(double a, double c, double r)
{
  a += 0.0;
  c += 0.0;
  const double sa2 = (r - a) * (r + a);
  const double w = std::sqrt(std::max(sa2 - c * c, 0.0));
  const double tc = std::atan2(c, w);
  return 0.25 * a * (c * w + sa2 * tc) + 0.5 * P(c, r) * std::atan2(a, w) - 0.5 * J(a, c, w, r, tc);
}

double OctantK(double c, double r)
{
  return -0.25 * Pi * P(c, r);
}

double OctantVolumeBeyond(double a, double b, double c, double r)
{
  if (!(r > 0.0))
  {
    return 0.0;
  }
  double v[3] = { a, b, c };
  for (int i = 0; i < 3; ++i)
  {
    if (v[i] < 0.0)
    {
      double zero[3] = { v[0], v[1], v[2] }, mirrored[3] = { v[0], v[1], v[2] };
      zero[i] = 0.0;
      mirrored[i] = -v[i];
      return 2.0 * OctantVolumeBeyond(zero[0], zero[1], zero[2], r) -
        OctantVolumeBeyond(mirrored[0], mirrored[1], mirrored[2], r);
    }
  }
  if (a * a + b * b + c * c >= r * r)
  {
    return 0.0;
  }
  return OctantPairH(a, b, r) + OctantPairG(a, c, r) + OctantPairG(b, c, r) + OctantK(c, r) -
    a * b * c;
}

double OctantVolume(double x, double y, double z, double r)
{
  return OctantVolumeBeyond(-x, -y, -z, r);
}

double BallBoxVolume(const double lo[3], const double hi[3], double r)
{
  // Per axis: the box [lo, hi] as 1{X > lo} - 1{X > hi} when it lies on the + side (or straddles
  // the centre), as 1{-X > -hi} - 1{-X > -lo} when it lies on the - side.
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double arg[3], sign = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      const bool upper = (corner >> k) & 1;
      const bool minusSide = hi[k] <= 0.0;
      arg[k] = minusSide ? -(upper ? lo[k] : hi[k]) : (upper ? hi[k] : lo[k]);
      sign = upper ? -sign : sign;
    }
    sum += sign * OctantVolumeBeyond(arg[0], arg[1], arg[2], r);
  }
  return sum;
}
}
