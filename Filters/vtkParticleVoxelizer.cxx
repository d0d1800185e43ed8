#include "vtkParticleVoxelizer.h"

#include "ParticleAOAutoChoice.h"
#include "ParticleAOOctantVolume.h"
#include "ParticleAOParticles.h"
#include "ParticleAORadiusSplit.h"
#include "ParticleAOSoftwareGL.h"
#include "ParticleAOTimer.h"
#include "ParticleAOVoxelizerKernels.h"
#include "vtkParticleGLContext.h"
#include "vtkParticleHashGrid.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <fstream>
#include <new>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkParticleVoxelizer);

struct vtkParticleVoxelizer::Internals
{
  vtkNew<vtkParticleHashGrid> Grid;
  vtkNew<vtkParticleHashGrid> SmallGrid; // polydisperse split: the gathered particles
  vtkNew<vtkParticleHashGrid> LargeGrid; // polydisperse split: the scattered particles
  std::unique_ptr<particleao::VoxelizerGPU> GPU; // lives in Grid's context

  void ReleaseGPU()
  {
    if (this->GPU)
    {
      this->Grid->GetContext()->Run([this] { this->GPU.reset(); });
    }
    this->GPU.reset();
  }

  std::string BackendReason; // why the last build's backend, for field data backend_reason

  // The hash grid's backend for the voxelizer's Backend (Auto: see the class description), its
  // reason in BackendReason.
  int ChooseBackend(vtkParticleVoxelizer& self);
  // VoxelizeBox's steps, in order (defined below it). Each reports its errors as `self`'s and
  // returns false after one.
  bool BuildHashGrid(vtkParticleVoxelizer& self, vtkPointSet* input, vtkDataArray* radii,
    const WholeSet* whole);
  particleao::MethodChoice ChooseMethod(vtkParticleVoxelizer& self, vtkPointSet* input,
    vtkDataArray* radii, const particleao::VoxelGridLayout& voxels, const double bounds[6],
    const WholeSet* whole, bool gpu);
  bool BuildSplitGrids(vtkParticleVoxelizer& self, vtkPointSet* input, vtkDataArray* radii,
    const particleao::RadiusSplit& split);
  bool VoxelizeOnGPU(vtkParticleVoxelizer& self, const particleao::VoxelGridLayout& voxels,
    const particleao::VoxelizeFrame& frame,
    const int box[6], const particleao::MethodChoice& choice, particleao::VoxelizeSettings settings,
    int levels, Result& result);
  bool VoxelizeOnCPU(vtkParticleVoxelizer& self, vtkPointSet* input, vtkDataArray* radii,
    const particleao::VoxelGridLayout& voxels, const particleao::VoxelizeFrame& frame, const double bounds[6], const int box[6],
    const particleao::MethodChoice& choice, const particleao::VoxelizeSettings& settings,
    int levels, Result& result);
};

vtkParticleVoxelizer::vtkParticleVoxelizer()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  this->SetRadiusArrayName("radius");
}

vtkParticleVoxelizer::~vtkParticleVoxelizer()
{
  this->Impl->ReleaseGPU();
}

void vtkParticleVoxelizer::SetRadiusArrayName(const char* name)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
}

void vtkParticleVoxelizer::SetBounds(const double bounds[6])
{
  this->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
}

void vtkParticleVoxelizer::SetBounds(
  double xmin, double xmax, double ymin, double ymax, double zmin, double zmax)
{
  const double b[6] = { xmin, xmax, ymin, ymax, zmin, zmax };
  if (!this->UseBounds || !std::equal(b, b + 6, this->Bounds))
  {
    std::copy(b, b + 6, this->Bounds);
    this->UseBounds = true;
    this->Modified();
  }
}

void vtkParticleVoxelizer::UnsetBounds()
{
  if (this->UseBounds)
  {
    this->UseBounds = false;
    this->Modified();
  }
}

void vtkParticleVoxelizer::SetContext(vtkParticleGLContext* context)
{
  if (context != this->Impl->Grid->GetContext())
  {
    this->Impl->ReleaseGPU();
    this->Impl->Grid->SetContext(context);
    this->Modified();
  }
}

vtkParticleGLContext* vtkParticleVoxelizer::GetContext()
{
  return this->Impl->Grid->GetContext();
}

