#include "ParticleAOParticles.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace particleao
{

namespace
{
// Reads component 0 of tuple i of a float or double AOS array without a virtual call, else
// through vtkDataArray. `Stride` is the number of components.
struct Reader
{
  const float* F = nullptr;
  const double* D = nullptr;
  vtkDataArray* Generic = nullptr;
  int Stride = 1;
  double Constant = 0.0;

  Reader(vtkDataArray* array, double constant)
    : Constant(constant)
  {
    if (!array)
    {
      return;
    }
    this->Stride = array->GetNumberOfComponents();
    if (auto* f = vtkFloatArray::FastDownCast(array))
    {
      this->F = f->GetPointer(0);
    }
    else if (auto* d = vtkDoubleArray::FastDownCast(array))
    {
      this->D = d->GetPointer(0);
    }
    else
    {
      this->Generic = array;
    }
  }
  double operator()(vtkIdType i, int component = 0) const
  {
    const vtkIdType k = i * this->Stride + component;
    return this->F ? double(this->F[k])
      : this->D    ? this->D[k]
      : this->Generic ? this->Generic->GetComponent(i, component)
                      : this->Constant;
  }
};

// Per-thread partial results of the validation pass.
struct Partial
{
  double Bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double MaxRadius = 0.0;
  vtkIdType Bad = 0;
  vtkIdType FirstBad = std::numeric_limits<vtkIdType>::max();
};
}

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
  const Reader xyz(n > 0 ? points->GetData() : nullptr, 0.0);
  const Reader r(radii, radius);

  // Pass 1 (parallel): validate, bound the spheres, find the largest radius.
  vtkSMPThreadLocal<Partial> partials;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    Partial& part = partials.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double p[3] = { xyz(i, 0), xyz(i, 1), xyz(i, 2) };
      const double ri = r(i);
      if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) &&
            std::isfinite(ri) && ri >= 0.0))
      {
        part.Bad++;
        part.FirstBad = std::min(part.FirstBad, i);
        continue;
      }
      part.MaxRadius = std::max(part.MaxRadius, ri);
      for (int a = 0; a < 3; ++a)
      {
        part.Bounds[2 * a] = std::min(part.Bounds[2 * a], p[a] - ri);
        part.Bounds[2 * a + 1] = std::max(part.Bounds[2 * a + 1], p[a] + ri);
      }
    }
  });
  Partial all;
  for (const Partial& part : partials)
  {
    all.Bad += part.Bad;
    all.FirstBad = std::min(all.FirstBad, part.FirstBad);
    all.MaxRadius = std::max(all.MaxRadius, part.MaxRadius);
    for (int a = 0; a < 3; ++a)
    {
      all.Bounds[2 * a] = std::min(all.Bounds[2 * a], part.Bounds[2 * a]);
      all.Bounds[2 * a + 1] = std::max(all.Bounds[2 * a + 1], part.Bounds[2 * a + 1]);
    }
  }
  if (all.Bad > 0)
  {
    const vtkIdType i = all.FirstBad;
    const double p[3] = { xyz(i, 0), xyz(i, 1), xyz(i, 2) };
    const double ri = r(i);
    const bool finite = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    std::ostringstream s;
    s << "point " << i << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ") with radius " << ri
      << (finite ? " has a radius that is negative or not finite" : " has a non-finite coordinate")
      << "; " << all.Bad << " of " << n
      << " particles are invalid. Remove them first (e.g. vtkThreshold on the radius, or fix the "
         "file), or give a valid radius array.";
    error = s.str();
    return false;
  }
  out.Count = static_cast<std::size_t>(n);
  out.MaxRadius = all.MaxRadius;
  if (n > 0)
  {
    std::copy(all.Bounds, all.Bounds + 6, out.Bounds);
  }
  for (int a = 0; a < 3; ++a)
  {
    out.Origin[a] = origin ? origin[a] : (n > 0 ? all.Bounds[2 * a] : 0.0);
  }

  // Pass 2 (parallel): float32 (x, y, z, r) relative to the origin, subtracted in double.
  out.XYZR.resize(4 * out.Count);
  float* dst = out.XYZR.data();
  const double* o = out.Origin;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      dst[4 * i + 0] = static_cast<float>(xyz(i, 0) - o[0]);
      dst[4 * i + 1] = static_cast<float>(xyz(i, 1) - o[1]);
      dst[4 * i + 2] = static_cast<float>(xyz(i, 2) - o[2]);
      dst[4 * i + 3] = static_cast<float>(r(i));
    }
  });
  return true;
}

double LargestRadius(vtkPointSet* input, const char* radiusArray, double radius)
{
  vtkDataArray* radii = input && radiusArray && *radiusArray
    ? input->GetPointData()->GetArray(radiusArray)
    : nullptr;
  if (!radii || radii->GetNumberOfTuples() == 0)
  {
    return radius;
  }
  double range[2];
  radii->GetRange(range, 0);
  return range[1];
}

}
