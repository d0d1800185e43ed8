#include "vtkPParticleVoxelizer.h"

#include "ParticleAOParticleExchange.h"
#include "ParticleAOParticles.h"
#include "ParticleAOTimer.h"
#include "ParticleAOVoxelGrid.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPParticleVoxelizer);
vtkCxxSetObjectMacro(vtkPParticleVoxelizer, Controller, vtkMultiProcessController);

vtkPParticleVoxelizer::vtkPParticleVoxelizer()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkPParticleVoxelizer::~vtkPParticleVoxelizer()
{
  this->SetController(nullptr);
}

bool vtkPParticleVoxelizer::IsParallel()
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

namespace
{
using Extent = std::array<int, 6>;

bool Empty(const Extent& e)
{
  return e[0] > e[1] || e[2] > e[3] || e[4] > e[5];
}

// This rank's particles, validated as the hash grid does (same doubles for the bounds).
bool LocalParticles(vtkPointSet* input, vtkDataArray* radii, double radius,
  particleao::ParticleSet& local, std::string& error)
{
  return particleao::ExtractParticles(
    input, radii && radii->GetName() ? radii->GetName() : "", radius, nullptr, local, error);
}

// Piece `rank` of `n` of a whole extent, as the executive splits it (vtkExtentTranslator).
Extent PieceOf(const Extent& whole, int rank, int n)
{
  vtkNew<vtkExtentTranslator> t;
  Extent e;
  t->PieceToExtentThreadSafe(rank, n, 0, const_cast<int*>(whole.data()), e.data(),
    vtkExtentTranslator::BLOCK_MODE, 0);
  return e;
}
}

int vtkPParticleVoxelizer::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->IsParallel())
  {
    return this->Superclass::RequestInformation(request, inputVector, outputVector);
  }
  // The grid is global: every rank brings its piece up to date and the ranks reduce their boxes
  // (collective; ParaView runs this pass on every rank).
  double b[6] = { 0, 1, 0, 1, 0, 1 };
  if (this->UseBounds)
  {
    std::copy(this->Bounds, this->Bounds + 6, b);
  }
  else
  {
    if (this->GetNumberOfInputConnections(0) > 0)
    {
      this->GetInputAlgorithm(0, 0)->UpdatePiece(
        this->Controller->GetLocalProcessId(), this->Controller->GetNumberOfProcesses(), 0);
    }
    vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
    particleao::ParticleSet local;
    std::string error;
    const bool ok = input && LocalParticles(input, this->GetInputArrayToProcess(0, input), this->Radius, local, error);
    particleao::GlobalParticles all;
    // No particles on any rank (an empty frame): the empty box, so the grid is the one voxel
    // that RequestData makes (a unit box here would split 72³ voxels that the data lacks).
    if (particleao::ReduceParticles(this->Controller, ok, local.Bounds, local.MaxRadius,
          ok ? vtkIdType(local.Count) : 0, all))
    {
      std::copy(all.SphereBounds, all.SphereBounds + 6, b);
    }
  }
  const particleao::VoxelGridLayout grid = particleao::ComputeVoxelGrid(b, this->Resolution);
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int whole[6] = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  const double h = grid.Spacing;
  const double origin[3] = { grid.Origin[0] + h / 2, grid.Origin[1] + h / 2, grid.Origin[2] + h / 2 };
  const double spacing[3] = { h, h, h };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
  return 1;
}

int vtkPParticleVoxelizer::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->IsParallel())
  {
    return this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  }
  // This rank's piece of the particles; the exchange brings the rest that it needs.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), this->Controller->GetLocalProcessId());
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), this->Controller->GetNumberOfProcesses());
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

