#include "ParticleAONearFieldCover.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace particleao
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The sample directions of one thick ray: NearCoverTable::SectorSamples per quarter of its disc
// (4 rings of equal area x 4 azimuths within the quarter, the rings staggered), each unit.
std::vector<double> SectorSamples(const float ray[3], double width)
{
  const int m = NearCoverTable::SectorSamples;
  const double d[3] = { ray[0], ray[1], ray[2] };
  double e1[3] = { 0.0, 0.0, 0.0 };
  e1[std::fabs(d[0]) < 0.6 ? 0 : 1] = 1.0;
  const double k = e1[0] * d[0] + e1[1] * d[1] + e1[2] * d[2];
  double l = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    e1[a] -= k * d[a];
    l += e1[a] * e1[a];
  }
  for (double& x : e1)
  {
    x /= std::sqrt(l);
  }
  const double e2[3] = { d[1] * e1[2] - d[2] * e1[1], d[2] * e1[0] - d[0] * e1[2],
    d[0] * e1[1] - d[1] * e1[0] };
  std::vector<double> samples;
  for (int sector = 0; sector < NearCoverTable::Levels; ++sector)
  {
    for (int j = 0; j < m; ++j)
    {
      const int ring = j / 4;
      const double off = std::tan(std::sqrt((ring + 0.5) / (m / 4)) * width);
      const double phi = (sector + (j % 4 + 0.25 + 0.5 * (ring % 2)) / 4.0) * 0.5 * Pi;
      double v[3], n2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        v[a] = d[a] + off * (std::cos(phi) * e1[a] + std::sin(phi) * e2[a]);
        n2 += v[a] * v[a];
      }
      for (double x : v)
      {
        samples.push_back(x / std::sqrt(n2));
      }
    }
  }
  return samples;
}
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
  const int m = NearCoverTable::SectorSamples;
  const int count = std::min(32, static_cast<int>(rays.size() / 3));
  table.Planes.assign(static_cast<size_t>(d) * d * sizes * levels, 0u);
  const double width = tanHalfWidth > 0.0 ? std::atan(tanHalfWidth) : 0.0;
  std::vector<std::vector<double>> samples;
  for (int r = 0; r < count; ++r)
  {
    samples.push_back(SectorSamples(&rays[3 * r], width));
  }
  for (int k = 0; k < sizes; ++k)
  {
    const double s = static_cast<double>(k) / (sizes - 1);
    // Rays farther than (radius + width) from w are not covered, those within (radius - width)
    // wholly: only the rest need their samples.
    const double radius = std::asin(std::min(1.0, s));
    const double cosRadius = std::cos(radius);
    const bool inside = s >= 1.0; // the half space towards w
    const bool binary = width <= 0.0;
    const double none = radius + width >= Pi ? -2.0 : std::cos(radius + width);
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
          if (inside || binary || c > all)
          {
            const bool hit = inside ? c > 0.0 : (binary ? c > cosRadius : true);
            for (int p = 0; p < levels && hit; ++p)
            {
              cell[p] |= 1u << r;
            }
            continue;
          }
          if (c <= none)
          {
            continue;
          }
          for (int p = 0; p < levels; ++p)
          {
            int hits = 0;
            for (int j = 0; j < m; ++j)
            {
              const double* q = &samples[r][3 * (m * p + j)];
              hits += q[0] * w[0] + q[1] * w[1] + q[2] * w[2] > cosRadius;
            }
            if (hits >= NearCoverTable::SectorThreshold)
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
