#include "vtkParticleHashGrid.h"

#include "ParticleAOHashGridKernels.h"
#include "ParticleAOParticles.h"
#include "ParticleAOTimer.h"
#include "ParticleAOVoxelizerKernels.h" // MergeDuplicates, CPUThreads
#include "vtkParticleGLContext.h"

#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkParticleHashGrid);

struct vtkParticleHashGrid::Internals
{
  vtkSmartPointer<vtkPointSet> DataSet;
  vtkSmartPointer<vtkParticleGLContext> Context;
  particleao::HashGridLayout Layout;
  std::size_t Count = 0;
  double MaxRadius = 0.0;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  vtkMTimeType BuildTime = 0; // max(this, data) MTime at the last successful build
  bool Built = false;
  particleao::HashGridCPU CPU;
  std::unique_ptr<particleao::HashGridGPU> GPU; // created and destroyed in Context
  vtkSmartPointer<vtkIdTypeArray> CellStarts;
  vtkSmartPointer<vtkIdTypeArray> SortedIds;
  vtkSmartPointer<vtkFloatArray> SortedParticles;
  // MergeDuplicates: per particle of the GPU grid, its multiplicity and its input id (both empty
  // when nothing was merged).
  std::vector<std::uint32_t> Multiplicities;
  std::vector<std::uint32_t> KeptIds;

  void ReleaseGPU()
  {
    if (this->GPU && this->Context)
    {
      this->Context->Run([this] { this->GPU.reset(); });
    }
    this->GPU.reset();
  }
};

vtkParticleHashGrid::vtkParticleHashGrid()
  : Impl(new Internals)
{
}

vtkParticleHashGrid::~vtkParticleHashGrid()
{
  this->Impl->ReleaseGPU();
}

void vtkParticleHashGrid::SetDataSet(vtkPointSet* points)
{
  if (this->Impl->DataSet != points)
  {
    this->Impl->DataSet = points;
    this->Modified();
  }
}

vtkPointSet* vtkParticleHashGrid::GetDataSet()
{
  return this->Impl->DataSet;
}

void vtkParticleHashGrid::SetContext(vtkParticleGLContext* context)
{
  if (this->Impl->Context != context)
  {
    this->Impl->ReleaseGPU();
    this->Impl->Context = context;
    this->Impl->Built = false;
    this->Modified();
  }
}

vtkParticleGLContext* vtkParticleHashGrid::GetContext()
{
  if (!this->Impl->Context)
  {
    this->Impl->Context = vtkParticleGLContext::GetGlobal();
  }
  return this->Impl->Context;
}

namespace
{
template <typename T>
vtkSmartPointer<vtkIdTypeArray> ToIdArray(const std::vector<T>& values, const char* name)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(values[i]));
  }
  return array;
}
}

void vtkParticleHashGrid::SetLayoutHint(const double sphereBounds[6], double maxRadius, vtkIdType count)
{
  if (!this->UseLayoutHint || !std::equal(sphereBounds, sphereBounds + 6, this->HintBounds) ||
    maxRadius != this->HintMaxRadius || count != this->HintCount)
  {
    std::copy(sphereBounds, sphereBounds + 6, this->HintBounds);
    this->HintMaxRadius = maxRadius;
    this->HintCount = count;
    this->UseLayoutHint = true;
    this->Modified();
  }
}

void vtkParticleHashGrid::ClearLayoutHint()
{
  if (this->UseLayoutHint)
  {
    this->UseLayoutHint = false;
    this->Modified();
  }
}

bool vtkParticleHashGrid::Build()
{
  BuildStatus status;
  const bool built = this->Build(status);
  for (const std::string& warning : status.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!built)
  {
    vtkErrorMacro(<< status.Error);
  }
  return built;
}