void vtkParticleVoxelizer::ReleaseResources()
{
  this->Impl->ReleaseGPU();
  this->Impl->Grid->ReleaseResources();
}

int vtkParticleVoxelizer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkParticleVoxelizer::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkMultiBlockDataSet");
  return 1;
}

namespace
{
// Radii sorted ascending, but only when the set is polydisperse enough for a split to matter
// (largest radius > 4 x the median); empty otherwise (and for one constant radius).
std::vector<double> SortedRadiiIfPolydisperse(vtkPointSet* input, vtkDataArray* radii, double)
{
  std::vector<double> r;
  if (!radii || !input)
  {
    return r;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  r.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    r[i] = radii->GetComponent(i, 0);
  }
  if (r.empty())
  {
    return r;
  }
  const double rmax = *std::max_element(r.begin(), r.end());
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  if (!(rmax > 4.0 * r[r.size() / 2]))
  {
    r.clear();
    return r;
  }
  std::sort(r.begin(), r.end());
  return r;
}

// Two point sets with a "radius" array: radius <= split, and the rest.
void SplitByRadius(vtkPointSet* input, vtkDataArray* radii, double radius, double split,
  vtkSmartPointer<vtkPolyData>& small, vtkSmartPointer<vtkPolyData>& large)
{
  vtkNew<vtkPoints> pts[2];
  vtkNew<vtkDoubleArray> r[2];
  for (int s = 0; s < 2; ++s)
  {
    pts[s]->SetDataTypeToDouble();
    r[s]->SetName("radius");
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    const double ri = radii ? radii->GetComponent(i, 0) : radius;
    const int s = ri <= split ? 0 : 1;
    pts[s]->InsertNextPoint(input->GetPoint(i));
    r[s]->InsertNextValue(ri);
  }
  small = vtkSmartPointer<vtkPolyData>::New();
  large = vtkSmartPointer<vtkPolyData>::New();
  small->SetPoints(pts[0]);
  small->GetPointData()->AddArray(r[0]);
  large->SetPoints(pts[1]);
  large->GetPointData()->AddArray(r[1]);
}

// Host bytes per voxel of a CPU run at its peak: level 0 and its levels (8/7 of it) as floats,
// and the output images' copies of them, with some room for the tiles' sums.
constexpr double CPUBytesPerVoxel = 2.0 * 4.0 * 8.0 / 7.0 + 0.5;

// What the system can give this process now: MemAvailable of /proc/meminfo (Linux), or, where
// there is none, the address space.
double AvailableMemoryBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kb = 0;
  while (meminfo >> key >> kb)
  {
    if (key == "MemAvailable:")
    {
      return kb * 1024.0;
    }
    meminfo.ignore(256, '\n');
  }
  return double(std::numeric_limits<std::ptrdiff_t>::max());
}

// The largest resolution <= `resolution` whose box (the same share `box` of the grid, scaled)
// needs at most `bytes` on the CPU; 0 when none.
int LargestFittingResolution(const double bounds[6], int resolution, double bytes, const int box[6],
  const particleao::VoxelGridLayout& full)
{
  auto need = [&](int res) {
    const particleao::VoxelGridLayout g = particleao::ComputeVoxelGrid(bounds, res);
    double voxels = CPUBytesPerVoxel;
    for (int a = 0; a < 3; ++a)
    {
      const double share = double(box[2 * a + 1] - box[2 * a] + 1) / double(full.Dims[a]);
      voxels *= std::max(1.0, std::ceil(share * g.Dims[a]));
    }
    return voxels;
  };
  int lo = 0, hi = resolution; // need(lo) fits (or lo = 0), need(hi) does not
  while (hi - lo > 1)
  {
    const int mid = lo + (hi - lo) / 2;
    (need(mid) <= bytes ? lo : hi) = mid;
  }
  return lo;
}

void AddValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void AddString(vtkFieldData* fd, const char* name, const char* value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
}

