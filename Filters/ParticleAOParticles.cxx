#include "ParticleAOParticles.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <sstream>

namespace particleao
{

bool ExtractParticles(vtkPointSet* input, const char* radiusArray, double radius,
  const double* origin, ParticleSet& out, std::string& error)
{
  out = ParticleSet();
  vtkPoints* points = input ? input->GetPoints() : nullptr;
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  vtkDataArray* radii = (n > 0 && radiusArray && *radiusArray)
    ? input->GetPointData()->GetArray(radiusArray)
    : nullptr;
  if (radii && radii->GetNumberOfTuples() != n)
  {
    std::ostringstream s;
    s << "radius array '" << radiusArray << "' has " << radii->GetNumberOfTuples()
      << " values for " << n << " points";
    error = s.str();
    return false;
  }
  // Validate and bound in one pass (double precision).
  vtkIdType bad = 0, firstBad = -1;
  std::string firstWhy;
  double b[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double maxR = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double r = radii ? radii->GetComponent(i, 0) : radius;
    const bool finite = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    if (!finite || !std::isfinite(r) || r < 0.0)
    {
      if (bad++ == 0)
      {
        std::ostringstream s;
        s << "point " << i << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ") with radius "
          << r << (finite ? "" : " has a non-finite coordinate")
          << (finite && !(r >= 0.0) ? " has a radius that is negative or not finite" : "");
        firstWhy = s.str();
        firstBad = i;
      }
      continue;
    }
    maxR = std::max(maxR, r);
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = std::min(b[2 * a], p[a] - r);
      b[2 * a + 1] = std::max(b[2 * a + 1], p[a] + r);
    }
  }
  if (bad > 0)
  {
    std::ostringstream s;
    s << firstWhy << "; " << bad << " of " << n
      << " particles are invalid. Remove them first (e.g. vtkThreshold on the radius, or fix the "
         "file), or give a valid radius array.";
    error = s.str();
    (void)firstBad;
    return false;
  }
  out.Count = static_cast<std::size_t>(n);
  out.MaxRadius = maxR;
  if (n > 0)
  {
    std::copy(b, b + 6, out.Bounds);
  }
  for (int a = 0; a < 3; ++a)
  {
    out.Origin[a] = origin ? origin[a] : (n > 0 ? b[2 * a] : 0.0);
  }
  out.XYZR.resize(4 * out.Count);
  float* xyzr = out.XYZR.data();
  const double* o = out.Origin;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      xyzr[4 * i + 0] = static_cast<float>(p[0] - o[0]);
      xyzr[4 * i + 1] = static_cast<float>(p[1] - o[1]);
      xyzr[4 * i + 2] = static_cast<float>(p[2] - o[2]);
      xyzr[4 * i + 3] = static_cast<float>(radii ? radii->GetComponent(i, 0) : radius);
    }
  });
  return true;
}

}
