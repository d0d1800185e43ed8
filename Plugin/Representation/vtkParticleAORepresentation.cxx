#include "vtkParticleAORepresentation.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "ParticleAOParticleExchange.h"
#include "ParticleAOParticles.h"
#include "ParticleAOSceneGPU.h"
#include "ParticleAOVoxelGrid.h"
#include "vtkCommunicator.h"
#include "vtkParticleAOMapper.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkProperty.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkParticleAORepresentation);

namespace
{
// The leaves of `data` (itself when it is not composite) that are vtkPolyData with points.
std::vector<vtkPolyData*> PolyDataLeaves(vtkDataObject* data)
{
  std::vector<vtkPolyData*> leaves;
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    if (poly->GetNumberOfPoints() > 0)
    {
      leaves.push_back(poly);
    }
  }
  else if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    it->SkipEmptyNodesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      if (poly && poly->GetNumberOfPoints() > 0)
      {
        leaves.push_back(poly);
      }
    }
  }
  return leaves;
}

// `poly` itself when it has vertex cells, else a shallow copy with one vertex per point (the
// mapper draws the points of vertex cells only).
vtkSmartPointer<vtkPolyData> WithVertices(vtkPolyData* poly)
{
  if (poly->GetNumberOfVerts() > 0)
  {
    return poly;
  }
  const vtkIdType n = poly->GetNumberOfPoints();
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(poly);
  copy->SetVerts(verts);
  return copy;
}

// More than one MPI rank?
bool Parallel()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && c->GetNumberOfProcesses() > 1;
}

// Largest radius of the particles of all leaves of `data` (particleao::LargestRadius of each);
// the constant when there are none.
double LargestRadius(vtkDataObject* data, const std::string& name, double radius)
{
  double largest = 0.0;
  bool any = false;
  for (vtkPolyData* poly : PolyDataLeaves(data))
  {
    const double r = particleao::LargestRadius(poly, name.c_str(), radius);
    largest = any ? std::max(largest, r) : r;
    any = true;
  }
  return any ? largest : radius;
}
}

//------------------------------------------------------------------------------
// Takes the place of vtkGeometryRepresentation's MultiBlockMaker (the superclass's last stage,
// whose output is what the view delivers and the mapper draws): the geometry filter's output as
// one vtkPolyData with vertex cells (see the class description) instead of a multiblock.
class vtkParticleAORepresentationParticles : public vtkPolyDataAlgorithm
{
public:
  static vtkParticleAORepresentationParticles* New();
  vtkTypeMacro(vtkParticleAORepresentationParticles, vtkPolyDataAlgorithm);
  vtkParticleAORepresentation* Owner = nullptr; // owns this algorithm

protected:
  int FillInputPortInformation(int, vtkInformation* info) override
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
    return 1;
  }

  int RequestData(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    std::vector<vtkSmartPointer<vtkPolyData>> parts;
    for (vtkPolyData* poly : PolyDataLeaves(input))
    {
      parts.push_back(WithVertices(poly));
    }
    if (parts.empty())
    {
      output->Initialize();
    }
    else if (parts.size() == 1)
    {
      output->ShallowCopy(parts[0]);
    }
    else
    {
      vtkNew<vtkAppendPolyData> append;
      for (const auto& part : parts)
      {
        append->AddInputData(part);
      }
      append->Update();
      output->ShallowCopy(append->GetOutput());
    }
    if (this->Owner)
    {
      this->Owner->UpdateAOScene(output);
    }
    return 1;
  }
};
vtkStandardNewMacro(vtkParticleAORepresentationParticles);

//------------------------------------------------------------------------------
vtkParticleAORepresentation::vtkParticleAORepresentation()
{
  // The superclasses made composite polydata mappers and a multiblock maker; draw one
  // vtkPolyData with the AO mapper instead, connected (actor, selection) as theirs were.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  vtkParticleAOMapper* mapper = vtkParticleAOMapper::New();
  mapper->SetProcessIdArrayName("vtkProcessId");
  this->Mapper = mapper;
  this->LODMapper = vtkParticleAOMapper::New();
  this->SetArrayIdNames(nullptr, nullptr);
  this->MultiBlockMaker->Delete();
  auto* particles = vtkParticleAORepresentationParticles::New();
  particles->Owner = this;
  this->MultiBlockMaker = particles;
  this->MultiBlockMaker->AddObserver(vtkCommand::ProgressEvent, this,
    &vtkParticleAORepresentation::HandleGeometryRepresentationProgress);
  this->SetupDefaults();
  this->SuppressLOD = true;
  this->SetInterpolateScalarsBeforeMapping(0);
}

//------------------------------------------------------------------------------
vtkParticleAORepresentation::~vtkParticleAORepresentation() = default;

//------------------------------------------------------------------------------
vtkParticleAOMapper* vtkParticleAORepresentation::GetAOMapper()
{
  return static_cast<vtkParticleAOMapper*>(this->Mapper);
}