int vtkParticleVoxelizer::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The grid depends on the data's bounds. Advertise it when the input is already there (or the
  // bounds are fixed); RequestData corrects the whole extent otherwise.
  double b[6];
  bool known = false;
  if (this->UseBounds)
  {
    std::copy(this->Bounds, this->Bounds + 6, b);
    known = true;
  }
  else if (vtkPointSet::GetData(inputVector[0]))
  {
    // The grid's extent depends on the particles' bounds, which only the data knows: bring the
    // input up to date now (the pipeline would do it right after this pass anyway, and then
    // finds it current), so that downstream filters see the true whole extent.
    if (vtkAlgorithm* upstream = this->GetNumberOfInputConnections(0) > 0
          ? this->GetInputAlgorithm(0, 0)
          : nullptr)
    {
      upstream->UpdatePiece(0, 1, 0);
    }
    // The spheres' box as the hash grid will see it. No particles (an empty frame): the empty
    // box, whose grid is the one voxel RequestData makes (a unit box here would advertise
    // Resolution^3 voxels the output lacks). Invalid particles: RequestData reports them.
    vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
    vtkDataArray* radii = this->GetInputArrayToProcess(0, input);
    particleao::ParticleSet particles;
    std::string error;
    known = input &&
      particleao::ExtractParticles(input, radii && radii->GetName() ? radii->GetName() : "",
        this->Radius, nullptr, particles, error);
    std::copy(particles.Bounds, particles.Bounds + 6, b);
  }
  if (!known)
  {
    b[0] = b[2] = b[4] = 0.0;
    b[1] = b[3] = b[5] = 1.0;
  }
  SetGridInformation(
    outputVector->GetInformationObject(0), particleao::ComputeVoxelGrid(b, this->Resolution));
  return 1;
}

int vtkParticleVoxelizer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every particle may touch any voxel: ask for the whole input.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

int vtkParticleVoxelizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkMultiBlockDataSet* levels = vtkMultiBlockDataSet::GetData(outputVector, 1);
  const double t0 = particleao::NowMs();
  this->UpdateProgress(0.0);
  Result result;
  try
  {
    if (!this->VoxelizeBox(input, this->UseBounds ? this->Bounds : nullptr, nullptr,
          this->NumberOfLevels, nullptr, result))
    {
      return 0;
    }
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "Cannot voxelize: out of memory (Resolution " << this->Resolution
                  << "); try a smaller Resolution.");
    return 0;
  }
  particleao::VoxelGridLayout voxels;
  std::copy(result.Grid, result.Grid + 3, voxels.Origin);
  voxels.Spacing = result.Grid[3];
  for (int a = 0; a < 3; ++a)
  {
    voxels.Dims[a] = int(result.Grid[4 + a]);
  }
  SetGridInformation(outInfo, voxels);
  this->UpdateProgress(0.9);

  // Outputs: level 0 on port 0, all levels on port 1, field data on both.
  levels->SetNumberOfBlocks(static_cast<unsigned int>(result.Values.size()));
  for (std::size_t l = 0; l < result.Values.size(); ++l)
  {
    const int extent[6] = { 0, result.Dims[l][0] - 1, 0, result.Dims[l][1] - 1, 0, result.Dims[l][2] - 1 };
    vtkSmartPointer<vtkImageData> image = MakeLevelImage(result.Grid, int(l), extent, result.Values[l]);
    SetLevel(levels, output, static_cast<unsigned int>(l), image);
  }
  const double totalMs = particleao::NowMs() - t0;
  this->AddFieldData(output, result, totalMs);
  this->AddFieldData(levels, result, totalMs);
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkParticleVoxelizer::VoxelizeBox(vtkPointSet* input, const double gridBounds[6],
  const int box[6], int numberOfLevels, const WholeSet* whole, Result& result)
{
  Internals& impl = *this->Impl;

  // 1. The hash grid (GPU or CPU) of the input.
  vtkDataArray* radii = this->GetInputArrayToProcess(0, input);
  if (!impl.BuildHashGrid(*this, input, radii, whole))
  {
    return false;
  }
  result.BackendReason = impl.BackendReason;
  this->UpdateProgress(0.3);
  vtkParticleHashGrid* grid = impl.Grid;
  const bool gpu = std::string(grid->GetBackendUsed()) == "GPU";

  // 2. The voxel grid, and the box of it to compute.
  double b[6];
  if (gridBounds)
  {
    std::copy(gridBounds, gridBounds + 6, b);
  }
  else
  {
    grid->GetParticleBounds(b);
  }
  const particleao::VoxelGridLayout voxels = particleao::ComputeVoxelGrid(b, this->Resolution);
  std::copy(voxels.Origin, voxels.Origin + 3, result.Grid);
  result.Grid[3] = voxels.Spacing;
  for (int a = 0; a < 3; ++a)
  {
    result.Grid[4 + a] = voxels.Dims[a];
  }
  const int all[6] = { 0, voxels.Dims[0] - 1, 0, voxels.Dims[1] - 1, 0, voxels.Dims[2] - 1 };
  box = box ? box : all;
  const particleao::VoxelizeFrame frame = particleao::RestrictFrame(
    particleao::MakeVoxelizeFrame(voxels, grid->GetLayout(), grid->GetMaxRadius()), box);
  particleao::VoxelizeSettings settings; // LoopBudget set by the GPU step
  settings.SamplesPerAxis = this->Coverage == SAMPLED ? this->SamplesPerAxis : 0;

  // 3. Method (ParticleAOAutoChoice.h), and the two grids of a polydisperse split.
  const particleao::MethodChoice choice = impl.ChooseMethod(*this, input, radii, voxels, b, whole, gpu);
  if (choice.UseSplit && !impl.BuildSplitGrids(*this, input, radii, choice.Split))
  {
    return false;
  }
  result.MethodReason = choice.Reason;
  result.Method = choice.UseSplit               ? "Gather+ScatterLarge"
    : choice.Method == particleao::VoxelizeMethod::Gather  ? "Gather"
    : choice.Method == particleao::VoxelizeMethod::Scatter ? "Scatter"
                                                           : "ScatterSorted";
  result.GPU = gpu;
  result.Split = choice.UseSplit;

  // 4. Density and pyramid of the box.
  const bool done = gpu
    ? impl.VoxelizeOnGPU(*this, voxels, frame, box, choice, settings, numberOfLevels, result)
    : impl.VoxelizeOnCPU(*this, input, radii, voxels, frame, b, box, choice, settings, numberOfLevels, result);
  if (done && choice.UseSplit)
  {
    result.SplitRadius = choice.Split.SplitRadius;
    result.LargeParticles = double(choice.Split.Large);
  }
  return done;
}

