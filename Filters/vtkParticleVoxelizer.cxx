#include "vtkParticleVoxelizer.h"

#include "ParticleAOOctantVolume.h"
#include "ParticleAORadiusSplit.h"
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

  // The hash grids' errors and warnings, caught so that they reach the user as the voxelizer's.
  vtkNew<vtkCallbackCommand> Catcher;
  std::string GridError;
  std::vector<std::string> GridWarnings;

  static void Catch(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<Internals*>(clientData);
    std::string text = callData ? static_cast<const char*>(callData) : "";
    // Drop VTK's "ERROR: In file, line N\nvtkClass (0x...): " header; keep the message.
    const std::size_t header = text.find("): ");
    if (header != std::string::npos)
    {
      text = text.substr(header + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    if (event == vtkCommand::ErrorEvent)
    {
      self->GridError = text;
    }
    else
    {
      self->GridWarnings.push_back(text);
    }
  }

  Internals()
  {
    this->Catcher->SetCallback(&Internals::Catch);
    this->Catcher->SetClientData(this);
    for (vtkParticleHashGrid* g : { this->Grid.Get(), this->SmallGrid.Get(), this->LargeGrid.Get() })
    {
      g->AddObserver(vtkCommand::ErrorEvent, this->Catcher);
      g->AddObserver(vtkCommand::WarningEvent, this->Catcher);
    }
  }


  void ReleaseGPU()
  {
    if (this->GPU)
    {
      this->Grid->GetContext()->Run([this] { this->GPU.reset(); });
    }
    this->GPU.reset();
  }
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
// The spheres' box of an input (or an empty box), without building anything.
bool SphereBounds(vtkPointSet* input, vtkDataArray* radii, double radius, double b[6])
{
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  b[0] = b[2] = b[4] = VTK_DOUBLE_MAX;
  b[1] = b[3] = b[5] = -VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    const double r = radii ? radii->GetComponent(i, 0) : radius;
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = std::min(b[2 * a], p[a] - r);
      b[2 * a + 1] = std::max(b[2 * a + 1], p[a] + r);
    }
  }
  return n > 0 && std::isfinite(b[0] + b[1] + b[2] + b[3] + b[4] + b[5]);
}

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