bool vtkParticleHashGrid::Build(BuildStatus& status)
{
  Internals& impl = *this->Impl;
  status = BuildStatus();
  vtkMTimeType mtime = this->GetMTime();
  if (impl.DataSet)
  {
    mtime = std::max(mtime, impl.DataSet->GetMTime());
  }
  if (impl.Built && impl.BuildTime == mtime)
  {
    return true;
  }
  impl.Built = false;
  impl.CellStarts = nullptr;
  impl.SortedIds = nullptr;
  impl.SortedParticles = nullptr;
  impl.Multiplicities.clear();
  impl.KeptIds.clear();
  this->BackendUsed.clear();
  this->UploadTime = this->HashTime = this->ScanTime = this->SortTime = 0.0;

  // Particles relative to the bounds' minimum, validated.
  const double t0 = particleao::NowMs();
  // With a layout hint, relative to the hinted box's minimum (the whole set's origin).
  const bool hint = this->UseLayoutHint && this->HintBounds[0] <= this->HintBounds[1];
  const double hintOrigin[3] = { this->HintBounds[0], this->HintBounds[2], this->HintBounds[4] };
  particleao::ParticleSet particles;
  std::string error;
  if (!particleao::ExtractParticles(impl.DataSet, this->RadiusArrayName.c_str(), this->Radius,
        hint ? hintOrigin : nullptr, particles, error))
  {
    status.Error = "Cannot build the hash grid: " + error;
    return false;
  }
  particleao::HashGridSettings settings;
  settings.CellSize = this->CellSize;
  settings.MaxNumberOfCells = static_cast<std::size_t>(this->MaxNumberOfCells);
  std::string warning;
  impl.Layout = hint
    ? particleao::ComputeHashGridLayout(this->HintBounds,
        std::max(this->HintMaxRadius, particles.MaxRadius), std::size_t(this->HintCount), settings, warning)
    : particleao::ComputeHashGridLayout(
        particles.Bounds, particles.MaxRadius, particles.Count, settings, warning);
  if (particles.Count == 0 && !hint)
  {
    for (int a = 0; a < 3; ++a)
    {
      impl.Layout.Origin[a] = 0.0;
    }
  }
  if (!warning.empty())
  {
    status.Warnings.push_back(warning);
  }
  impl.Count = particles.Count;
  impl.MaxRadius = hint ? std::max(this->HintMaxRadius, particles.MaxRadius) : particles.MaxRadius;
  std::copy(particles.Bounds, particles.Bounds + 6, impl.Bounds);
  const double prepare = particleao::NowMs() - t0;

  // Backend: the GPU unless told otherwise or no context can be made.
  bool useGPU = this->Backend != CPU;
  if (useGPU && !this->GetContext()->Initialize())
  {
    if (this->Backend == GPU)
    {
      status.Error = std::string("The GPU backend was requested but no OpenGL 4.3 context could "
                                 "be made:\n") +
        impl.Context->GetFailureReason() + "Use SetBackendToCPU() or SetBackendToAuto().";
      return false;
    }
    status.Warnings.push_back(
      std::string("No OpenGL 4.3 context could be made, using the CPU backend:\n") +
      impl.Context->GetFailureReason());
    useGPU = false;
  }

  particleao::HashGridTimes times;
  double mergeMs = 0.0; // MergeDuplicates on the host, counted with the upload
  if (useGPU)
  {
    const long long maxBytes = impl.Context->GetMaxStorageBlockSize();
    // Identical spheres merged on the host: the CPU counting sort, then the CPU Exact kernel's
    // per-cell duplicate detection; the GPU grid is built from the kept spheres.
    std::vector<float> kept;
    const double m0 = particleao::NowMs();
    if (this->MergeDuplicates && particles.Count > 1)
    {
      particleao::HashGridCPU cpu;
      particleao::HashGridTimes cpuTimes;
      cpu.Build(particles.XYZR.data(), particles.Count, impl.Layout, cpuTimes);
      const particleao::UniqueSpheres unique =
        particleao::MergeDuplicates(cpu, nullptr, particleao::CPUThreads());
      if (unique.Index.size() < particles.Count)
      {
        kept.resize(4 * unique.Index.size());
        impl.KeptIds.resize(unique.Index.size());
        for (std::size_t u = 0; u < unique.Index.size(); ++u)
        {
          const std::uint32_t id = cpu.SortedIds[unique.Index[u]];
          impl.KeptIds[u] = id;
          std::copy_n(particles.XYZR.data() + 4 * std::size_t(id), 4, kept.data() + 4 * u);
        }
        impl.Multiplicities = unique.Count;
      }
    }
    mergeMs = particleao::NowMs() - m0;
    const float* upload = kept.empty() ? particles.XYZR.data() : kept.data();
    const std::size_t uploadCount = kept.empty() ? particles.Count : kept.size() / 4;
    try
    {
      impl.Context->Run([&] {
        if (!impl.GPU)
        {
          impl.GPU.reset(new particleao::HashGridGPU);
        }
        impl.GPU->Build(upload, uploadCount, impl.Layout, maxBytes, times);
      });
    }
    catch (const std::exception& e)
    {
      status.Error = std::string("GPU hash grid failed: ") + e.what() +
        " The CPU backend (SetBackendToCPU()) has no GL limits.";
      impl.ReleaseGPU();
      return false;
    }
    impl.CPU = particleao::HashGridCPU();
    this->BackendUsed = "GPU";
  }
  else
  {
    impl.ReleaseGPU();
    impl.CPU.Build(particles.XYZR.data(), particles.Count, impl.Layout, times);
    this->BackendUsed = "CPU";
  }
  this->UploadTime = prepare + mergeMs + times.Upload;
  this->HashTime = times.Hash;
  this->ScanTime = times.Scan;
  this->SortTime = times.Sort;
  impl.Built = true;
  impl.BuildTime = mtime;
  return true;
}