int vtkParticleVoxelizer::Internals::ChooseBackend(vtkParticleVoxelizer& self)
{
  if (self.Backend != BACKEND_AUTO)
  {
    this->BackendReason = "requested";
    return self.Backend == BACKEND_GPU ? vtkParticleHashGrid::GPU : vtkParticleHashGrid::CPU;
  }
  // Auto: the GPU only where it is known faster. A GL that runs on the CPU (llvmpipe...) runs
  // the same work as compute shaders several times slower than the CPU kernels on every core.
  vtkParticleGLContext* context = this->Grid->GetContext();
  if (!context->Initialize())
  {
    // The hash grid's Auto falls back to the CPU, with its warning.
    this->BackendReason = "Auto: CPU (no OpenGL 4.3 context)";
    return vtkParticleHashGrid::AUTO;
  }
  const std::string renderer = context->GetRendererString();
  if (particleao::IsSoftwareGL(renderer))
  {
    this->BackendReason = "Auto: CPU (GL_RENDERER \"" + renderer +
      "\" runs on the CPU, where the CPU kernels are faster; Backend GPU uses it anyway)";
    return vtkParticleHashGrid::CPU;
  }
  this->BackendReason = "Auto: GPU (GL_RENDERER \"" + renderer + "\")";
  return vtkParticleHashGrid::GPU;
}

bool vtkParticleVoxelizer::Internals::BuildHashGrid(
  vtkParticleVoxelizer& self, vtkPointSet* input, vtkDataArray* radii, const WholeSet* whole)
{
  vtkParticleHashGrid* grid = this->Grid;
  grid->SetDataSet(input);
  grid->SetRadiusArrayName(radii && radii->GetName() ? radii->GetName() : "");
  grid->SetRadius(self.Radius);
  grid->SetBackend(this->ChooseBackend(self));
  grid->SetMergeDuplicates(true); // the GPU kernels weigh a kept sphere by its multiplicity
  if (whole)
  {
    grid->SetLayoutHint(whole->SphereBounds, whole->MaxRadius, whole->Count);
  }
  else
  {
    grid->ClearLayoutHint();
  }
  grid->Modified(); // the input's contents may have changed without its MTime on this object
  vtkParticleHashGrid::BuildStatus status;
  const bool built = grid->Build(status);
  for (const std::string& warning : status.Warnings)
  {
    vtkWarningWithObjectMacro(&self, << warning);
  }
  if (!built)
  {
    vtkErrorWithObjectMacro(&self, << "Cannot voxelize: " << status.Error);
  }
  return built;
}