void SetImageInformation(vtkInformation* info, const particleao::VoxelGridLayout& grid)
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
    vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
    known = SphereBounds(input, this->GetInputArrayToProcess(0, input), this->Radius, b);
    // No particles (an empty frame): the empty box, whose grid is the one voxel RequestData
    // makes (a unit box here would advertise Resolution^3 voxels the output lacks).
    known = known || (input && input->GetNumberOfPoints() == 0);
  }
  if (!known)
  {
    b[0] = b[2] = b[4] = 0.0;
    b[1] = b[3] = b[5] = 1.0;
  }
  SetImageInformation(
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
  SetImageInformation(outInfo, voxels);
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
  vtkParticleHashGrid* grid = impl.Grid;
  grid->SetDataSet(input);
  grid->SetRadiusArrayName(radii && radii->GetName() ? radii->GetName() : "");
  grid->SetRadius(this->Radius);
  grid->SetBackend(this->Backend == BACKEND_GPU ? vtkParticleHashGrid::GPU
      : this->Backend == BACKEND_CPU           ? vtkParticleHashGrid::CPU
                                               : vtkParticleHashGrid::AUTO);
  if (whole)
  {
    grid->SetLayoutHint(whole->SphereBounds, whole->MaxRadius, whole->Count);
  }
  else
  {
    grid->ClearLayoutHint();
  }
  grid->Modified(); // the input's contents may have changed without its MTime on this object
  impl.GridError.clear();
  impl.GridWarnings.clear();
  const bool built = grid->Build();
  for (const std::string& warning : impl.GridWarnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!built)
  {
    vtkErrorMacro(<< "Cannot voxelize: " << impl.GridError);
    return false;
  }
  this->UpdateProgress(0.3);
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
  const particleao::VoxelizeFrame frame = particleao::RestrictFrame(
    particleao::MakeVoxelizeFrame(voxels, grid->GetLayout(), grid->GetMaxRadius()), box ? box : all);
  particleao::VoxelizeSettings settings; // LoopBudget set below for the GPU
  settings.SamplesPerAxis = this->Coverage == SAMPLED ? this->SamplesPerAxis : 0;

  // 3. Method. Auto, and Gather on polydisperse data, compare work estimates
  // (ParticleAORadiusSplit.h): gather all, gather the small and scatter the large, scatter all.
  int method = this->Method;
  particleao::RadiusSplit split;
  bool useSplit = false;
  const bool cpuExact = !gpu && settings.SamplesPerAxis == 0;
  const int cpuThreads = particleao::CPUThreads();
  if (cpuExact && (method == AUTO || method == GATHER))
  {
    // The octant-volume tiles: exact, all cores, cost per sphere O(its surface voxels); the
    // scatter is one thread of the per-voxel formula, which costs ~2 us per (sphere, voxel).
    result.MethodReason = std::string(method == AUTO ? "Auto" : "requested") +
      ": CPU Exact = octant-volume tiles on " + std::to_string(cpuThreads) +
      " threads (every core; full voxels and duplicate spheres skipped)";
    method = GATHER;
  }
  else if (method == AUTO || (gpu && method == GATHER))
  {
    const std::vector<double> sortedRadii =
      whole ? std::vector<double>() : SortedRadiiIfPolydisperse(input, radii, this->Radius);
    const double edges[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
    const double scatterCost = 1.0 / std::max(this->AutoGatherFactor, 1e-12);
    if (!sortedRadii.empty())
    {
      split = particleao::ChooseRadiusSplit(sortedRadii, voxels, edges, scatterCost);
      useSplit = split.Large > 0 && this->SplitLargeParticles && gpu;
    }
    if (method == AUTO)
    {
      const double n = whole ? double(whole->Count) : double(grid->GetNumberOfParticles());
      const double h = voxels.Spacing, cs = grid->GetCellSize(), rmax = grid->GetMaxRadius();
      double gatherWork = useSplit ? split.Work() : 0.0;
      if (!useSplit)
      {
        const double cellsPerAxis = (h + 2 * rmax) / cs + 1.0;
        const double perCell = n / std::max<double>(1.0, double(grid->GetNumberOfCells()));
        gatherWork = double(voxels.NumberOfVoxels()) * std::pow(cellsPerAxis, 3) * perCell;
      }
      const double scatterWork = scatterCost * n * std::pow(2 * rmax / h + 1.0, 3);
      // The CPU gather runs on every core, the CPU scatter on one.
      const double gatherShare = gpu ? gatherWork : gatherWork / cpuThreads;
      method = gatherShare <= scatterWork ? GATHER : SCATTER_SORTED;
      useSplit = useSplit && method == GATHER;
      std::ostringstream why;
      why << "Auto: " << (gpu ? "GPU" : "CPU") << " estimated work, gather "
          << gatherWork << (gpu ? "" : " / " + std::to_string(cpuThreads) + " threads")
          << " vs scatter " << scatterWork << " x AutoGatherFactor^-1";
      result.MethodReason = why.str();
    }
  }
  if (useSplit)
  {
    // Two grids: the small particles (fine cells) and the large ones.
    vtkSmartPointer<vtkPolyData> small, large;
    SplitByRadius(input, radii, this->Radius, split.SplitRadius, small, large);
    for (vtkParticleHashGrid* g : { impl.SmallGrid.Get(), impl.LargeGrid.Get() })
    {
      g->SetContext(grid->GetContext());
      g->SetBackendToGPU();
      g->SetRadiusArrayName("radius");
    }
    impl.SmallGrid->SetDataSet(small);
    impl.LargeGrid->SetDataSet(large);
    if (!impl.SmallGrid->Build() || !impl.LargeGrid->Build())
    {
      vtkErrorMacro(<< "Cannot voxelize (split into small and large particles): " << impl.GridError);
      return false;
    }
  }
  result.Method = useSplit ? "Gather+ScatterLarge"
    : method == GATHER     ? "Gather"
    : method == SCATTER    ? "Scatter"
                           : "ScatterSorted";
  result.GPU = gpu;
  result.Split = useSplit;

  // 4. Density and pyramid of the box.
  if (gpu)
  {
    vtkParticleGLContext* context = grid->GetContext();
    const bool atomicFloat = context->HasAtomicFloat() && !std::getenv("PARTICLEAO_NO_ATOMIC_FLOAT");
    if (method != GATHER || useSplit)
    {
      result.Atomics = atomicFloat ? "GL_NV_shader_atomic_float" : "compare-and-swap";
    }
    const long long maxBytes = context->GetMaxStorageBlockSize();
    settings.LoopBudget = particleao::LoopBudgetFor(context->GetRendererString());
    settings.SimdLanes = particleao::SimdLanesFor(context->GetRendererString());
    try
    {
      context->Run([&] {
        if (!impl.GPU)
        {
          impl.GPU.reset(new particleao::VoxelizerGPU);
        }
        const auto m = method == GATHER ? particleao::VoxelizerGPU::Method::Gather
          : method == SCATTER           ? particleao::VoxelizerGPU::Method::Scatter
                                        : particleao::VoxelizerGPU::Method::ScatterSorted;
        if (useSplit)
        {
          const particleao::VoxelizeFrame smallFrame = particleao::RestrictFrame(
            particleao::MakeVoxelizeFrame(
              voxels, impl.SmallGrid->GetLayout(), impl.SmallGrid->GetMaxRadius()), box ? box : all);
          const particleao::VoxelizeFrame largeFrame = particleao::RestrictFrame(
            particleao::MakeVoxelizeFrame(
              voxels, impl.LargeGrid->GetLayout(), impl.LargeGrid->GetMaxRadius()), box ? box : all);
          impl.GPU->VoxelizeSplit(*impl.SmallGrid->GetGPUGrid(), smallFrame,
            *impl.LargeGrid->GetGPUGrid(), largeFrame, settings, atomicFloat, maxBytes,
            result.VoxelizeMs);
        }
        else
        {
          impl.GPU->Voxelize(
            *grid->GetGPUGrid(), frame, settings, m, atomicFloat, maxBytes, result.VoxelizeMs);
        }
        impl.GPU->BuildPyramid(numberOfLevels, result.PyramidMs);
        const double r0 = particleao::NowMs();
        result.Values = impl.GPU->ReadLevels();
        result.Dims = impl.GPU->LevelDims();
        result.ReadbackMs = particleao::NowMs() - r0;
      });
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< "GPU voxelization failed: " << e.what()
                    << " The CPU backend (SetBackendToCPU()) has no GL limits.");
      impl.ReleaseGPU();
      return false;
    }
    if (method == GATHER || useSplit)
    {
      result.GatherPasses = impl.GPU->GatherPasses();
    }
    result.GPUBytes = double(grid->GetGPUBytes()) + double(impl.GPU->GPUBytes());
  }
  else
  {
    impl.ReleaseGPU();
    // Memory: refuse a grid that cannot fit, before allocating it (the kernel would throw
    // std::bad_alloc, or the system kill the process when it overcommits).
    const double need = CPUBytesPerVoxel * double(frame.Voxels.NumberOfVoxels());
    const double available = AvailableMemoryBytes();
    if (need > available)
    {
      const int fits = LargestFittingResolution(b, this->Resolution, available, box ? box : all, voxels);
      vtkErrorMacro(<< "Cannot voxelize on the CPU: a grid of " << frame.Voxels.Dims[0] << " x "
                    << frame.Voxels.Dims[1] << " x " << frame.Voxels.Dims[2] << " voxels needs "
                    << need / 1e9 << " GB (the density, its levels and the output's copy) and "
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
      const particleao::HashGridCPU& cpuGrid = *grid->GetCPUGrid();
      std::vector<float> level0;
      if (method == GATHER && cpuExact)
      {
        // Positions: the hash grid's floats (relative to its origin: what the GPU sees, so that
        // GPU and CPU differ by the formula's rounding only) while their rounding, half an ulp
        // of the largest relative coordinate (at most the grid's extent), stays below 1e-5 voxel; beyond (large grids,
        // r/h in the hundreds, where the floats alone would cost more than the 1e-5 the
        // coverage is held to), the input's doubles relative to the voxel grid's origin.
        // The hash grid's extent bounds the relative coordinates; it is laid out for the whole
        // set (vtkPParticleVoxelizer's layout hint), so every rank decides as one process.
        const particleao::HashGridLayout& layout = grid->GetLayout();
        double farthest = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          farthest = std::max(farthest, layout.Dims[a] * layout.CellSize);
        }
        const bool useDouble = farthest / voxels.Spacing * std::ldexp(1.0, -24) > 1e-5;
        std::vector<double> exact(useDouble ? 4 * cpuGrid.SortedIds.size() : 0);
        for (std::size_t p = 0; p < exact.size() / 4; ++p)
        {
          const vtkIdType id = cpuGrid.SortedIds[p];
          double x[3];
          input->GetPoint(id, x);
          for (int a = 0; a < 3; ++a)
          {
            exact[4 * p + a] = x[a] - voxels.Origin[a];
          }
          exact[4 * p + 3] = radii ? radii->GetComponent(id, 0) : this->Radius;
        }
        particleao::OctantGatherStats stats;
        level0 = particleao::GatherOctantCPU(
          cpuGrid, frame, useDouble ? exact.data() : nullptr, voxels.Spacing, &stats);
        result.CPUPositions = useDouble ? "double" : "float";
        result.CPUThreads = stats.Threads;
        result.MergedDuplicates = double(stats.MergedDuplicates);
        result.SaturatedSkips = double(stats.SaturatedSkips);
      }
      else if (method == GATHER)
      {
        level0 = particleao::GatherCPU(cpuGrid, frame, settings);
        result.CPUThreads = cpuThreads;
      }
      else
      {
        level0 = particleao::ScatterCPU(
          cpuGrid.SortedParticles.data(), cpuGrid.SortedIds.size(), frame, settings);
        result.CPUThreads = 1;
      }
      result.VoxelizeMs = particleao::NowMs() - v0;
      v0 = particleao::NowMs();
      result.Values = particleao::BuildPyramidCPU(std::move(level0), frame.Voxels.Dims, numberOfLevels);
      result.Dims = particleao::PyramidDims(frame.Voxels.Dims, numberOfLevels);
      result.PyramidMs = particleao::NowMs() - v0;
    }
    catch (const std::bad_alloc&)
    {
      result.Values.clear();
      const int fits = LargestFittingResolution(b, this->Resolution, 0.5 * need, box ? box : all, voxels);
      vtkErrorMacro(<< "Cannot voxelize on the CPU: out of memory for a grid of "
                    << frame.Voxels.Dims[0] << " x " << frame.Voxels.Dims[1] << " x "
                    << frame.Voxels.Dims[2] << " voxels (" << need / 1e9
                    << " GB); a Resolution of at most " << fits << " needs half of that.");
      return false;
    }
  }
  if (useSplit)
  {
    result.SplitRadius = split.SplitRadius;
    result.LargeParticles = double(split.Large);
  }
  return true;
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
