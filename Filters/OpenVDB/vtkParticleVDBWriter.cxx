#include "vtkParticleVDBWriter.h"

#include "ParticleAOVDBFile.h"

#include "vtkAbstractArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#ifdef _WIN32
#include <process.h>
#define particleao_getpid _getpid
#else
#include <fcntl.h>
#include <unistd.h>
#define particleao_getpid getpid
#endif

vtkStandardNewMacro(vtkParticleVDBWriter);

namespace
{
namespace fs = std::filesystem;

// One image to write, with the name its block gave it (empty when none).
struct Level
{
  vtkImageData* Image;
  std::string BlockName;
};

std::string StringField(vtkFieldData* fd, const char* name)
{
  vtkStringArray* a = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

std::string ArrayNames(vtkPointData* pd)
{
  std::string names;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    const char* name = pd->GetArrayName(a);
    names += std::string(names.empty() ? "" : ", ") + "\"" + (name ? name : "") + "\"";
  }
  return names.empty() ? "none" : names;
}

// Flush the file to the disk before the rename makes it visible under its real name, so that a
// crash right after Write() cannot leave an empty or partial file under FileName (POSIX only).
void SyncFile(const std::string& path)
{
#ifndef _WIN32
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0)
  {
    ::fsync(fd);
    ::close(fd);
  }
#else
  (void)path;
#endif
}
}

vtkParticleVDBWriter::vtkParticleVDBWriter()
{
  this->SetArrayName("density");
}

vtkParticleVDBWriter::~vtkParticleVDBWriter()
{
  this->SetFileName(nullptr);
  this->SetArrayName(nullptr);
  this->SetSource(nullptr);
}

int vtkParticleVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  // Any data object: WriteData() checks the type itself, so that a wrong input gets an error
  // that says what to connect instead of the pipeline's generic one.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

void vtkParticleVDBWriter::WriteData()
{
  this->WriteDataObject(this->GetInput());
}

