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
// carries about 1e-16 r³ of rounding: 2e-7 at r/h = 1000 against a 40-digit evaluation. Every
// atan is OctantAtan2 (first quadrant, within 2.3e-16; libm's atan2 cost 3x as much and does not
// vectorize).
// Speed: the loops over pair lists and lines are written without branches (selects only) and
// compiled without trapping math, errno or contraction, with clones for AVX-512 and AVX2 chosen at
// load time: the same correctly rounded IEEE operations in every lane, epilogue and clone, so the
// bits of a voxel depend neither on where in a loop it falls nor on the clone a machine runs.
// Filters/CMakeLists.txt builds this file with -fno-math-errno -fno-trapping-math
// -ffp-contract=off (the loops below vectorize only so; see above for the bits). The clones
// need GCC 11 (arch=x86-64-v3/v4) and ifunc (glibc); elsewhere one baseline build.
#if defined(__GNUC__) && __GNUC__ >= 11 && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define PARTICLEAO_OCTANT_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define PARTICLEAO_OCTANT_CLONES
#endif

#include "ParticleAOOctantVolume.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace particleao
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// atan2(y, x), y, x >= 0. With lo = min, hi = max: t = lo / hi in [0, 1]; above tan(pi/8),
// atan(t) = pi/4 + atan((lo - hi) / (lo + hi)), so the polynomial sees |t| <= tan(pi/8), where
// atan(t) = t + t z p(z), z = t², p the degree-10 Chebyshev interpolant of (atan(t) - t) / (t z)
// on [0, tan²(pi/8)] (fitted at 50 digits: 2e-18 from atan); y > x: pi/2 - atan(x / y).
inline double AtanQ1(double y, double x)
{
  const bool swap = y > x;
  const double lo = swap ? x : y, hi = swap ? y : x;
  const bool mid = lo > 0.41421356237309503 * hi;
  const double num = mid ? lo - hi : lo, den = mid ? lo + hi : hi;
  const double t = num / (den > 0.0 ? den : 1.0); // 0 / 1 for (0, 0)
  const double z = t * t;
  double p = -0.019176887119062258989;
  p = p * z + 0.039231658295587191303;
  p = p * z - 0.050854497379402598613;
  p = p * z + 0.058581489128022098816;
  p = p * z - 0.066645114473819480001;
  p = p * z + 0.076921831908260865637;
  p = p * z - 0.090909045781239018905;
  p = p * z + 0.11111111015256361727;
  p = p * z - 0.14285714284666542922;
  p = p * z + 0.19999999999995520678;
  p = p * z - 0.3333333333333333016;
  double a = t + t * z * p;
  a = mid ? 0.78539816339744830962 + a : a;
  return swap ? 1.5707963267948966192 - a : a;
}

double P(double z, double r)
{
  return r * r * z - z * z * z / 3.0;
}

// H(a, b) of the derivation.
inline double PairH(double a, double b, double r)
{
  a += 0.0; // -0 -> +0
  b += 0.0;
  const double sa2 = (r - a) * (r + a), sb2 = (r - b) * (r + b);
  const double zm = std::sqrt(std::max(sa2 - b * b, 0.0));
  const double pz = P(zm, r);
  const double tb = AtanQ1(zm, b), ta = AtanQ1(zm, a); // shared with J(a, zm, b), J(b, zm, a)
  const bool origin = (a == 0.0) & (b == 0.0);
  double h = 0.5 * a * b * zm - 0.25 * (a * sa2 * tb + b * sb2 * ta);
  h += origin ? 0.25 * Pi * pz : 0.0; // (π/4) P - (P/2)(π/2) otherwise
  // J(a, zm, b) + J(b, zm, a); their atan terms share the factor 2r³/3 and add up by
  // tan(α + β) = (x + y)/(1 - xy), x = a zm/(r b), y = b zm/(r a), 1 - xy = (a² + b²)/r²:
  // atan2(a zm, r b) + atan2(b zm, r a) = atan2(r zm, a b) (both 0 when a = b = 0).
  const double pairAtan = origin ? 0.0 : AtanQ1(r * zm, a * b);
  const double js = (a * (0.5 * sa2 - 2.0 * r * r) * tb - 0.5 * a * zm * b +
                      b * (0.5 * sb2 - 2.0 * r * r) * ta - 0.5 * b * zm * a +
                      2.0 * r * r * r * pairAtan) / 3.0;
  return h + 0.5 * js;
}