particleao::MethodChoice vtkParticleVoxelizer::Internals::ChooseMethod(vtkParticleVoxelizer& self,
  vtkPointSet* input, vtkDataArray* radii, const particleao::VoxelGridLayout& voxels,
  const double b[6], const WholeSet* whole, bool gpu)
{
  vtkParticleHashGrid* grid = this->Grid;
  particleao::MethodQuery query;
  query.Requested = static_cast<particleao::VoxelizeMethod>(self.Method);
  query.GPU = gpu;
  query.SamplesPerAxis = self.Coverage == SAMPLED ? self.SamplesPerAxis : 0;
  query.CPUThreads = particleao::CPUThreads();
  query.AutoGatherFactor = self.AutoGatherFactor;
  query.SplitLargeParticles = self.SplitLargeParticles;
  query.Voxels = voxels;
  for (int a = 0; a < 3; ++a)
  {
    query.Edges[a] = b[2 * a + 1] - b[2 * a];
  }
  query.Particles = whole ? double(whole->Count) : double(grid->GetNumberOfParticles());
  query.CellSize = grid->GetCellSize();
  query.MaxRadius = grid->GetMaxRadius();
  query.Cells = double(grid->GetNumberOfCells());
  // A part of the set (an MPI rank's) would decide its split on a part: none then.
  const double radius = self.Radius;
  query.SortedRadii = [=]() {
    return whole ? std::vector<double>() : SortedRadiiIfPolydisperse(input, radii, radius);
  };
  return particleao::ChooseMethod(query);
}

bool vtkParticleVoxelizer::Internals::BuildSplitGrids(vtkParticleVoxelizer& self,
  vtkPointSet* input, vtkDataArray* radii, const particleao::RadiusSplit& split)
{
  // Two grids: the small particles (fine cells) and the large ones.
  vtkSmartPointer<vtkPolyData> small, large;
  SplitByRadius(input, radii, self.Radius, split.SplitRadius, small, large);
  for (vtkParticleHashGrid* g : { this->SmallGrid.Get(), this->LargeGrid.Get() })
  {
    g->SetContext(this->Grid->GetContext());
    g->SetBackendToGPU();
    g->SetRadiusArrayName("radius");
  }
  this->SmallGrid->SetDataSet(small);
  this->LargeGrid->SetDataSet(large);
  vtkParticleHashGrid::BuildStatus status;
  if (!this->SmallGrid->Build(status) || !this->LargeGrid->Build(status))
  {
    vtkErrorWithObjectMacro(
      &self, << "Cannot voxelize (split into small and large particles): " << status.Error);
    return false;
  }
  return true;
}

