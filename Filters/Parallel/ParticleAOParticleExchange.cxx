#include "ParticleAOParticleExchange.h"

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>

namespace particleao
{

bool AllRanksOK(vtkMultiProcessController* controller, bool ok)
{
  int mine = ok ? 1 : 0, all = mine;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

bool ReduceParticles(vtkMultiProcessController* controller, bool ok, const double sphereBounds[6],
  double maxRadius, vtkIdType count, GlobalParticles& all)
{
  // One reduction: -min so that MAX_OP gives both ends of every axis (and ok as min via -ok).
  double mine[9], reduced[9];
  const bool empty = !(sphereBounds[0] <= sphereBounds[1]) || count == 0;
  for (int a = 0; a < 3; ++a)
  {
    mine[2 * a] = empty ? -VTK_DOUBLE_MAX : -sphereBounds[2 * a];
    mine[2 * a + 1] = empty ? -VTK_DOUBLE_MAX : sphereBounds[2 * a + 1];
  }
  mine[6] = maxRadius;
  mine[7] = ok ? -1.0 : 0.0; // max of -ok: 0 when any rank failed
  mine[8] = 0.0;
  controller->AllReduce(mine, reduced, 9, vtkCommunicator::MAX_OP);
  vtkIdType total = 0;
  controller->AllReduce(&count, &total, 1, vtkCommunicator::SUM_OP);
  for (int a = 0; a < 3; ++a)
  {
    all.SphereBounds[2 * a] = -reduced[2 * a];
    all.SphereBounds[2 * a + 1] = reduced[2 * a + 1];
  }
  if (total == 0)
  {
    std::fill(all.SphereBounds, all.SphereBounds + 6, 0.0);
    all.SphereBounds[1] = all.SphereBounds[3] = all.SphereBounds[5] = -1.0;
  }
  all.MaxRadius = reduced[6];
  all.Count = total;
  return reduced[7] < 0.0;
}

std::vector<Box> GatherBoxes(vtkMultiProcessController* controller, const Box& mine)
{
  const int n = controller->GetNumberOfProcesses();
  std::vector<double> all(6 * std::size_t(n));
  controller->AllGather(mine.data(), all.data(), 6);
  std::vector<Box> boxes(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r)
  {
    std::copy(all.begin() + 6 * r, all.begin() + 6 * (r + 1), boxes[r].begin());
  }
  return boxes;
}

vtkSmartPointer<vtkPolyData> ExchangeParticles(vtkMultiProcessController* controller,
  vtkPointSet* local, vtkDataArray* radii, double radius, const std::vector<Box>& boxes,
  vtkIdType& fromOthers)
{
  const int n = controller->GetNumberOfProcesses();
  const int me = controller->GetLocalProcessId();
  const vtkIdType count = local ? local->GetNumberOfPoints() : 0;

  // (x, y, z, r) of this rank's particles for each destination. Only the boxes that meet this
  // rank's points are tested (a few neighbours for spatially decomposed data, not all P).
  std::vector<std::vector<double>> outgoing(static_cast<std::size_t>(n));
  std::vector<int> candidates;
  if (count > 0)
  {
    double pb[6];
    local->GetPoints()->GetBounds(pb);
    for (int d = 0; d < n; ++d)
    {
      const Box& b = boxes[d];
      if (b[0] <= pb[1] && b[1] >= pb[0] && b[2] <= pb[3] && b[3] >= pb[2] && b[4] <= pb[5] && b[5] >= pb[4])
      {
        candidates.push_back(d);
      }
    }
  }
  fromOthers = 0;
  for (vtkIdType i = 0; i < count && !candidates.empty(); ++i)
  {
    double p[3];
    local->GetPoint(i, p);
    const double r = radii ? radii->GetComponent(i, 0) : radius;
    for (int d : candidates)
    {
      const Box& b = boxes[d];
      if (p[0] >= b[0] && p[0] <= b[1] && p[1] >= b[2] && p[1] <= b[3] && p[2] >= b[4] && p[2] <= b[5])
      {
        outgoing[d].insert(outgoing[d].end(), { p[0], p[1], p[2], r });
      }
    }
  }

  // One gather per destination rank: first how much each rank sends it (a gather of one count,
  // so no rank holds more than P counts), then the particles.
  std::vector<double> incoming;
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(n)), offsets(static_cast<std::size_t>(n));
  for (int d = 0; d < n; ++d)
  {
    vtkIdType count = static_cast<vtkIdType>(outgoing[d].size());
    controller->Gather(&count, lengths.data(), 1, d);
    vtkIdType total = 0;
    for (int s = 0; s < n && d == me; ++s)
    {
      offsets[s] = total;
      total += lengths[s];
    }
    std::vector<double> received(d == me ? static_cast<std::size_t>(total) : 0);
    controller->GatherV(outgoing[d].data(), d == me ? received.data() : nullptr, count,
      lengths.data(), offsets.data(), d);
    if (d == me)
    {
      incoming.swap(received);
      fromOthers = (total - lengths[me]) / 4;
    }
  }

  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType m = static_cast<vtkIdType>(incoming.size() / 4);
  points->SetNumberOfPoints(m);
  vtkNew<vtkDoubleArray> r;
  r->SetName(radii && radii->GetName() ? radii->GetName() : "radius");
  r->SetNumberOfValues(m);
  for (vtkIdType i = 0; i < m; ++i)
  {
    points->SetPoint(i, &incoming[4 * std::size_t(i)]);
    r->SetValue(i, incoming[4 * std::size_t(i) + 3]);
  }
  out->SetPoints(points);
  out->GetPointData()->AddArray(r);
  return out;
}


bool ReduceLocalParticles(vtkMultiProcessController* c, vtkPointSet* local, vtkDataArray* radii,
  double radius, ParticleSet& mine, GlobalParticles& all, std::string& error)
{
  error.clear();
  const bool ok = local &&
    ExtractParticles(local, radii && radii->GetName() ? radii->GetName() : "", radius, nullptr, mine,
      error);
  return ReduceParticles(c, ok, mine.Bounds, mine.MaxRadius, ok ? vtkIdType(mine.Count) : 0, all);
}

vtkSmartPointer<vtkPolyData> ParticlesWithinReach(vtkMultiProcessController* c, vtkPointSet* local,
  vtkDataArray* radii, double radius, const Box& region, double reach, vtkIdType& fromOthers)
{
  Box box = { 0, -1, 0, -1, 0, -1 };
  if (region[0] <= region[1] && region[2] <= region[3] && region[4] <= region[5])
  {
    for (int a = 0; a < 6; ++a)
    {
      box[a] = region[a] + (a % 2 ? reach : -reach);
    }
  }
  return ExchangeParticles(c, local, radii, radius, GatherBoxes(c, box), fromOthers);
}

}