// G(a, c) of the derivation, with J(a, c, w) written out (atan2(c, w) shared).
inline double PairG(double a, double c, double r)
{
  a += 0.0;
  c += 0.0;
  const double sa2 = (r - a) * (r + a);
  const double w = std::sqrt(std::max(sa2 - c * c, 0.0));
  const double tc = AtanQ1(c, w);
  const double j = (a * (0.5 * sa2 - 2.0 * r * r) * tc - 0.5 * a * c * w +
                     2.0 * r * r * r * AtanQ1(a * c, r * w)) / 3.0;
  return 0.25 * a * (c * w + sa2 * tc) + 0.5 * P(c, r) * AtanQ1(a, w) - 0.5 * j;
}

PARTICLEAO_OCTANT_CLONES
void FillPairH(const double* a, const double* b, std::size_t n, double r, double* out)
{
  for (std::size_t m = 0; m < n; ++m)
  {
    out[m] = PairH(a[m], b[m], r);
  }
}

PARTICLEAO_OCTANT_CLONES
void FillPairG(const double* a, const double* c, std::size_t n, double r, double* out)
{
  for (std::size_t m = 0; m < n; ++m)
  {
    out[m] = PairG(a[m], c[m], r);
  }
}

// corners[i + nx (j + ny k)] = V(ux[i], uy[j], uz[k]) from the tables, 0 outside the ball.
// ux[i] = |tx0 + i| for i < nx - 1 (lines 1 apart, within rounding), ux[nx - 1] = 0: on long
// rows the lines inside the ball for one (b, c) form one run about the centre, found from tx0
// (one line more each side for rounding; the test per corner decides).
PARTICLEAO_OCTANT_CLONES
void FillCorners(const double* ux, int nx, double tx0, const double* uy, int ny, const double* uz,
  int nz, const double* hxy, const double* gxz, const double* gyz, const double* kz, double r2,
  double* corners)
{
  for (int k = 0; k < nz; ++k)
  {
    const double c = uz[k], kc = kz[k];
    const double* g = gxz + std::size_t(nx) * k;
    for (int j = 0; j < ny; ++j)
    {
      const double b = uy[j], gbc = gyz[j + std::size_t(ny) * k];
      const double bc2 = b * b + c * c, bc = b * c;
      const double* h = hxy + std::size_t(nx) * j;
      double* row = corners + std::size_t(nx) * (j + std::size_t(ny) * k);
      if (!(bc2 < r2))
      {
        for (int i = 0; i < nx; ++i)
        {
          row[i] = 0.0; // no corner of this (b, c) inside
        }
        continue;
      }
      int i0 = 0, i1 = nx - 2;
      if (nx > 16) // short rows: the search costs more than the corners it skips
      {
        const double reach = std::sqrt(r2 - bc2);
        i0 = int(std::max(std::floor(-reach - tx0) - 1.0, 0.0));
        i1 = int(std::min(std::ceil(reach - tx0) + 1.0, double(nx - 2)));
        for (int i = 0; i < nx; ++i)
        {
          row[i] = 0.0;
        }
      }
      for (int i = i0; i <= i1; ++i)
      {
        const double a = ux[i];
        const double v = (h[i] + g[i]) + (gbc + kc) - a * bc;
        row[i] = a * a + bc2 < r2 ? v : 0.0;
      }
      const int i = nx - 1; // the centre plane: a = 0, inside
      row[i] = (h[i] + g[i]) + (gbc + kc);
    }
  }
}

// plane[m] = sum_t w[t] corners[m + n idx[t]] for m < n, `terms` terms.
PARTICLEAO_OCTANT_CLONES
void Difference(int terms, const int* idx, const double* w, const double* corners, std::size_t n,
  double* plane)
{
  const double* c0 = corners + n * idx[0];
  const double* c1 = corners + n * idx[1];
  const double* c2 = corners + n * idx[2];
  const double w0 = w[0], w1 = w[1], w2 = w[2];
  if (terms == 3)
  {
    for (std::size_t m = 0; m < n; ++m)
    {
      plane[m] = w0 * c0[m] + w1 * c1[m] + w2 * c2[m];
    }
  }
  else
  {
    for (std::size_t m = 0; m < n; ++m)
    {
      plane[m] = w0 * c0[m] + w1 * c1[m];
    }
  }
}
}