bool vtkParticleVoxelizer::Internals::VoxelizeOnGPU(vtkParticleVoxelizer& self,
  const particleao::VoxelGridLayout& voxels, const particleao::VoxelizeFrame& frame, const int box[6], const particleao::MethodChoice& choice,
  particleao::VoxelizeSettings settings, int levels, Result& result)
{
  using particleao::VoxelizeMethod;
  vtkParticleHashGrid* grid = this->Grid;
  vtkParticleGLContext* context = grid->GetContext();
  const bool atomicFloat = context->HasAtomicFloat() && !std::getenv("PARTICLEAO_NO_ATOMIC_FLOAT");
  if (choice.Method != VoxelizeMethod::Gather || choice.UseSplit)
  {
    result.Atomics = atomicFloat ? "GL_NV_shader_atomic_float" : "compare-and-swap";
  }
  const long long maxBytes = context->GetMaxStorageBlockSize();
  settings.LoopBudget = particleao::LoopBudgetFor(context->GetRendererString());
  settings.SimdLanes = particleao::SimdLanesFor(context->GetRendererString());
  try
  {
    context->Run([&] {
      if (!this->GPU)
      {
        this->GPU.reset(new particleao::VoxelizerGPU);
      }
      const auto m = choice.Method == VoxelizeMethod::Gather ? particleao::VoxelizerGPU::Method::Gather
        : choice.Method == VoxelizeMethod::Scatter           ? particleao::VoxelizerGPU::Method::Scatter
                                                    : particleao::VoxelizerGPU::Method::ScatterSorted;
      if (choice.UseSplit)
      {
        const particleao::VoxelizeFrame smallFrame = particleao::RestrictFrame(
          particleao::MakeVoxelizeFrame(
            voxels, this->SmallGrid->GetLayout(), this->SmallGrid->GetMaxRadius()), box);
        const particleao::VoxelizeFrame largeFrame = particleao::RestrictFrame(
          particleao::MakeVoxelizeFrame(
            voxels, this->LargeGrid->GetLayout(), this->LargeGrid->GetMaxRadius()), box);
        this->GPU->VoxelizeSplit(*this->SmallGrid->GetGPUGrid(), smallFrame,
          *this->LargeGrid->GetGPUGrid(), largeFrame, settings, atomicFloat, maxBytes,
          result.VoxelizeMs);
      }
      else
      {
        this->GPU->Voxelize(*grid->GetGPUGrid(), frame, settings, m, atomicFloat, maxBytes,
          result.VoxelizeMs, grid->GetMultiplicities());
        result.MergedDuplicates = double(grid->GetMergedDuplicates());
      }
      this->GPU->BuildPyramid(levels, result.PyramidMs);
      const double r0 = particleao::NowMs();
      result.Values = this->GPU->ReadLevels();
      result.Dims = this->GPU->LevelDims();
      result.ReadbackMs = particleao::NowMs() - r0;
    });
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(&self, << "GPU voxelization failed: " << e.what()
                                   << " The CPU backend (SetBackendToCPU()) has no GL limits.");
    this->ReleaseGPU();
    return false;
  }
  if (choice.Method == VoxelizeMethod::Gather || choice.UseSplit)
  {
    result.GatherPasses = this->GPU->GatherPasses();
  }
  result.GPUBytes = double(grid->GetGPUBytes()) + double(this->GPU->GPUBytes());
  return true;
}

namespace
{
// Whether the CPU Exact kernel takes the input's doubles: the hash grid's floats (relative to its
// origin: what the GPU sees, so that GPU and CPU differ by the formula's rounding only) while
// their rounding, half an ulp of the largest relative coordinate (at most the grid's extent),
// stays below 1e-5 voxel; beyond (large grids, r/h in the hundreds, where the floats alone would
// cost more than the 1e-5 the coverage is held to), the input's doubles relative to the voxel
// grid's origin. The hash grid's extent bounds the relative coordinates; it is laid out for the
// whole set (vtkPParticleVoxelizer's layout hint), so every rank decides as one process.
bool ExactNeedsDoubles(const particleao::HashGridLayout& layout, double spacing)
{
  double farthest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    farthest = std::max(farthest, layout.Dims[a] * layout.CellSize);
  }
  return farthest / spacing * std::ldexp(1.0, -24) > 1e-5;
}

// The spheres in double, 4 per sorted particle of `grid`: centre relative to `origin`, radius.
std::vector<double> SpheresInDouble(const particleao::HashGridCPU& grid, vtkPointSet* input,
  vtkDataArray* radii, double radius, const double origin[3])
{
  std::vector<double> exact(4 * grid.SortedIds.size());
  for (std::size_t p = 0; p < grid.SortedIds.size(); ++p)
  {
    const vtkIdType id = grid.SortedIds[p];
    double x[3];
    input->GetPoint(id, x);
    for (int a = 0; a < 3; ++a)
    {
      exact[4 * p + a] = x[a] - origin[a];
    }
    exact[4 * p + 3] = radii ? radii->GetComponent(id, 0) : radius;
  }
  return exact;
}
}

