#include "ParticleAOConeSet.h"

#include <algorithm>
#include <cmath>

namespace particleao
{

ConeSet MakeConeSet(int count, double apertureDegrees)
{
  const double pi = 3.14159265358979323846;
  const int n = std::min(32, std::max(1, count));
  ConeSet set;
  double total = 0.0;
  std::vector<double> weights(n);
  for (int i = 0; i < n; ++i)
  {
    const double z = n == 1 ? 1.0 : 1.0 - (i + 0.5) / n;
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = i * pi * (3.0 - std::sqrt(5.0)); // golden angle
    set.Directions.push_back(static_cast<float>(s * std::cos(phi)));
    set.Directions.push_back(static_cast<float>(s * std::sin(phi)));
    set.Directions.push_back(static_cast<float>(z));
    weights[i] = z;
    total += z;
  }
  for (double w : weights)
  {
    set.Weights.push_back(static_cast<float>(w / total));
  }
  const double automatic = 2.0 * std::acos(1.0 - 1.0 / n) * 180.0 / pi;
  set.ApertureDegrees = std::min(160.0, apertureDegrees > 0.0 ? apertureDegrees : automatic);
  return set;
}

void AddNearRays(ConeSet& set, int count)
{
  const double pi = 3.14159265358979323846;
  const int n = std::min(32, std::max(0, count));
  const int cones = static_cast<int>(set.Weights.size());
  set.NearDirections.clear();
  set.ConeRays.assign(cones, 0);
  for (int k = 0; k < n; ++k)
  {
    const double radius = std::sqrt((k + 0.5) / n);
    const double phi = k * pi * (3.0 - std::sqrt(5.0));
    const double d[3] = { radius * std::cos(phi), radius * std::sin(phi),
      std::sqrt(std::max(0.0, 1.0 - radius * radius)) };
    int best = 0;
    double bestDot = -2.0;
    for (int i = 0; i < cones; ++i)
    {
      const float* c = &set.Directions[3 * i];
      const double dot = d[0] * c[0] + d[1] * c[1] + d[2] * c[2];
      if (dot > bestDot)
      {
        bestDot = dot;
        best = i;
      }
    }
    for (double v : d)
    {
      set.NearDirections.push_back(static_cast<float>(v));
    }
    set.ConeRays[best] |= static_cast<int>(1u << k);
  }
}

}