int vtkPParticleVoxelizer::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->IsParallel())
  {
    return this->Superclass::RequestData(request, inputVector, outputVector);
  }
  vtkMultiProcessController* c = this->Controller;
  const int rank = c->GetLocalProcessId(), ranks = c->GetNumberOfProcesses();
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkMultiBlockDataSet* levels = vtkMultiBlockDataSet::GetData(outputVector, 1);
  const double t0 = particleao::NowMs();
  this->UpdateProgress(0.0);

  // 1. Agree on the grid: the box of all spheres, the largest radius, the count.
  vtkDataArray* radii = this->GetInputArrayToProcess(0, input);
  particleao::ParticleSet local;
  std::string error;
  const bool ok = LocalParticles(input, radii, this->Radius, local, error);
  particleao::GlobalParticles all;
  if (!particleao::ReduceParticles(
        c, ok, local.Bounds, local.MaxRadius, ok ? vtkIdType(local.Count) : 0, all))
  {
    if (!ok)
    {
      vtkErrorMacro(<< "Cannot voxelize (rank " << rank << "): " << error);
    }
    else
    {
      vtkErrorMacro(<< "Cannot voxelize: another rank's particles are invalid (its error names them).");
    }
    return 0;
  }
  local = particleao::ParticleSet(); // only its figures were needed
  double b[6];
  std::copy(this->UseBounds ? this->Bounds : all.SphereBounds,
    (this->UseBounds ? this->Bounds : all.SphereBounds) + 6, b);
  const particleao::VoxelGridLayout grid = particleao::ComputeVoxelGrid(b, this->Resolution);
  const double reduceMs = particleao::NowMs() - t0;

  // 2. This rank's share of each level. Level 0: for a piece request (ParaView's, UpdatePiece)
  // the extent translator's piece of this grid, else the requested extent within it. Levels
  // 1..K: the extent translator's split of the level, while the level is large and the shares are
  // at least 2^K voxels wide (so that widening them to multiples of 2^K costs little).
  // Not the executive's UPDATE_EXTENT for a piece: it is a piece of the grid RequestInformation
  // advertised, that of the data it saw (the input updated without a time: a series' first
  // frame), and stays so after another frame's grid differs. The pipeline information is
  // corrected to this grid (as the serial filter does).
  const Extent whole = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  Extent e0 = PieceOf(whole, rank, ranks);
  const bool pieceRequest =
    outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) == ranks &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) == rank;
  if (!pieceRequest && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), e0.data());
    for (int a = 0; a < 3; ++a)
    {
      e0[2 * a] = std::max(e0[2 * a], whole[2 * a]);
      e0[2 * a + 1] = std::min(e0[2 * a + 1], whole[2 * a + 1]);
    }
  }
  {
    const double h = grid.Spacing;
    const double origin[3] = { grid.Origin[0] + h / 2, grid.Origin[1] + h / 2, grid.Origin[2] + h / 2 };
    const double spacing[3] = { h, h, h };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole.data(), 6);
    outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
    outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  }
  if (Empty(e0))
  {
    e0 = { 0, -1, 0, -1, 0, -1 };
  }
  const std::vector<std::array<int, 3>> dims = particleao::PyramidDims(grid.Dims, this->NumberOfLevels);
  int width = VTK_INT_MAX, minWidth = VTK_INT_MAX;
  for (int a = 0; a < 3 && !Empty(e0); ++a)
  {
    width = std::min(width, e0[2 * a + 1] - e0[2 * a] + 1);
  }
  c->AllReduce(&width, &minWidth, 1, vtkCommunicator::MIN_OP);
  int K = 0;
  while (K + 1 < int(dims.size()) &&
    double(dims[K + 1][0]) * dims[K + 1][1] * dims[K + 1][2] > double(this->GatherVoxels) &&
    (2 << K) <= minWidth)
  {
    ++K;
  }
  std::vector<Extent> shares(static_cast<std::size_t>(K + 1));
  shares[0] = e0;
  Extent cover = { 0, -1, 0, -1, 0, -1 };
  for (int l = 0; l <= K; ++l)
  {
    if (l > 0)
    {
      const Extent wl = { 0, dims[l][0] - 1, 0, dims[l][1] - 1, 0, dims[l][2] - 1 };
      shares[l] = PieceOf(wl, rank, ranks);
    }
    if (Empty(shares[l]))
    {
      continue;
    }
    for (int a = 0; a < 3; ++a) // the level-0 voxels under the share
    {
      const int lo = shares[l][2 * a] << l, hi = ((shares[l][2 * a + 1] + 1) << l) - 1;
      cover[2 * a] = Empty(cover) ? lo : std::min(cover[2 * a], lo);
      cover[2 * a + 1] = Empty(cover) ? hi : std::max(cover[2 * a + 1], hi);
    }
  }
  if (!Empty(cover))
  {
    for (int a = 0; a < 3; ++a) // widened to multiples of 2^K, within the grid
    {
      cover[2 * a] = (cover[2 * a] >> K) << K;
      cover[2 * a + 1] = std::min(whole[2 * a + 1], (((cover[2 * a + 1] >> K) + 1) << K) - 1);
    }
  }

  // 3. Ghost particles: every rank's particles within the cover grown by the largest radius
  // (and one voxel, for the kernels' float rounding).
  const double e1 = particleao::NowMs();
  particleao::Box mine = { 0, -1, 0, -1, 0, -1 };
  if (!Empty(cover))
  {
    const double margin = all.MaxRadius + grid.Spacing;
    for (int a = 0; a < 3; ++a)
    {
      mine[2 * a] = grid.Origin[a] + cover[2 * a] * grid.Spacing - margin;
      mine[2 * a + 1] = grid.Origin[a] + (cover[2 * a + 1] + 1) * grid.Spacing + margin;
    }
  }
  vtkIdType ghosts = 0;
  vtkSmartPointer<vtkPolyData> particles = particleao::ExchangeParticles(
    c, input, radii, this->Radius, particleao::GatherBoxes(c, mine), ghosts);
  const double exchangeMs = particleao::NowMs() - e1;
  this->UpdateProgress(0.2);

  // 4. Level 0 of the cover and its levels 1..K, laid out as for all particles.
  Result result;
  bool done = true;
  if (!Empty(cover))
  {
    WholeSet set;
    std::copy(all.SphereBounds, all.SphereBounds + 6, set.SphereBounds);
    set.MaxRadius = all.MaxRadius;
    set.Count = all.Count;
    done = this->VoxelizeBox(particles, b, cover.data(), K + 1, &set, result);
  }
  particles = nullptr;
  if (!particleao::AllRanksOK(c, done))
  {
    if (done)
    {
      vtkErrorMacro(<< "Cannot voxelize: another rank failed (its error says why).");
    }
    return 0;
  }
  this->UpdateProgress(0.8);

  // 5. The shares, cut out of the cover's levels.
  std::vector<std::vector<float>> pieces(static_cast<std::size_t>(K + 1));
  for (int l = 0; l <= K && !Empty(cover); ++l)
  {
    if (Empty(shares[l]))
    {
      continue;
    }
    Extent in;
    for (int a = 0; a < 3; ++a)
    {
      in[2 * a] = shares[l][2 * a] - (cover[2 * a] >> l);
      in[2 * a + 1] = shares[l][2 * a + 1] - (cover[2 * a] >> l);
    }
    const int d[3] = { result.Dims[l][0], result.Dims[l][1], result.Dims[l][2] };
    pieces[l] = particleao::CropBox(result.Values[l], d, in.data());
  }
  result.Values.clear();

  // 6. The coarse levels on rank 0: level K's shares gathered, then reduced further.
  const double g0 = particleao::NowMs();
  std::vector<std::vector<float>> coarse;
  if (K + 1 < int(dims.size()))
  {
    std::vector<float> send(6);
    std::copy(shares[K].begin(), shares[K].end(), send.begin()); // exact: extents < 2^24
    if (!Empty(shares[K]))
    {
      send.insert(send.end(), pieces[K].begin(), pieces[K].end());
    }
    vtkIdType length = static_cast<vtkIdType>(send.size());
    std::vector<vtkIdType> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
    c->Gather(&length, lengths.data(), 1, 0);
    vtkIdType total = 0;
    for (int r = 0; r < ranks; ++r)
    {
      offsets[r] = total;
      total += lengths[r];
    }
    std::vector<float> received(rank == 0 ? static_cast<std::size_t>(total) : 0);
    c->GatherV(send.data(), rank == 0 ? received.data() : nullptr, length, lengths.data(),
      offsets.data(), 0);
    if (rank == 0)
    {
      const std::array<int, 3>& dk = dims[K];
      std::vector<float> levelK(std::size_t(dk[0]) * dk[1] * dk[2], 0.0f);
      for (int r = 0; r < ranks; ++r)
      {
        const float* p = received.data() + offsets[r];
        Extent e;
        std::transform(p, p + 6, e.begin(), [](float v) { return int(v); });
        if (Empty(e))
        {
          continue;
        }
        p += 6;
        for (int k = e[4]; k <= e[5]; ++k)
        {
          for (int j = e[2]; j <= e[3]; ++j)
          {
            const int n = e[1] - e[0] + 1;
            std::copy(p, p + n, levelK.begin() + (e[0] + std::size_t(dk[0]) * (j + std::size_t(dk[1]) * k)));
            p += n;
          }
        }
      }
      const int kd[3] = { dk[0], dk[1], dk[2] };
      coarse = particleao::BuildPyramidCPU(std::move(levelK), kd, int(dims.size()) - K);
    }
  }
  const double gatherMs = particleao::NowMs() - g0;

  // 7. Outputs: port 0 this rank's share of level 0, port 1 every level's share.
  const double g[7] = { grid.Origin[0], grid.Origin[1], grid.Origin[2], grid.Spacing,
    double(grid.Dims[0]), double(grid.Dims[1]), double(grid.Dims[2]) };
  levels->SetNumberOfBlocks(static_cast<unsigned int>(dims.size()));
  for (std::size_t l = 0; l < dims.size(); ++l)
  {
    vtkSmartPointer<vtkImageData> image;
    if (int(l) <= K)
    {
      image = MakeLevelImage(g, int(l), shares[l].data(), pieces[l]);
    }
    else if (rank == 0)
    {
      const int all[6] = { 0, dims[l][0] - 1, 0, dims[l][1] - 1, 0, dims[l][2] - 1 };
      image = MakeLevelImage(g, int(l), all, coarse[l - K]);
    }
    else
    {
      const int none[6] = { 0, -1, 0, -1, 0, -1 };
      image = MakeLevelImage(g, int(l), none, {});
    }
    SetLevel(levels, output, static_cast<unsigned int>(l), image);
  }
  const double totalMs = particleao::NowMs() - t0;
  for (vtkDataObject* out : { static_cast<vtkDataObject*>(output), static_cast<vtkDataObject*>(levels) })
  {
    this->AddFieldData(out, result, totalMs);
    vtkFieldData* fd = out->GetFieldData();
    AddFieldValue(fd, "time_reduce_ms", reduceMs);
    AddFieldValue(fd, "time_exchange_ms", exchangeMs);
    AddFieldValue(fd, "time_gather_ms", gatherMs);
    AddFieldValue(fd, "ghost_particles", double(ghosts));
    AddFieldValue(fd, "distributed_levels", K + 1);
    AddFieldValue(fd, "number_of_ranks", ranks);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPParticleVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "GatherVoxels: " << this->GatherVoxels << "\n";
}
