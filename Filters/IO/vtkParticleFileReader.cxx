#include "vtkParticleFileReader.h"

#include "ParticleAOLineReader.h"

#include "vtkCellArray.h"
#include "vtkErrorCode.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <exception>
#include <numeric>
#include <vector>

struct vtkParticleFileReader::Internals
{
  std::vector<Frame> Frames;
  bool TimeSeries = false;
  std::string ScanError; // message of a failed scan, reported by RequestData
  bool CannotOpen = false;
  int CurrentFrame = -1;
  // What the frame index was built from: rescan only when the file changes.
  std::string ScannedName;
  unsigned long ScannedSize = 0;
  long int ScannedTime = 0;
  bool Scanned = false;
};

vtkParticleFileReader::vtkParticleFileReader()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkParticleFileReader::~vtkParticleFileReader()
{
  this->SetFileName(nullptr);
}

void vtkParticleFileReader::AddFrame(const Frame& frame)
{
  this->Impl->Frames.push_back(frame);
}

bool vtkParticleFileReader::ScanFrames(particleao::LineReader&)
{
  this->AddFrame(Frame());
  return false;
}

bool vtkParticleFileReader::ScanFile(const std::string& fileName)
{
  particleao::LineReader reader(fileName);
  const bool timeSeries = this->ScanFrames(reader);
  if (this->Impl->Frames.empty())
  {
    reader.Fail("no frame found; expected at least one");
  }
  return timeSeries;
}

void vtkParticleFileReader::ReadFileFrame(
  const std::string& fileName, const Frame& frame, vtkPolyData* output)
{
  particleao::LineReader reader(fileName);
  reader.Seek({ frame.Offset, frame.Line });
  this->ReadFrame(reader, frame, output);
}

int vtkParticleFileReader::GetNumberOfFrames()
{
  return static_cast<int>(this->Impl->Frames.size());
}

double vtkParticleFileReader::GetFrameTime(int frame)
{
  const auto& frames = this->Impl->Frames;
  return (frame >= 0 && frame < static_cast<int>(frames.size())) ? frames[frame].Time : 0.0;
}

int vtkParticleFileReader::GetCurrentFrame()
{
  return this->Impl->CurrentFrame;
}

namespace
{
// Keep the points [piece N / pieces, (piece + 1) N / pieces) and their point data.
void KeepPiece(vtkPolyData* data, int piece, int pieces)
{
  const vtkIdType n = data->GetNumberOfPoints();
  const vtkIdType begin = n * piece / pieces, end = n * (piece + 1) / pieces;
  vtkNew<vtkPoints> points;
  points->SetDataType(data->GetPoints()->GetDataType());
  points->SetNumberOfPoints(end - begin);
  points->InsertPoints(0, end - begin, begin, data->GetPoints());
  vtkNew<vtkPointData> pd;
  pd->CopyAllocate(data->GetPointData(), end - begin);
  pd->CopyData(data->GetPointData(), 0, end - begin, begin);
  data->SetPoints(points);
  data->GetPointData()->ShallowCopy(pd);
}
}

int vtkParticleFileReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());

  auto& impl = *this->Impl;
  const std::string name = this->FileName ? this->FileName : "";
  const unsigned long size = name.empty() ? 0 : vtksys::SystemTools::FileLength(name);
  const long int mtime = name.empty() ? 0 : vtksys::SystemTools::ModifiedTime(name);
  if (!impl.Scanned || name != impl.ScannedName || size != impl.ScannedSize ||
    mtime != impl.ScannedTime)
  {
    impl.Frames.clear();
    impl.TimeSeries = false;
    impl.ScanError.clear();
    impl.CannotOpen = false;
    try
    {
      impl.TimeSeries = this->ScanFile(name);
      if (impl.Frames.empty())
      {
        throw particleao::ParseError(name + ": no frame found; expected at least one");
      }
    }
    catch (const particleao::ParseError& e)
    {
      impl.Frames.clear();
      impl.ScanError = e.what();
      impl.CannotOpen = e.CannotOpen;
    }
    catch (const std::exception& e)
    {
      // std::bad_alloc and the like: an error for this file, not a crash of the application.
      impl.Frames.clear();
      impl.ScanError = name + ": cannot read the file (" + e.what() + ")";
    }
    impl.Scanned = true;
    impl.ScannedName = name;
    impl.ScannedSize = size;
    impl.ScannedTime = mtime;
  }

  if (impl.TimeSeries && !impl.Frames.empty())
  {
    std::vector<double> times(impl.Frames.size());
    std::transform(impl.Frames.begin(), impl.Frames.end(), times.begin(),
      [](const Frame& f) { return f.Time; });
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
      static_cast<int>(times.size()));
    double range[2] = { times.front(), times.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkParticleFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  auto& impl = *this->Impl;
  impl.CurrentFrame = -1;

  // Errors are reported here, once per update, and the request still succeeds: returning 0
  // would add the executive's own error message after ours.
  if (!impl.ScanError.empty())
  {
    vtkErrorMacro(<< impl.ScanError);
    this->SetErrorCode(
      impl.CannotOpen ? vtkErrorCode::CannotOpenFileError : vtkErrorCode::FileFormatError);
    return 1;
  }
  if (impl.Frames.empty())
  {
    return 1;
  }

  // The frame of the requested time: the last one not after it (VTK readers' convention).
  std::size_t index = 0;
  if (impl.TimeSeries && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    auto after = std::upper_bound(impl.Frames.begin(), impl.Frames.end(), t,
      [](double value, const Frame& f) { return value < f.Time; });
    index = after == impl.Frames.begin()
      ? 0
      : static_cast<std::size_t>(std::distance(impl.Frames.begin(), after) - 1);
  }
  const Frame& frame = impl.Frames[index];

  try
  {
    this->ReadFileFrame(this->FileName, frame, output);
  }
  catch (const particleao::ParseError& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(
      e.CannotOpen ? vtkErrorCode::CannotOpenFileError : vtkErrorCode::FileFormatError);
    return 1;
  }
  catch (const std::exception& e)
  {
    // std::bad_alloc and the like: an error for this file, not a crash of the application.
    output->Initialize();
    vtkErrorMacro(<< this->FileName << ": cannot read the file (" << e.what() << ")");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }

  // Piece p of n (MPI ranks, streaming): the particles [p N / n, (p + 1) N / n) in file order.
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (pieces > 1 && output->GetPoints())
  {
    const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    KeepPiece(output, piece, pieces);
  }

  // One vertex per point: offsets 0..n and connectivity 0..n-1, built without a cell loop.
  if (!output->GetPoints())
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    output->SetPoints(points);
  }
  const vtkIdType n = output->GetNumberOfPoints();
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(n + 1);
  std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkIdType(0));
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(n);
  std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType(0));
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  output->SetVerts(verts);

  if (impl.TimeSeries)
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), frame.Time);
  }
  impl.CurrentFrame = static_cast<int>(index);
  return 1;
}

void vtkParticleFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfFrames: " << this->Impl->Frames.size() << "\n";
  os << indent << "TimeSeries: " << (this->Impl->TimeSeries ? "yes" : "no") << "\n";
  os << indent << "CurrentFrame: " << this->Impl->CurrentFrame << "\n";
}