namespace
{
// Whether the view is between PrepareForScreenshot and CleanupAfterScreenshot. ParaView 5.11
// declares the getter protected; a member pointer taken through a subclass reads it without
// touching the view's state.
struct ScreenshotFlag : vtkPVView
{
  static bool Of(vtkPVView* view) { return (view->*(&ScreenshotFlag::GetInCaptureScreenshot))(); }
};
bool InCaptureScreenshot(vtkPVView* view)
{
  return ScreenshotFlag::Of(view);
}

std::array<vtkParticleAOMapper*, 2> Both(vtkMapper* mapper, vtkMapper* lod)
{
  return { { static_cast<vtkParticleAOMapper*>(mapper), static_cast<vtkParticleAOMapper*>(lod) } };
}

// One setting given to both mappers, the full one and the LOD one.
template <typename C, typename T, typename V>
void OnBoth(vtkMapper* mapper, vtkMapper* lod, void (C::*set)(T), V value)
{
  for (vtkParticleAOMapper* m : Both(mapper, lod))
  {
    (m->*set)(static_cast<T>(value));
  }
}
}

// A setting that only the mappers hold: forwarded to both.
#define vtkParticleAOForwardMacro(name, type)                                                    \
  void vtkParticleAORepresentation::Set##name(type value)                                       \
  {                                                                                              \
    OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::Set##name, value);               \
  }

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::SelectRadiusArray(int, int, int, int, const char* name)
{
  this->SetRadiusArrayName(name);
}

void vtkParticleAORepresentation::SetRadiusArrayName(const char* name)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetRadiusArrayName, name ? name : "");
  this->MarkModified(); // the view's bounds include the radii
}

void vtkParticleAORepresentation::SetParticleRadius(double radius)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetRadius, std::max(radius, 0.0));
  this->MarkModified();
}

void vtkParticleAORepresentation::SetAOMode(int mode)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetAOMode, mode);
  this->AOReachChanged();
}

void vtkParticleAORepresentation::SetAORadius(double radius)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetAORadius, radius);
  this->AOReachChanged();
}

void vtkParticleAORepresentation::SetNumberOfCones(int cones)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetNumberOfCones, cones);
  this->AOReachChanged();
}

void vtkParticleAORepresentation::SetConeAperture(double degrees)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetConeAperture, degrees);
  this->AOReachChanged();
}

vtkParticleAOForwardMacro(ConeLevelBias, double)

void vtkParticleAORepresentation::SetConePyramid(int kind)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetConePyramid, kind);
  this->AOReachChanged(); // under MPI Automatic's union fraction is summed over the ranks then
}

vtkParticleAOForwardMacro(NearFieldRays, int)
vtkParticleAOForwardMacro(SurfaceCacheResolution, int)
vtkParticleAOForwardMacro(SurfaceCacheInteractiveTexels, int)

void vtkParticleAORepresentation::SetSurfaceCacheMemory(int mebibytes)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetSurfaceCacheMaxMemoryInBytes,
    static_cast<vtkIdType>(std::max(mebibytes, 0)) << 20);
}
vtkParticleAOForwardMacro(NearFieldLength, double)

void vtkParticleAORepresentation::SetVoxelResolution(int resolution)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetVoxelResolution, resolution);
  this->AOReachChanged();
}