void vtkParticleHashGrid::GetDimensions(int dims[3])
{
  std::copy(this->Impl->Layout.Dims, this->Impl->Layout.Dims + 3, dims);
}

void vtkParticleHashGrid::GetOrigin(double origin[3])
{
  std::copy(this->Impl->Layout.Origin, this->Impl->Layout.Origin + 3, origin);
}

double vtkParticleHashGrid::GetCellSize()
{
  return this->Impl->Built ? this->Impl->Layout.CellSize : this->CellSize;
}

vtkIdType vtkParticleHashGrid::GetNumberOfCells()
{
  return this->Impl->Built ? static_cast<vtkIdType>(this->Impl->Layout.NumberOfCells()) : 0;
}

vtkIdType vtkParticleHashGrid::GetNumberOfParticles()
{
  return this->Impl->Built ? static_cast<vtkIdType>(this->Impl->Count) : 0;
}

vtkIdTypeArray* vtkParticleHashGrid::GetCellStarts()
{
  Internals& impl = *this->Impl;
  if (!impl.CellStarts && impl.Built)
  {
    if (impl.GPU)
    {
      std::vector<std::uint32_t> starts;
      impl.Context->Run([&] { starts = impl.GPU->ReadCellStarts(); });
      impl.CellStarts = ToIdArray(starts, "CellStarts");
    }
    else
    {
      impl.CellStarts = ToIdArray(impl.CPU.CellStarts, "CellStarts");
    }
  }
  return impl.CellStarts;
}

vtkIdTypeArray* vtkParticleHashGrid::GetSortedIds()
{
  Internals& impl = *this->Impl;
  if (!impl.SortedIds && impl.Built)
  {
    if (impl.GPU)
    {
      std::vector<std::uint32_t> ids;
      impl.Context->Run([&] { ids = impl.GPU->ReadSortedIds(); });
      for (std::uint32_t& id : ids)
      {
        id = impl.KeptIds.empty() ? id : impl.KeptIds[id]; // the kept sphere's input id
      }
      impl.SortedIds = ToIdArray(ids, "SortedIds");
    }
    else
    {
      impl.SortedIds = ToIdArray(impl.CPU.SortedIds, "SortedIds");
    }
  }
  return impl.SortedIds;
}