bool vtkParticleVoxelizer::Internals::VoxelizeOnCPU(vtkParticleVoxelizer& self,
  vtkPointSet* input, vtkDataArray* radii, const particleao::VoxelGridLayout& voxels,
  const particleao::VoxelizeFrame& frame, const double b[6], const int box[6],
  const particleao::MethodChoice& choice, const particleao::VoxelizeSettings& settings,
  int levels, Result& result)
{
  this->ReleaseGPU();
  // Memory: refuse a grid that cannot fit, before allocating it (the kernel would throw
  // std::bad_alloc, or the system kill the process when it overcommits).
  const double need = CPUBytesPerVoxel * double(frame.Voxels.NumberOfVoxels());
  const double available = AvailableMemoryBytes();
  if (need > available)
  {
    const int fits = LargestFittingResolution(b, self.Resolution, available, box, voxels);
    vtkErrorWithObjectMacro(&self, << "Cannot voxelize on the CPU: a grid of "
                  << frame.Voxels.Dims[0] << " x " << frame.Voxels.Dims[1] << " x "
                  << frame.Voxels.Dims[2] << " voxels needs " << need / 1e9
                  << " GB (the density, its levels and the output's copy) and "
                  << available / 1e9 << " GB are available; the largest Resolution that fits is "
                  << fits << ".");
    return false;
  }
  try
  {
    double v0 = particleao::NowMs();
    // Exact: the octant-volume tiles; Sampled: the shader text per voxel (gather on all
    // cores); a scatter when asked to (either scatter; order is irrelevant on one thread) or
    // when Auto estimates scattering to be cheaper.
    const particleao::HashGridCPU& cpuGrid = *this->Grid->GetCPUGrid();
    std::vector<float> level0;
    const bool gather = choice.Method == particleao::VoxelizeMethod::Gather;
    if (gather && settings.SamplesPerAxis == 0)
    {
      const bool useDouble = ExactNeedsDoubles(this->Grid->GetLayout(), voxels.Spacing);
      const std::vector<double> exact = useDouble
        ? SpheresInDouble(cpuGrid, input, radii, self.Radius, voxels.Origin)
        : std::vector<double>();
      particleao::OctantGatherStats stats;
      level0 = particleao::GatherOctantCPU(
        cpuGrid, frame, useDouble ? exact.data() : nullptr, voxels.Spacing, &stats);
      result.CPUPositions = useDouble ? "double" : "float";
      result.CPUThreads = stats.Threads;
      result.MergedDuplicates = double(stats.MergedDuplicates);
      result.SaturatedSkips = double(stats.SaturatedSkips);
    }
    else if (gather)
    {
      level0 = particleao::GatherCPU(cpuGrid, frame, settings);
      result.CPUThreads = particleao::CPUThreads();
    }
    else
    {
      level0 = particleao::ScatterCPU(
        cpuGrid.SortedParticles.data(), cpuGrid.SortedIds.size(), frame, settings);
      result.CPUThreads = 1;
    }
    result.VoxelizeMs = particleao::NowMs() - v0;
    v0 = particleao::NowMs();
    result.Values = particleao::BuildPyramidCPU(std::move(level0), frame.Voxels.Dims, levels);
    result.Dims = particleao::PyramidDims(frame.Voxels.Dims, levels);
    result.PyramidMs = particleao::NowMs() - v0;
  }
  catch (const std::bad_alloc&)
  {
    result.Values.clear();
    const int fits = LargestFittingResolution(b, self.Resolution, 0.5 * need, box, voxels);
    vtkErrorWithObjectMacro(&self, << "Cannot voxelize on the CPU: out of memory for a grid of "
                  << frame.Voxels.Dims[0] << " x " << frame.Voxels.Dims[1] << " x "
                  << frame.Voxels.Dims[2] << " voxels (" << need / 1e9
                  << " GB); a Resolution of at most " << fits << " needs half of that.");
    return false;
  }
  return true;
}

void vtkParticleVoxelizer::SetGridInformation(
  vtkInformation* info, const particleao::VoxelGridLayout& grid)
{
  const int extent[6] = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  const double origin[3] = { grid.Origin[0] + grid.Spacing / 2, grid.Origin[1] + grid.Spacing / 2,
    grid.Origin[2] + grid.Spacing / 2 };
  const double spacing[3] = { grid.Spacing, grid.Spacing, grid.Spacing };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
}

