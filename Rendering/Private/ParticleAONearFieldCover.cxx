#include "ParticleAONearFieldCover.h"

#include <algorithm>
#include <cmath>

namespace particleao
{

namespace
{
// The area of the intersection of two discs of radii a, b whose centres are c apart.
double Lens(double a, double b, double c)
{
  const double pi = 3.14159265358979323846;
  if (c >= a + b)
  {
    return 0.0;
  }
  if (c <= std::fabs(a - b))
  {
    const double m = std::min(a, b);
    return pi * m * m;
  }
  const double ca = std::min(1.0, std::max(-1.0, (c * c + a * a - b * b) / (2.0 * c * a)));
  const double cb = std::min(1.0, std::max(-1.0, (c * c + b * b - a * a) / (2.0 * c * b)));
  const double k = (-c + a + b) * (c + a - b) * (c - a + b) * (c + a + b);
  return a * a * std::acos(ca) + b * b * std::acos(cb) - 0.5 * std::sqrt(std::max(0.0, k));
}
}

double NearRayCover(const float ray[3], const double w[3], double s, double tanHalfWidth)
{
  const double c = std::min(1.0, std::max(-1.0, ray[0] * w[0] + ray[1] * w[1] + ray[2] * w[2]));
  if (s >= 1.0)
  {
    return c > 0.0 ? 1.0 : 0.0; // the point inside the sphere: the half space towards it
  }
  const double angle = std::acos(c);       // from the ray to the sphere's centre
  const double radius = std::asin(s);      // the sphere's angular radius
  if (tanHalfWidth <= 0.0)
  {
    return angle < radius ? 1.0 : 0.0; // a binary ray
  }
  const double pi = 3.14159265358979323846;
  const double width = std::atan(tanHalfWidth);
  return std::min(1.0, Lens(width, radius, angle) / (pi * width * width));
}

void NearCoverDirectionBin(const double w[3], int& u, int& v)
{
  const int n = NearCoverTable::DirectionBins;
  const double l1 = std::fabs(w[0]) + std::fabs(w[1]) + std::fabs(w[2]);
  double x = w[0] / l1;
  double y = w[1] / l1;
  if (w[2] < 0.0)
  {
    const double fx = (1.0 - std::fabs(y)) * (x >= 0.0 ? 1.0 : -1.0);
    const double fy = (1.0 - std::fabs(x)) * (y >= 0.0 ? 1.0 : -1.0);
    x = fx;
    y = fy;
  }
  u = std::min(n - 1, std::max(0, static_cast<int>((x * 0.5 + 0.5) * n)));
  v = std::min(n - 1, std::max(0, static_cast<int>((y * 0.5 + 0.5) * n)));
}

void NearCoverDirectionOfBin(int u, int v, double w[3])
{
  const int n = NearCoverTable::DirectionBins;
  double x = (u + 0.5) / n * 2.0 - 1.0;
  double y = (v + 0.5) / n * 2.0 - 1.0;
  const double z = 1.0 - std::fabs(x) - std::fabs(y);
  if (z < 0.0)
  {
    const double fx = (1.0 - std::fabs(y)) * (x >= 0.0 ? 1.0 : -1.0);
    const double fy = (1.0 - std::fabs(x)) * (y >= 0.0 ? 1.0 : -1.0);
    x = fx;
    y = fy;
  }
  const double l = std::sqrt(x * x + y * y + z * z);
  w[0] = x / l;
  w[1] = y / l;
  w[2] = z / l;
}

int NearCoverSizeBin(double s)
{
  const int n = NearCoverTable::SizeBins;
  return std::min(n - 1, std::max(0, static_cast<int>(std::min(1.0, s) * (n - 1) + 0.5)));
}

NearCoverTable MakeNearCoverTable(const std::vector<float>& rays, double tanHalfWidth)
{
  NearCoverTable table;
  const int d = NearCoverTable::DirectionBins;
  const int sizes = NearCoverTable::SizeBins;
  const int levels = NearCoverTable::Levels;
  const int count = std::min(32, static_cast<int>(rays.size() / 3));
  table.Planes.assign(static_cast<size_t>(d) * d * sizes * levels, 0u);
  const double width = tanHalfWidth > 0.0 ? std::atan(tanHalfWidth) : 0.0;
  for (int k = 0; k < sizes; ++k)
  {
    const double s = static_cast<double>(k) / (sizes - 1);
    // Rays farther than (radius + width) from w are not covered, those within (radius - width)
    // wholly: only the rest need the lens.
    const double radius = std::asin(std::min(1.0, s));
    const double pi = 3.14159265358979323846;
    const double none = radius + width >= pi ? -2.0 : std::cos(radius + width);
    const double all = radius > width ? std::cos(radius - width) : 2.0;
    for (int v = 0; v < d; ++v)
    {
      for (int u = 0; u < d; ++u)
      {
        double w[3];
        NearCoverDirectionOfBin(u, v, w);
        std::uint32_t* cell = &table.Planes[levels * ((static_cast<size_t>(k) * d + v) * d + u)];
        for (int r = 0; r < count; ++r)
        {
          const double c = rays[3 * r] * w[0] + rays[3 * r + 1] * w[1] + rays[3 * r + 2] * w[2];
          if (s < 1.0 && c <= none)
          {
            continue;
          }
          const double cover =
            s < 1.0 && c > all ? 1.0 : NearRayCover(&rays[3 * r], w, s, tanHalfWidth);
          for (int p = 0; p < levels; ++p)
          {
            if (cover >= (p + 0.5) / levels)
            {
              cell[p] |= 1u << r;
            }
          }
        }
      }
    }
  }
  return table;
}

}