namespace
{
// out[i] += copies x (voxel i's coverage in fixed point) for the voxels inside the ball, with
// saturation (ParticleAOFixedPoint.glsl); voxel i's coverage is its x difference of the row's corner
// values `line` (AxisVoxel: w[0] line[idx[0]] + w[1] line[idx[1]] + w[2] line[idx[2]]); a full
// voxel counts 1 exactly, the rest round the coverage clamped to [0, 1] times 2^30 to nearest
// even ((x + 2^52) - 2^52). Returns how many of them were full already (their density cannot
// change).
PARTICLEAO_OCTANT_CLONES
long long AccumulateRow(const double* line, const OctantBoxCoverage::AxisVoxel* voxels,
  const double* near2, const double* far2, int n, double nearYZ, double farYZ, double r2,
  std::uint64_t copies, std::uint32_t* out)
{
  constexpr std::uint32_t one = 1u << 30;
  long long saturated = 0;
  for (int i = 0; i < n; ++i)
  {
    const OctantBoxCoverage::AxisVoxel& vx = voxels[i];
    const double value = (vx.W[0] * line[vx.Idx[0]] + vx.W[1] * line[vx.Idx[1]]) + vx.W[2] * line[vx.Idx[2]];
    const bool inside = nearYZ + near2[i] < r2;
    const bool full = farYZ + far2[i] <= r2;
    const double x = std::min(std::max(value, 0.0), 1.0) * double(one);
    const std::int32_t rounded = std::int32_t((x + 4503599627370496.0) - 4503599627370496.0);
    const std::uint64_t fixed = full ? one : std::uint64_t(rounded);
    const std::uint64_t total = std::uint64_t(out[i]) + (inside ? fixed * copies : 0u);
    saturated += (inside & (out[i] >= one)) ? 1 : 0;
    out[i] = total > 0xFFFFFFFFull ? 0xFFFFFFFFu : std::uint32_t(total);
  }
  return saturated;
}
}

double OctantAtan2(double y, double x)
{
  return AtanQ1(y, x);
}

double OctantPairH(double a, double b, double r)
{
  return PairH(a, b, r);
}