void vtkParticleVDBWriter::WriteDataObject(vtkDataObject* input)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  this->NumberOfGrids = 0;
  this->NumberOfActiveVoxels = 0;
  this->FileSize = 0;
  auto fail = [this](unsigned long code) { this->SetErrorCode(code); };

  if (!this->FileName || !*this->FileName)
  {
    fail(vtkErrorCode::NoFileNameError);
    vtkErrorMacro("No file name: call SetFileName(\"density.vdb\") before Write().");
    return;
  }
  const std::string target = this->FileName;

  // 1. The images: one, or one per block.
  std::vector<Level> levels;
  const bool pyramid = vtkMultiBlockDataSet::SafeDownCast(input) != nullptr;
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    levels.push_back({ image, std::string() });
  }
  else if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(input))
  {
    for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
    {
      vtkDataObject* block = blocks->GetBlock(b);
      auto* image = vtkImageData::SafeDownCast(block);
      if (!image)
      {
        fail(vtkErrorCode::FileFormatError);
        vtkErrorMacro("Cannot write " << target << ": block " << b << " of the input is "
                                      << (block ? block->GetClassName() : "empty")
                                      << "; every block must be a vtkImageData (one grid per "
                                         "block, as vtkParticleVoxelizer's output port 1 has).");
        return;
      }
      std::string name;
      if (blocks->HasMetaData(b) && blocks->GetMetaData(b)->Has(vtkCompositeDataSet::NAME()))
      {
        name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
      }
      levels.push_back({ image, name });
    }
    if (levels.empty())
    {
      fail(vtkErrorCode::FileFormatError);
      vtkErrorMacro("Cannot write " << target << ": the input vtkMultiBlockDataSet has no "
                                                 "blocks; update the filter that makes it first.");
      return;
    }
  }
  else
  {
    fail(vtkErrorCode::FileFormatError);
    vtkErrorMacro("Cannot write " << target << ": the input is "
                                  << (input ? input->GetClassName() : "missing")
                                  << ", but vtkParticleVDBWriter writes a vtkImageData or a "
                                     "vtkMultiBlockDataSet of vtkImageData; connect "
                                     "vtkParticleVoxelizer's output port 0 (level 0) or 1 (pyramid).");
    return;
  }

  // 2. Adapt each image to a plain grid: extent, geometry, float values, names, metadata.
  vtkFieldData* inputFields = input->GetFieldData();
  const std::string coverage = StringField(inputFields, "coverage_used");
  const std::string method = StringField(inputFields, "method_used");
  const std::string backend = StringField(inputFields, "backend_used");
  const std::string source = this->Source && *this->Source
    ? std::string(this->Source)
    : (!coverage.empty() ? std::string("vtkParticleVoxelizer") : std::string(input->GetClassName()));
  const std::string baseName = this->ArrayName && *this->ArrayName ? this->ArrayName : "density";
  std::vector<particleao::VDBGrid> grids;
  std::vector<vtkSmartPointer<vtkFloatArray>> converted; // keeps float copies alive
  int level0Dims[3] = { 0, 0, 0 };
  levels[0].Image->GetDimensions(level0Dims);
  const std::int64_t resolution = *std::max_element(level0Dims, level0Dims + 3);
  for (std::size_t l = 0; l < levels.size(); ++l)
  {
    vtkImageData* image = levels[l].Image;
    const std::string where = pyramid ? "block " + std::to_string(l) + " of the input" : "the input image";
    int ext[6];
    image->GetExtent(ext);
    if (ext[1] < ext[0] || ext[3] < ext[2] || ext[5] < ext[4] || image->GetNumberOfPoints() == 0)
    {
      fail(vtkErrorCode::FileFormatError);
      vtkErrorMacro("Cannot write " << target << ": " << where << " is empty (extent " << ext[0]
                                    << ".." << ext[1] << " x " << ext[2] << ".." << ext[3] << " x "
                                    << ext[4] << ".." << ext[5]
                                    << "); update the filter that makes it before writing.");
      return;
    }
    vtkPointData* pd = image->GetPointData();
    vtkDataArray* array = this->ArrayName ? pd->GetArray(this->ArrayName) : nullptr;
    array = array ? array : pd->GetScalars();
    if (!array)
    {
      fail(vtkErrorCode::FileFormatError);
      vtkErrorMacro("Cannot write " << target << ": " << where << " has no point-data array \""
                                    << (this->ArrayName ? this->ArrayName : "")
                                    << "\" and no point scalars (its arrays: " << ArrayNames(pd)
                                    << "); SetArrayName() to the array to write.");
      return;
    }
    if (array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != image->GetNumberOfPoints())
    {
      fail(vtkErrorCode::FileFormatError);
      vtkErrorMacro("Cannot write " << target << ": array \"" << (array->GetName() ? array->GetName() : "")
                                    << "\" of " << where << " has " << array->GetNumberOfComponents()
                                    << " components and " << array->GetNumberOfTuples()
                                    << " tuples; a grid needs one component per point ("
                                    << image->GetNumberOfPoints()
                                    << "): extract one (vtkImageExtractComponents) or SetArrayName().");
      return;
    }
    auto* floats = vtkArrayDownCast<vtkFloatArray>(array);
    if (!floats)
    {
      auto copy = vtkSmartPointer<vtkFloatArray>::New();
      copy->DeepCopy(array); // converts any numeric type to float
      converted.push_back(copy);
      floats = copy;
    }

    particleao::VDBGrid grid;
    const std::string arrayName = array->GetName() && *array->GetName() ? array->GetName() : baseName;
    grid.Name = !levels[l].BlockName.empty() ? levels[l].BlockName
                                             : (l == 0 ? arrayName : arrayName + "_L" + std::to_string(l));
    std::copy(ext, ext + 6, grid.Extent);
    image->GetOrigin(grid.Origin);
    image->GetSpacing(grid.Spacing);
    vtkMatrix3x3* direction = image->GetDirectionMatrix();
    for (int i = 0; i < 9; ++i)
    {
      grid.Direction[i] = direction->GetData()[i];
    }
    grid.Values = floats->GetPointer(0);
    grid.Metadata["level"] = std::int64_t(l);
    grid.Metadata["resolution"] = resolution;
    if (grid.Spacing[0] == grid.Spacing[1] && grid.Spacing[1] == grid.Spacing[2])
    {
      grid.Metadata["voxel_size"] = grid.Spacing[0];
    }
    grid.Metadata["source"] = source;
    grid.Metadata["background_tolerance"] = this->Dense ? 0.0 : this->BackgroundTolerance;
    if (!coverage.empty())
    {
      grid.Metadata["coverage_method"] = coverage;
    }
    if (!method.empty())
    {
      grid.Metadata["voxelizer_method"] = method;
    }
    if (!backend.empty())
    {
      grid.Metadata["voxelizer_backend"] = backend;
    }
    grids.push_back(std::move(grid));
  }
  this->UpdateProgress(0.1);

  // 3. Where: a temporary file in the target's folder (so that the rename is atomic and never
  // crosses file systems), renamed onto the target only when it is complete.
  std::error_code ec;
  const fs::path targetPath(target);
  if (fs::is_directory(targetPath, ec))
  {
    fail(vtkErrorCode::CannotOpenFileError);
    vtkErrorMacro("Cannot write " << target << ": it is a folder; give a file name such as "
                                  << (targetPath / "density.vdb").string() << ".");
    return;
  }
  const fs::path folder = targetPath.has_parent_path() ? targetPath.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec))
  {
    fail(vtkErrorCode::CannotOpenFileError);
    vtkErrorMacro("Cannot write " << target << ": the folder " << folder.string()
                                  << " does not exist; create it first or choose another FileName.");
    return;
  }
  static std::atomic<unsigned> counter{ 0 };
  const std::string temporary = target + ".tmp-" + std::to_string(particleao_getpid()) + "-" +
    std::to_string(counter++);

  particleao::VDBWriteSettings settings;
  settings.BackgroundTolerance = this->BackgroundTolerance;
  settings.Dense = this->Dense;
  settings.HalfFloat = this->HalfFloat;
  settings.Creator = "ParticleAO vtkParticleVDBWriter";
  settings.FileMetadata["creator"] = settings.Creator;
  particleao::VDBWriteResult result;
  std::string error;
  const bool written = particleao::WriteVDB(temporary, grids, settings, result, error);
  this->UpdateProgress(0.9);
  if (!written)
  {
    fs::remove(temporary, ec);
    const bool exists = fs::exists(targetPath, ec);
    switch (result.Failure)
    {
      case particleao::VDBFailure::Open:
        fail(vtkErrorCode::CannotOpenFileError);
        vtkErrorMacro("Cannot write " << target << ": " << error
                                      << "; choose a folder you can write to.");
        break;
      case particleao::VDBFailure::Write:
        fail(vtkErrorCode::OutOfDiskSpaceError);
        vtkErrorMacro("Cannot write " << target << ": " << error
                                      << "; free space on the disk or choose another folder. "
                                      << (exists ? "The existing file was left unchanged."
                                                 : "No file was created."));
        break;
      default:
        fail(vtkErrorCode::UnknownError);
        vtkErrorMacro("Cannot write " << target << ": " << error << ".");
        break;
    }
    return;
  }
  SyncFile(temporary);
  fs::rename(temporary, targetPath, ec);
  if (ec)
  {
    const std::string why = ec.message();
    fs::remove(temporary, ec);
    fail(vtkErrorCode::CannotOpenFileError);
    vtkErrorMacro("Cannot write " << target << ": renaming the finished temporary file onto it "
                                     "failed ("
                                  << why << "); choose a FileName you can replace.");
    return;
  }

  this->NumberOfGrids = static_cast<int>(grids.size());
  for (std::uint64_t n : result.ActiveVoxels)
  {
    this->NumberOfActiveVoxels += static_cast<vtkIdType>(n);
  }
  this->FileSize = static_cast<vtkIdType>(fs::file_size(targetPath, ec));
  this->UpdateProgress(1.0);
}

void vtkParticleVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "BackgroundTolerance: " << this->BackgroundTolerance << "\n";
  os << indent << "HalfFloat: " << this->HalfFloat << "\n";
  os << indent << "Dense: " << this->Dense << "\n";
  os << indent << "Source: " << (this->Source ? this->Source : "(none)") << "\n";
  os << indent << "NumberOfGrids: " << this->NumberOfGrids << "\n";
  os << indent << "NumberOfActiveVoxels: " << this->NumberOfActiveVoxels << "\n";
  os << indent << "FileSize: " << this->FileSize << "\n";
}