vtkParticleAOForwardMacro(RaysPerFrame, int)
vtkParticleAOForwardMacro(TotalRays, int)
vtkParticleAOForwardMacro(AOOnly, bool)

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::AOReachChanged()
{
  if (Parallel())
  {
    this->MarkModified(); // the ghost particles are chosen by the reach: exchange them again
  }
}

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::UpdateAOScene(vtkPolyData* local)
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  if (!c || c->GetNumberOfProcesses() <= 1)
  {
    for (vtkParticleAOMapper* m : Both(this->Mapper, this->LODMapper))
    {
      m->ClearAOScene();
    }
    return;
  }
  // The figures of all ranks' particles, then the others' particles within reach of ours.
  vtkParticleAOMapper* mapper = this->GetAOMapper();
  const std::string name = mapper->GetRadiusArrayName() ? mapper->GetRadiusArrayName() : "";
  vtkDataArray* radii = name.empty() ? nullptr : local->GetPointData()->GetArray(name.c_str());
  particleao::ParticleSet mine;
  particleao::GlobalParticles all;
  std::string error;
  if (!particleao::ReduceLocalParticles(c, local, radii, mapper->GetRadius(), mine, all, error))
  {
    // The mapper reports invalid particles itself; without the global scene, each rank's AO
    // would see only its own particles.
    for (vtkParticleAOMapper* m : Both(this->Mapper, this->LODMapper))
    {
      m->ClearAOScene();
    }
    return;
  }
  particleao::Box region;
  std::copy(mine.Bounds, mine.Bounds + 6, region.begin()); // empty when this rank has none
  const double reach = mine.Count > 0
    ? mapper->GetAOReach(all.SphereBounds, all.MaxRadius) + all.MaxRadius
    : 0.0;
  vtkIdType ghosts = 0;
  vtkSmartPointer<vtkPolyData> occluders = particleao::ParticlesWithinReach(
    c, local, radii, mapper->GetRadius(), region, reach, ghosts);
  // Automatic's union fraction, of all ranks' particles, so that every rank reads the same kind
  // of pyramid as one process would (each rank's occluders alone would choose by its piece: a
  // packing on one rank and a molecule on another would differ). Each rank counts the clamped
  // density of one slab of the global grid, with all ranks' particles that reach it, and its
  // own particles' volumes; the sums over the ranks are the whole scene's.
  double unionFraction = -1.0;
  if (mapper->GetAOMode() == vtkParticleAOMapper::CONE_TRACED &&
    mapper->GetConePyramid() == vtkParticleAOMapper::AUTOMATIC)
  {
    const particleao::VoxelGridLayout grid =
      particleao::ComputeVoxelGrid(all.SphereBounds, mapper->GetVoxelResolution());
    const int ranks = c->GetNumberOfProcesses(), rank = c->GetLocalProcessId();
    const int z[2] = { grid.Dims[2] * rank / ranks, grid.Dims[2] * (rank + 1) / ranks };
    const double h = grid.Spacing;
    particleao::Box slab = { grid.Origin[0], grid.Origin[0] + grid.Dims[0] * h, grid.Origin[1],
      grid.Origin[1] + grid.Dims[1] * h, grid.Origin[2] + z[0] * h, grid.Origin[2] + z[1] * h };
    if (z[0] >= z[1])
    {
      slab = { 0, -1, 0, -1, 0, -1 }; // more ranks than slices: this one counts none
    }
    vtkIdType fromOthers = 0;
    vtkSmartPointer<vtkPolyData> counted = particleao::ParticlesWithinReach(
      c, local, radii, mapper->GetRadius(), slab, all.MaxRadius, fromOthers);
    double volumes[3] = { 0.0, 0.0, 0.0 }, sums[3] = { 0.0, 0.0, 0.0 };
    std::string volumeError;
    const bool ok = particleao::SceneGPU::UnionVolumes(local, counted, radii ? name.c_str() : "",
      mapper->GetRadius(), all.SphereBounds, mapper->GetVoxelResolution(), z, volumes[0],
      volumes[1], volumeError);
    volumes[2] = ok ? 0.0 : 1.0; // every rank takes part in the sum, valid or not
    c->AllReduce(volumes, sums, 3, vtkCommunicator::SUM_OP);
    if (sums[2] == 0.0)
    {
      unionFraction = sums[1] > 0.0 ? sums[0] / sums[1] : 1.0;
    }
  }
  for (vtkParticleAOMapper* m : Both(this->Mapper, this->LODMapper))
  {
    m->SetAOScene(occluders, all.SphereBounds, all.MaxRadius, unionFraction);
  }
}

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::SetSuppressLOD(bool)
{
  this->SuppressLOD = true;
}

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::SetInterpolateScalarsBeforeMapping(int)
{
  OnBoth(this->Mapper, this->LODMapper, &vtkParticleAOMapper::SetInterpolateScalarsBeforeMapping, 0);
}

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::SetArrayIdNames(const char* pointArray, const char* cellArray)
{
  // The superclass assumes a vtkCompositePolyDataMapper2.
  for (vtkParticleAOMapper* m : Both(this->Mapper, this->LODMapper))
  {
    m->SetPointIdArrayName(pointArray ? pointArray : "vtkOriginalPointIds");
    m->SetCellIdArrayName(cellArray ? cellArray : "vtkOriginalCellIds");
  }
}

//------------------------------------------------------------------------------
int vtkParticleAORepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // The superclass reported the points' bounds; the spheres reach one radius further.
    double bounds[6];
    std::copy(this->VisibleDataBounds, this->VisibleDataBounds + 6, bounds);
    if (vtkMath::AreBoundsInitialized(bounds))
    {
      vtkParticleAOMapper* m = this->GetAOMapper();
      const double r = LargestRadius(this->GetRenderedDataObject(0),
        m->GetRadiusArrayName() ? m->GetRadiusArrayName() : "", m->GetRadius());
      for (int i = 0; i < 3; ++i)
      {
        bounds[2 * i] -= r;
        bounds[2 * i + 1] += r;
      }
      vtkNew<vtkMatrix4x4> matrix;
      this->Actor->GetMatrix(matrix);
      vtkPVRenderView::SetGeometryBounds(inInfo, this, bounds, matrix);
    }
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // A screenshot is one render (at another size than the view's, a new estimate): RayCast
    // then adds every ray up to TotalRays in it, so the saved image is the converged one.
    vtkPVView* view = vtkPVView::SafeDownCast(this->GetView());
    const bool capture = view && InCaptureScreenshot(view);
    for (vtkParticleAOMapper* m : Both(this->Mapper, this->LODMapper))
    {
      m->SetConvergeInOneRender(capture);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::UpdateColoringParameters()
{
  this->Superclass::UpdateColoringParameters();
  // Impostors are screen-aligned quads of either winding and have no back faces.
  this->BackfaceActor->SetVisibility(0);
  this->Property->SetBackfaceCulling(0);
  this->Property->SetFrontfaceCulling(0);
}

//------------------------------------------------------------------------------
void vtkParticleAORepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AOMapper:\n";
  this->GetAOMapper()->PrintSelf(os, indent.GetNextIndent());
}