double OctantPairG(double a, double c, double r)
{
  return PairG(a, c, r);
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

namespace particleao
{
std::size_t OctantBoxCoverage::Pad(std::size_t count)
{
  // Lists of a multiple of the widest vector (8 doubles): no scalar remainder, whose iterations
  // each cost as much as a vector one. The padding pairs (0, 0) are computed, never put in place.
  const std::size_t padded = (count + PadTo - 1) / PadTo * PadTo;
  for (std::size_t m = count; m < padded; ++m)
  {
    this->PairA[m] = this->PairB[m] = 0.0;
  }
  return padded;
}

void OctantBoxCoverage::Set(double r, const double* const lines[3], const int voxels[3])
{
  this->R = r;
  this->LayerDone = -1;
  for (int a = 0; a < 3; ++a)
  {
    Axis& axis = this->Axes[a];
    const int n = voxels[a];
    const double* t = lines[a];
    axis.Voxels = n;
    axis.U.resize(std::size_t(n) + 2);
    axis.V.resize(std::size_t(n));
    for (int k = 0; k < n; ++k)
    {
      const double t0 = t[k], t1 = t[k + 1];
      AxisVoxel& v = axis.V[k];
      if (t0 >= 0.0)
      {
        v = { { k, k + 1, 0 }, { 1.0, -1.0, 0.0 }, t0, t1 };
      }
      else if (t1 <= 0.0)
      {
        v = { { k + 1, k, 0 }, { 1.0, -1.0, 0.0 }, -t1, -t0 };
      }
      else
      {
        v = { { n + 1, k, k + 1 }, { 2.0, -1.0, -1.0 }, 0.0, std::max(-t0, t1) };
      }
    }
    for (int k = 0; k <= n; ++k)
    {
      axis.U[k] = std::abs(t[k]);
    }
    axis.Near2.resize(std::size_t(n));
    axis.Far2.resize(std::size_t(n));
    for (int k = 0; k < n; ++k)
    {
      axis.Near2[k] = axis.V[k].Near * axis.V[k].Near;
      axis.Far2[k] = axis.V[k].Far * axis.V[k].Far;
    }
    axis.U[n + 1] = 0.0;
  }
  const std::vector<double>&ux = this->Axes[0].U, &uy = this->Axes[1].U, &uz = this->Axes[2].U;
  const std::size_t lx = ux.size(), ly = uy.size(), lz = uz.size();
  // H over (x line, y line); G over (x line, z line), then (y line, z line): one list each of
  // the pairs inside the disc a² + b² < r² (only corners inside the ball read the tables; about
  // 40% of the pairs for r = 1.3), computed in one vectorized call, then put in place.
  const std::size_t nh = lx * ly, ng = (lx + ly) * lz;
  const double r2 = r * r;
  const std::size_t most = std::max(nh, ng) + PadTo;
  this->PairA.resize(most);
  this->PairB.resize(most);
  this->PairValue.resize(most);
  this->PairSlot.resize(most);
  std::size_t count = 0;
  auto add = [&](double p, double q, std::size_t slot) {
    this->PairA[count] = p;
    this->PairB[count] = q;
    this->PairSlot[count] = std::uint32_t(slot);
    count += p * p + q * q < r2 ? 1 : 0;
  };
  for (std::size_t j = 0; j < ly; ++j)
  {
    for (std::size_t i = 0; i < lx; ++i)
    {
      add(ux[i], uy[j], i + lx * j);
    }
  }
  this->Hxy.resize(nh); // entries outside the disc: stale, read only by a select that drops them
  FillPairH(this->PairA.data(), this->PairB.data(), this->Pad(count), r, this->PairValue.data());
  for (std::size_t m = 0; m < count; ++m)
  {
    this->Hxy[this->PairSlot[m]] = this->PairValue[m];
  }
  count = 0;
  for (std::size_t k = 0; k < lz; ++k)
  {
    for (std::size_t i = 0; i < lx; ++i)
    {
      add(ux[i], uz[k], i + lx * k);
    }
    for (std::size_t j = 0; j < ly; ++j)
    {
      add(uy[j], uz[k], lx * lz + j + ly * k);
    }
  }
  this->Gxz.resize(ng);
  FillPairG(this->PairA.data(), this->PairB.data(), this->Pad(count), r, this->PairValue.data());
  for (std::size_t m = 0; m < count; ++m)
  {
    this->Gxz[this->PairSlot[m]] = this->PairValue[m];
  }
  this->Kz.resize(lz);
  for (std::size_t k = 0; k < lz; ++k)
  {
    this->Kz[k] = OctantK(uz[k], r);
  }
  this->Corners.resize(nh * lz);
  FillCorners(ux.data(), int(lx), lines[0][0], uy.data(), int(ly), uz.data(), int(lz), this->Hxy.data(),
    this->Gxz.data(), this->Gxz.data() + lx * lz, this->Kz.data(), r2, this->Corners.data());
  this->Plane.resize(nh);
  this->Line.resize(lx);
}

void OctantBoxCoverage::Layer(int k)
{
  this->LayerDone = k;
  const AxisVoxel& vz = this->Axes[2].V[k];
  Difference(vz.W[2] != 0.0 ? 3 : 2, vz.Idx, vz.W, this->Corners.data(), this->Plane.size(), this->Plane.data());
}

}

namespace particleao
{
long long OctantBoxCoverage::AddRow(int j, int k, std::uint64_t copies, std::uint32_t* sums)
{
  const double r2 = this->R * this->R;
  const AxisVoxel &vy = this->Axes[1].V[j], &vz = this->Axes[2].V[k];
  const double nearYZ = vy.Near * vy.Near + vz.Near * vz.Near;
  if (nearYZ >= r2)
  {
    return 0; // the whole row lies outside the ball
  }
  const Axis& x = this->Axes[0];
  // A row whose voxels inside the ball are all full already changes no density: not formed.
  long long full = 0, inside = 0;
  for (int i = 0; i < x.Voxels; ++i)
  {
    const bool in = nearYZ + x.Near2[i] < r2;
    inside += in ? 1 : 0;
    full += (in & (sums[i] >= (1u << 30))) ? 1 : 0;
  }
  if (full == inside)
  {
    return full;
  }
  if (this->LayerDone != k)
  {
    this->Layer(k);
  }
  const double farYZ = vy.Far * vy.Far + vz.Far * vz.Far;
  Difference(vy.W[2] != 0.0 ? 3 : 2, vy.Idx, vy.W, this->Plane.data(), this->Line.size(), this->Line.data());
  return AccumulateRow(this->Line.data(), x.V.data(), x.Near2.data(), x.Far2.data(), x.Voxels, nearYZ,
    farYZ, r2, copies, sums);
}
}
