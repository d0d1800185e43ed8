#include "vtkPParticleVDBWriter.h"

#include "ParticleAOGatherPieces.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkPParticleVDBWriter);
vtkCxxSetObjectMacro(vtkPParticleVDBWriter, Controller, vtkMultiProcessController);

vtkPParticleVDBWriter::vtkPParticleVDBWriter()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkPParticleVDBWriter::~vtkPParticleVDBWriter()
{
  this->SetController(nullptr);
}

vtkTypeBool vtkPParticleVDBWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()) && this->Controller &&
    this->Controller->GetNumberOfProcesses() > 1)
  {
    vtkInformation* in = inInfo[0]->GetInformationObject(0);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), this->Controller->GetLocalProcessId());
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), this->Controller->GetNumberOfProcesses());
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inInfo, outInfo);
}

namespace
{
// One image's pieces joined on rank 0 (collective). A rank sends its extent, origin, spacing
// and the values of `arrayName` (else the active scalars) as floats; an empty piece sends an
// empty extent. Rank 0 returns the whole image (nullptr elsewhere, or when no rank had data).
vtkSmartPointer<vtkImageData> JoinPieces(
  vtkMultiProcessController* c, vtkImageData* piece, const char* arrayName)
{
  const int ranks = c->GetNumberOfProcesses();
  std::vector<double> geometry(7, 0.0); // origin (3), spacing (3), has-values
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<float> values;
  std::string name = "density";
  if (piece)
  {
    vtkPointData* pd = piece->GetPointData();
    vtkDataArray* a = arrayName ? pd->GetArray(arrayName) : nullptr;
    a = a ? a : pd->GetScalars();
    if (a && a->GetNumberOfTuples() == piece->GetNumberOfPoints() && piece->GetNumberOfPoints() > 0)
    {
      piece->GetExtent(extent);
      piece->GetOrigin(&geometry[0]);
      piece->GetSpacing(&geometry[3]);
      geometry[6] = 1.0;
      name = a->GetName() ? a->GetName() : name;
      values.resize(static_cast<std::size_t>(a->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        values[i] = static_cast<float>(a->GetComponent(i, 0));
      }
    }
  }
  std::vector<double> geometries(7 * std::size_t(ranks));
  c->Gather(geometry.data(), geometries.data(), 7, 0);
  // The union of the extents; geometry from the first piece with data.
  int whole[6];
  std::vector<float> joinedValues = particleao::GatherPiecesOnRank0(c, extent, values, whole, true);
  if (c->GetLocalProcessId() != 0 || joinedValues.empty())
  {
    return nullptr;
  }
  int first = 0;
  while (geometries[7 * std::size_t(first) + 6] == 0.0)
  {
    ++first;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(whole);
  image->SetOrigin(&geometries[7 * std::size_t(first)]);
  image->SetSpacing(&geometries[7 * std::size_t(first) + 3]);
  vtkNew<vtkFloatArray> joined;
  joined->SetName(name.c_str());
  joined->SetNumberOfValues(image->GetNumberOfPoints());
  std::copy(joinedValues.begin(), joinedValues.end(), joined->GetPointer(0));
  image->GetPointData()->SetScalars(joined);
  return image;
}
}

void vtkPParticleVDBWriter::WriteData()
{
  vtkMultiProcessController* c = this->Controller;
  if (!c || c->GetNumberOfProcesses() <= 1)
  {
    this->Superclass::WriteData();
    return;
  }
  // The same structure on every rank (the pipeline makes it so): one image or N blocks.
  vtkDataObject* input = this->GetInput();
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(input);
  int count = blocks ? int(blocks->GetNumberOfBlocks()) : 1, most = count;
  c->AllReduce(&count, &most, 1, vtkCommunicator::MAX_OP);
  vtkSmartPointer<vtkDataObject> joined;
  if (blocks)
  {
    auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    mb->SetNumberOfBlocks(static_cast<unsigned int>(most));
    for (int b = 0; b < most; ++b)
    {
      vtkImageData* piece = b < count ? vtkImageData::SafeDownCast(blocks->GetBlock(b)) : nullptr;
      vtkSmartPointer<vtkImageData> image = JoinPieces(c, piece, this->ArrayName);
      mb->SetBlock(static_cast<unsigned int>(b), image);
      if (b < count && blocks->HasMetaData(b) && blocks->GetMetaData(b)->Has(vtkCompositeDataSet::NAME()))
      {
        mb->GetMetaData(static_cast<unsigned int>(b))
          ->Set(vtkCompositeDataSet::NAME(), blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
      }
    }
    joined = mb;
  }
  else
  {
    joined = JoinPieces(c, vtkImageData::SafeDownCast(input), this->ArrayName);
  }
  // Rank 0 writes (its error messages are the serial writer's); the verdict goes to every rank.
  double verdict[4] = { 0, 0, 0, 0 }; // error code, grids, active voxels, bytes
  if (c->GetLocalProcessId() == 0)
  {
    if (joined && input)
    {
      joined->GetFieldData()->ShallowCopy(input->GetFieldData());
    }
    this->WriteDataObject(joined ? joined.Get() : input);
    verdict[0] = double(this->GetErrorCode());
    verdict[1] = this->NumberOfGrids;
    verdict[2] = double(this->NumberOfActiveVoxels);
    verdict[3] = double(this->FileSize);
  }
  c->Broadcast(verdict, 4, 0);
  if (c->GetLocalProcessId() != 0)
  {
    this->SetErrorCode(static_cast<unsigned long>(verdict[0]));
    this->NumberOfGrids = int(verdict[1]);
    this->NumberOfActiveVoxels = vtkIdType(verdict[2]);
    this->FileSize = vtkIdType(verdict[3]);
    if (verdict[0] != vtkErrorCode::NoError)
    {
      vtkErrorMacro("Rank 0 could not write " << (this->FileName ? this->FileName : "(no file name)")
                                              << " (its error says why).");
    }
  }
}

void vtkPParticleVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
}
