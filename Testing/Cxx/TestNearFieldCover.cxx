// The near field's cover table (Rendering/Private/ParticleAONearFieldCover.h) against covers
// computed here in 3D, not from the table's own samples:
//  - thick rays (16 and 32 of them, at the mapper's width), at 4,000 random (cell, ray) pairs:
//    each quarter of the ray's cone of directions (its azimuths from the frame the header names)
//    is covered in the table where Monte Carlo (stratified in solid angle, against the sphere
//    placed in space) finds more than 9/16 + 0.15 of it in the sphere, and not where it finds
//    less than 9/16 - 0.15; the ray's cover (a quarter per plane) is within 0.25 + 0.04 of the
//    fraction of its cone that hits the sphere, and within 0.06 on average;
//  - unions: 2,000 pairs of spheres on opposite sides of a thick ray, each covering most of it
//    and both together all of it: the OR of their cells is within 0.08 on average of the
//    fraction of the ray's cone that hits either sphere (each ray's largest single cover in
//    quarters, the table's former contents, is 0.24 off);
//  - binary rays: at every cell's centre direction and size step, each bit is whether the ray's
//    axis passes within the sphere's radius of its centre;
//  - the direction cells invert (the centre of cell (u, v) falls in (u, v)) and a random
//    direction lies within the angular half-diagonal of its cell's centre;
//  - the size step of s is the nearest, s >= 1 (the point inside the sphere) closes the rays of
//    the half space towards it and no other.
#include "ParticleAONearFieldCover.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
int failures = 0;
void Check(bool ok, const char* what, double value)
{
  if (!ok && failures++ < 20)
  {
    std::printf("FAIL: %s (%g)\n", what, value);
  }
}

// The rays as the mapper makes them: a Vogel spiral on the disc lifted to the hemisphere.
std::vector<float> Rays(int n)
{
  std::vector<float> rays;
  for (int k = 0; k < n; ++k)
  {
    const double radius = std::sqrt((k + 0.5) / n), phi = k * 2.39996322972865332;
    rays.push_back(static_cast<float>(radius * std::cos(phi)));
    rays.push_back(static_cast<float>(radius * std::sin(phi)));
    rays.push_back(static_cast<float>(std::sqrt(1.0 - radius * radius)));
  }
  return rays;
}

// Whether the unit direction v from the origin hits the sphere of radius 1 centred at c.
bool Hits(const double* v, const double* c)
{
  const double along = c[0] * v[0] + c[1] * v[1] + c[2] * v[2];
  const double c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  return along > 0.0 && c2 - along * along < 1.0;
}

// The sphere of radius 1 whose centre is at distance 1/s along w.
void Centre(const double* w, double s, double* c)
{
  for (int i = 0; i < 3; ++i)
  {
    c[i] = w[i] / s;
  }
}

// The fraction of the cone of half-width atan(t) around d whose directions hit any of the
// `spheres` (1 or 2: unit directions w, sizes s), over the quarter `quarter` of its azimuths
// (-1: all), directions uniform in solid angle: 48 x 48 strata of cos and azimuth. The frame
// (e1, e2, d) is the header's: e1 the x axis (y where |d_x| >= 0.6) made orthogonal to d.
double ConeCover(const float* d, const double* const* w, const double* s, int spheres, double t,
  int quarter = -1)
{
  double c[2][3];
  for (int k = 0; k < spheres; ++k)
  {
    Centre(w[k], s[k], c[k]);
  }
  const double dz[3] = { d[0], d[1], d[2] };
  double e1[3] = { 0, 0, 0 };
  e1[std::fabs(dz[0]) < 0.6 ? 0 : 1] = 1.0;
  const double k = e1[0] * dz[0] + e1[1] * dz[1] + e1[2] * dz[2];
  for (int i = 0; i < 3; ++i)
  {
    e1[i] -= k * dz[i];
  }
  const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& x : e1)
  {
    x /= l;
  }
  const double e2[3] = { dz[1] * e1[2] - dz[2] * e1[1], dz[2] * e1[0] - dz[0] * e1[2],
    dz[0] * e1[1] - dz[1] * e1[0] };
  const double cosMax = 1.0 / std::sqrt(1.0 + t * t);
  const double pi = 3.14159265358979323846;
  const double phi0 = quarter < 0 ? 0.0 : quarter * 0.5 * pi;
  const double span = quarter < 0 ? 2.0 * pi : 0.5 * pi;
  int hits = 0;
  const int n = 48;
  for (int i = 0; i < n; ++i)
  {
    const double ct = 1.0 - (i + 0.5) / n * (1.0 - cosMax);
    const double st = std::sqrt(1.0 - ct * ct);
    for (int j = 0; j < n; ++j)
    {
      const double phi = phi0 + (j + 0.5) / n * span;
      double v[3];
      for (int a = 0; a < 3; ++a)
      {
        v[a] = ct * dz[a] + st * (std::cos(phi) * e1[a] + std::sin(phi) * e2[a]);
      }
      bool hit = false;
      for (int q = 0; q < spheres; ++q)
      {
        hit = hit || Hits(v, c[q]);
      }
      hits += hit;
    }
  }
  return static_cast<double>(hits) / (n * n);
}

}