void vtkParticleVoxelizer::AddFieldData(vtkDataObject* output, const Result& result, double totalMs)
{
  vtkParticleHashGrid* grid = this->Impl->Grid;
  vtkFieldData* fd = output->GetFieldData();
  fd->Initialize();
  AddValue(fd, "time_hash_ms", grid->GetUploadTime() + grid->GetHashTime());
  AddValue(fd, "time_scan_ms", grid->GetScanTime());
  AddValue(fd, "time_sort_ms", grid->GetSortTime());
  AddValue(fd, "time_voxelize_ms", result.VoxelizeMs);
  AddValue(fd, "time_pyramid_ms", result.PyramidMs);
  AddValue(fd, "time_readback_ms", result.ReadbackMs);
  AddValue(fd, "time_total_ms", totalMs);
  AddString(fd, "method_used", result.Method.c_str());
  AddString(fd, "backend_used", result.GPU ? "GPU" : "CPU");
  AddString(fd, "backend_reason",
    result.BackendReason.empty() ? "none (no voxels computed here)" : result.BackendReason.c_str());
  AddString(fd, "coverage_used", this->Coverage == SAMPLED ? "Sampled" : "Exact");
  AddString(fd, "method_reason", result.MethodReason.empty() ? "requested" : result.MethodReason.c_str());
  if (!result.GPU)
  {
    AddValue(fd, "cpu_threads", result.CPUThreads);
    if (this->Coverage == EXACT && result.Method == "Gather")
    {
      AddString(fd, "cpu_kernel", "OctantTiles");
      AddString(fd, "cpu_positions", result.CPUPositions.c_str());
      AddValue(fd, "merged_duplicates", result.MergedDuplicates);
      AddValue(fd, "saturated_skips", result.SaturatedSkips);
    }
  }
  if (!result.Atomics.empty())
  {
    AddString(fd, "atomics_used", result.Atomics.c_str());
  }
  if (result.GPU && !result.Split)
  {
    AddValue(fd, "merged_duplicates", result.MergedDuplicates); // on the host, before the GPU
  }
  if (result.GPU && result.GatherPasses > 0)
  {
    AddValue(fd, "gather_passes", result.GatherPasses);
  }
  if (result.Split)
  {
    AddValue(fd, "split_radius", result.SplitRadius);
    AddValue(fd, "large_particles", result.LargeParticles);
  }
  AddValue(fd, "gpu_bytes", result.GPUBytes);
}

vtkSmartPointer<vtkImageData> vtkParticleVoxelizer::MakeLevelImage(
  const double grid[7], int level, const int extent[6], const std::vector<float>& values)
{
  // Level L's voxel edge is 2^L h; its point (i,j,k) is the centre of that bigger voxel.
  const double h = grid[3] * std::ldexp(1.0, level);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  image->SetSpacing(h, h, h);
  image->SetOrigin(grid[0] + h / 2, grid[1] + h / 2, grid[2] + h / 2);
  vtkNew<vtkFloatArray> density;
  density->SetName("density");
  density->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), density->GetPointer(0));
  image->GetPointData()->SetScalars(density);
  return image;
}

void vtkParticleVoxelizer::SetLevel(
  vtkMultiBlockDataSet* levels, vtkImageData* output, unsigned int level, vtkImageData* image)
{
  levels->SetBlock(level, image);
  levels->GetMetaData(level)->Set(vtkCompositeDataSet::NAME(),
    level == 0 ? "density" : ("density_L" + std::to_string(level)).c_str());
  if (level == 0)
  {
    output->ShallowCopy(image);
  }
}

void vtkParticleVoxelizer::AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  AddValue(fd, name, value);
}

double vtkParticleVoxelizer::OctantVolume(double x, double y, double z, double r)
{
  return particleao::OctantVolume(x, y, z, r);
}

void vtkParticleVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "UseBounds: " << this->UseBounds << "\n";
  os << indent << "Bounds: " << this->Bounds[0] << " " << this->Bounds[1] << " " << this->Bounds[2]
     << " " << this->Bounds[3] << " " << this->Bounds[4] << " " << this->Bounds[5] << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "Backend: " << this->Backend << "\n";
  os << indent << "Coverage: " << (this->Coverage == EXACT ? "Exact" : "Sampled") << "\n";
  os << indent << "SamplesPerAxis: " << this->SamplesPerAxis << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "AutoGatherFactor: " << this->AutoGatherFactor << "\n";
  os << indent << "SplitLargeParticles: " << this->SplitLargeParticles << "\n";
}