vtkFloatArray* vtkParticleHashGrid::GetSortedParticles()
{
  Internals& impl = *this->Impl;
  if (!impl.SortedParticles && impl.Built)
  {
    std::vector<float> values;
    if (impl.GPU)
    {
      impl.Context->Run([&] { values = impl.GPU->ReadSortedParticles(); });
    }
    else
    {
      values = impl.CPU.SortedParticles;
    }
    impl.SortedParticles = vtkSmartPointer<vtkFloatArray>::New();
    impl.SortedParticles->SetName("SortedParticles");
    impl.SortedParticles->SetNumberOfComponents(4);
    impl.SortedParticles->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / 4));
    std::copy(values.begin(), values.end(), impl.SortedParticles->GetPointer(0));
  }
  return impl.SortedParticles;
}

vtkIdType vtkParticleHashGrid::GetGPUBytes()
{
  Internals& impl = *this->Impl;
  return impl.GPU ? static_cast<vtkIdType>(impl.GPU->GPUBytes()) : 0;
}

particleao::HashGridGPU* vtkParticleHashGrid::GetGPUGrid()
{
  return this->Impl->Built ? this->Impl->GPU.get() : nullptr;
}

const std::vector<std::uint32_t>& vtkParticleHashGrid::GetMultiplicities()
{
  return this->Impl->Multiplicities;
}

vtkIdType vtkParticleHashGrid::GetMergedDuplicates()
{
  return this->Impl->KeptIds.empty() ? 0 : vtkIdType(this->Impl->Count - this->Impl->KeptIds.size());
}

const particleao::HashGridCPU* vtkParticleHashGrid::GetCPUGrid()
{
  return (this->Impl->Built && !this->Impl->GPU) ? &this->Impl->CPU : nullptr;
}

const particleao::HashGridLayout& vtkParticleHashGrid::GetLayout()
{
  return this->Impl->Layout;
}

double vtkParticleHashGrid::GetMaxRadius()
{
  return this->Impl->Built ? this->Impl->MaxRadius : 0.0;
}

void vtkParticleHashGrid::GetParticleBounds(double bounds[6])
{
  std::copy(this->Impl->Bounds, this->Impl->Bounds + 6, bounds);
}

void vtkParticleHashGrid::ReleaseResources()
{
  this->Impl->ReleaseGPU();
  this->Impl->CPU = particleao::HashGridCPU();
  this->Impl->CellStarts = nullptr;
  this->Impl->SortedIds = nullptr;
  this->Impl->SortedParticles = nullptr;
  this->Impl->Multiplicities.clear();
  this->Impl->KeptIds.clear();
  this->Impl->Built = false;
}

void vtkParticleHashGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataSet: " << this->Impl->DataSet.GetPointer() << "\n";
  os << indent << "RadiusArrayName: " << this->RadiusArrayName << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "CellSize: " << this->CellSize << " (used: " << this->Impl->Layout.CellSize
     << ")\n";
  os << indent << "MaxNumberOfCells: " << this->MaxNumberOfCells << "\n";
  os << indent << "Backend: " << (this->Backend == GPU ? "GPU" : this->Backend == CPU ? "CPU" : "Auto")
     << "\n";
  os << indent << "BackendUsed: " << this->BackendUsed << "\n";
  os << indent << "Dimensions: " << this->Impl->Layout.Dims[0] << " " << this->Impl->Layout.Dims[1]
     << " " << this->Impl->Layout.Dims[2] << "\n";
  os << indent << "Times (ms): upload " << this->UploadTime << ", hash " << this->HashTime
     << ", scan " << this->ScanTime << ", sort " << this->SortTime << "\n";
}