int main()
{
  using particleao::NearCoverTable;
  const int d = NearCoverTable::DirectionBins, sizes = NearCoverTable::SizeBins;
  for (int n : { 16, 32 })
  {
    for (double t : { 0.5 * std::tan(std::acos(1.0 - 1.0 / n)), 0.0 })
    {
      const std::vector<float> rays = Rays(n);
      const auto start = std::chrono::steady_clock::now();
      const NearCoverTable table = particleao::MakeNearCoverTable(rays, t);
      std::printf("%d rays, width %.3f: table made in %.0f ms\n", n, t,
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      Check(table.Planes.size() == static_cast<size_t>(4) * d * d * sizes, "table size",
        static_cast<double>(table.Planes.size()));
      long mismatches = 0;
      double worst = 0.0, total = 0.0;
      std::mt19937 pick(n);
      std::uniform_int_distribution<int> cells(0, d - 1), steps(0, sizes - 2), ray(0, n - 1);
      std::normal_distribution<double> g;
      // The last step (s = 1) is the inside case, checked below.
      const int trials = t > 0.0 ? 4000 : d * d * (sizes - 1);
      // (thick rays: the random cells)
      for (int trial = 0; trial < trials; ++trial)
      {
        int u = cells(pick), v = cells(pick), k = steps(pick), r = ray(pick);
        if (t == 0.0)
        {
          u = trial % d;
          v = trial / d % d;
          k = trial / (d * d);
        }
        const double s = static_cast<double>(k) / (sizes - 1);
        double w[3];
        particleao::NearCoverDirectionOfBin(u, v, w);
        const std::uint32_t* cell = &table.Planes[4 * ((static_cast<size_t>(k) * d + v) * d + u)];
        if (k == 0)
        {
          Check((cell[0] | cell[1] | cell[2] | cell[3]) == 0u, "a point covers nothing", cell[0]);
          continue;
        }
        for (int p = 0; p < 4; ++p)
        {
          Check(n == 32 || (cell[p] >> n) == 0u, "bits beyond the rays", cell[p]);
        }
        if (t == 0.0)
        {
          for (int q = 0; q < n; ++q)
          {
            double c[3], axis[3] = { rays[3 * q], rays[3 * q + 1], rays[3 * q + 2] };
            Centre(w, s, c);
            for (int p = 0; p < 4; ++p)
            {
              mismatches += ((cell[p] >> q) & 1u) != (Hits(axis, c) ? 1u : 0u);
            }
          }
          continue;
        }
        int planes = 0;
        const double* ws[1] = { w };
        for (int p = 0; p < 4; ++p)
        {
          const bool bit = (cell[p] >> r) & 1u;
          planes += bit;
          const double quarter = ConeCover(&rays[3 * r], ws, &s, 1, t, p);
          const double threshold = 9.0 / 16.0;
          mismatches += (quarter > threshold + 0.15 && !bit) || (quarter < threshold - 0.15 && bit);
        }
        const double error = std::fabs(0.25 * planes - ConeCover(&rays[3 * r], ws, &s, 1, t));
        worst = std::fmax(worst, error);
        total += error;
        mismatches += error > 0.25 + 0.04;
      }
      Check(mismatches == 0, "cells whose quarters are not the ray's", mismatches);
      if (t > 0.0)
      {
        Check(total / trials < 0.06, "mean cover error", total / trials);
      }
      std::printf("%d rays, width %.3f: cover error largest %.3f, mean %.4f over %d cells\n", n,
        t, worst, total / trials, trials);
      if (t > 0.0)
      {
        // Unions: two spheres on opposite sides of ray q (their centres 0.9 of the ray's
        // width off its axis, at a random azimuth; angular radius 1.4 widths): each covers most
        // of the ray, both together all of it.
        double unionError = 0.0;
        const int pairs = 2000;
        for (int trial = 0; trial < pairs; ++trial)
        {
          const int q = ray(pick);
          const double width = std::atan(t);
          const int size = particleao::NearCoverSizeBin(std::sin(1.4 * width));
          const float* axis3 = &rays[3 * q];
          double side[3] = { g(pick), g(pick), g(pick) };
          const double along = side[0] * axis3[0] + side[1] * axis3[1] + side[2] * axis3[2];
          double l = 0.0;
          for (int a = 0; a < 3; ++a)
          {
            side[a] -= along * axis3[a];
            l += side[a] * side[a];
          }
          double w2[2][3], s2[2];
          int u2[2], v2[2], k2[2];
          for (int a = 0; a < 2; ++a)
          {
            double raw[3];
            for (int b = 0; b < 3; ++b)
            {
              raw[b] = std::cos(0.9 * width) * axis3[b] +
                (a == 0 ? 1.0 : -1.0) * std::sin(0.9 * width) * side[b] / std::sqrt(l);
            }
            particleao::NearCoverDirectionBin(raw, u2[a], v2[a]);
            particleao::NearCoverDirectionOfBin(u2[a], v2[a], w2[a]);
            k2[a] = size;
            s2[a] = static_cast<double>(size) / (sizes - 1);
          }
          int planes2 = 0;
          for (int p = 0; p < 4; ++p)
          {
            std::uint32_t bits = 0u;
            for (int a = 0; a < 2; ++a)
            {
              bits |= table.Planes[4 * ((static_cast<size_t>(k2[a]) * d + v2[a]) * d + u2[a]) + p];
            }
            planes2 += (bits >> q) & 1u;
          }
          const double* ws2[2] = { w2[0], w2[1] };
          unionError += std::fabs(0.25 * planes2 - ConeCover(&rays[3 * q], ws2, s2, 2, t));
        }
        Check(unionError / pairs < 0.08, "mean cover error of two spheres' union", unionError / pairs);
        std::printf("%d rays, width %.3f: two spheres' union, mean cover error %.4f over %d pairs\n",
          n, t, unionError / pairs, pairs);
      }
      // s = 1: the rays towards the sphere closed, the others open.
      for (int v = 0; v < d; ++v)
      {
        for (int u = 0; u < d; ++u)
        {
          double w[3];
          particleao::NearCoverDirectionOfBin(u, v, w);
          const std::uint32_t* cell =
            &table.Planes[4 * ((static_cast<size_t>(sizes - 1) * d + v) * d + u)];
          for (int r = 0; r < n; ++r)
          {
            const double c = rays[3 * r] * w[0] + rays[3 * r + 1] * w[1] + rays[3 * r + 2] * w[2];
            if (std::fabs(c) > 1e-6)
            {
              Check(((cell[3] >> r) & 1u) == (c > 0.0 ? 1u : 0u), "inside: half space closed", c);
              Check(cell[3] == cell[0], "inside: every plane alike", cell[3]);
            }
          }
        }
      }
    }
  }
  // The cells: each centre in its own cell, a random direction near its cell's centre (the
  // octahedral map's cells are at most ~1.6 x the mean cell's width across: 4 pi / d^2 sr).
  for (int v = 0; v < d; ++v)
  {
    for (int u = 0; u < d; ++u)
    {
      double w[3];
      int uu = -1, vv = -1;
      particleao::NearCoverDirectionOfBin(u, v, w);
      particleao::NearCoverDirectionBin(w, uu, vv);
      Check(uu == u && vv == v, "a cell's centre in its own cell", u + d * v);
    }
  }
  std::mt19937 rng(18);
  std::normal_distribution<double> g;
  double worst = 0.0;
  const double bound = 1.6 * std::sqrt(4.0 * 3.14159265358979 / (d * d));
  for (int i = 0; i < 200000; ++i)
  {
    double w[3] = { g(rng), g(rng), g(rng) };
    const double l = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (double& x : w)
    {
      x /= l;
    }
    int u, v;
    double c[3];
    particleao::NearCoverDirectionBin(w, u, v);
    particleao::NearCoverDirectionOfBin(u, v, c);
    const double angle = std::acos(std::fmin(1.0, w[0] * c[0] + w[1] * c[1] + w[2] * c[2]));
    worst = std::fmax(worst, angle);
  }
  Check(worst < bound, "a direction far from its cell's centre (radians)", worst);
  std::printf("largest angle from a cell's centre %.4f rad (bound %.4f)\n", worst, bound);
  for (int k = 0; k < sizes; ++k)
  {
    const double s = static_cast<double>(k) / (sizes - 1);
    Check(particleao::NearCoverSizeBin(s) == k, "a size step's own s", s);
    Check(particleao::NearCoverSizeBin(s + 0.49 / (sizes - 1)) == k, "the nearest step", s);
  }
  Check(particleao::NearCoverSizeBin(3.0) == sizes - 1, "s > 1 is the last step", 3.0);
  Check(particleao::NearCoverSizeBin(-1.0) == 0, "s < 0 is the first step", -1.0);
  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
