#include "vtkPParticleVoxelizer.h"

#include "ParticleAOGatherPieces.h"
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

// Piece `rank` of `n` of a whole extent, as the executive splits it (vtkExtentTranslator).
Extent PieceOf(const Extent& whole, int rank, int n)
{
  vtkNew<vtkExtentTranslator> t;
  Extent e;
  t->PieceToExtentThreadSafe(rank, n, 0, const_cast<int*>(whole.data()), e.data(),
    vtkExtentTranslator::BLOCK_MODE, 0);
  return e;
}

// This rank's share of each level, and the level-0 voxels it computes for them.
struct LevelShares
{
  int K = 0;                 ///< levels 0..K are distributed; K+1.. gathered on rank 0
  std::vector<Extent> Share; ///< this rank's share of levels 0..K (may be empty)
  Extent Cover = { 0, -1, 0, -1, 0, -1 }; ///< level-0 voxels under the shares, multiples of 2^K
};

// Level 0's share is `e0`; levels 1..K: the extent translator's split of the level, while the
// level has more than `gatherVoxels` voxels and the shares are at least 2^K voxels wide (so
// that widening them to multiples of 2^K costs little). Collective (the narrowest share).
LevelShares ShareLevels(vtkMultiProcessController* c, const Extent& e0, const Extent& whole,
  const std::vector<std::array<int, 3>>& dims, vtkIdType gatherVoxels)
{
  const int rank = c->GetLocalProcessId(), ranks = c->GetNumberOfProcesses();
  int width = VTK_INT_MAX, minWidth = VTK_INT_MAX;
  for (int a = 0; a < 3 && !Empty(e0); ++a)
  {
    width = std::min(width, e0[2 * a + 1] - e0[2 * a] + 1);
  }
  c->AllReduce(&width, &minWidth, 1, vtkCommunicator::MIN_OP);
  LevelShares s;
  int& K = s.K;
  while (K + 1 < int(dims.size()) &&
    double(dims[K + 1][0]) * dims[K + 1][1] * dims[K + 1][2] > double(gatherVoxels) &&
    (2 << K) <= minWidth)
  {
    ++K;
  }
  s.Share.resize(static_cast<std::size_t>(K + 1));
  s.Share[0] = e0;
  Extent& cover = s.Cover;
  for (int l = 0; l <= K; ++l)
  {
    if (l > 0)
    {
      const Extent wl = { 0, dims[l][0] - 1, 0, dims[l][1] - 1, 0, dims[l][2] - 1 };
      s.Share[l] = PieceOf(wl, rank, ranks);
    }
    if (Empty(s.Share[l]))
    {
      continue;
    }
    for (int a = 0; a < 3; ++a) // the level-0 voxels under the share
    {
      const int lo = s.Share[l][2 * a] << l, hi = ((s.Share[l][2 * a + 1] + 1) << l) - 1;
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
  return s;
}

// Level 0's share for this request: for a piece request (ParaView's, UpdatePiece) the extent
// translator's piece of this grid, else the requested extent within it. Not the executive's
// UPDATE_EXTENT for a piece: it is a piece of the grid RequestInformation advertised, that of the
// data it saw (the input updated without a time: a series' first frame), and stays so after
// another frame's grid differs.
Extent LevelZeroShare(vtkInformation* outInfo, const Extent& whole, int rank, int ranks)
{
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
  if (Empty(e0))
  {
    e0 = { 0, -1, 0, -1, 0, -1 };
  }
  return e0;
}

// The world box of the voxels `cover` of `grid` (empty for an empty cover).
particleao::Box WorldBox(const particleao::VoxelGridLayout& grid, const Extent& cover)
{
  particleao::Box box = { 0, -1, 0, -1, 0, -1 };
  if (!Empty(cover))
  {
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = grid.Origin[a] + cover[2 * a] * grid.Spacing;
      box[2 * a + 1] = grid.Origin[a] + (cover[2 * a + 1] + 1) * grid.Spacing;
    }
  }
  return box;
}

// The shares, cut out of the cover's levels 0..K (`levels`, of dimensions `dims`).
std::vector<std::vector<float>> CutShares(const LevelShares& s,
  const std::vector<std::vector<float>>& levels, const std::vector<std::array<int, 3>>& dims)
{
  std::vector<std::vector<float>> pieces(static_cast<std::size_t>(s.K + 1));
  for (int l = 0; l <= s.K && !Empty(s.Cover); ++l)
  {
    if (Empty(s.Share[l]))
    {
      continue;
    }
    Extent in;
    for (int a = 0; a < 3; ++a)
    {
      in[2 * a] = s.Share[l][2 * a] - (s.Cover[2 * a] >> l);
      in[2 * a + 1] = s.Share[l][2 * a + 1] - (s.Cover[2 * a] >> l);
    }
    const int d[3] = { dims[l][0], dims[l][1], dims[l][2] };
    pieces[l] = particleao::CropBox(levels[l], d, in.data());
  }
  return pieces;
}

// Collective: the levels K+1.. on rank 0, from level K's shares gathered there (the others get
// none). `dims`: every level's dimensions.
std::vector<std::vector<float>> CoarseLevelsOnRank0(vtkMultiProcessController* c,
  const Extent& shareK, const std::vector<float>& pieceK, const std::vector<std::array<int, 3>>& dims,
  int K)
{
  if (K + 1 >= int(dims.size()))
  {
    return {};
  }
  const std::array<int, 3>& dk = dims[K];
  int whole[6] = { 0, dk[0] - 1, 0, dk[1] - 1, 0, dk[2] - 1 };
  std::vector<float> levelK = particleao::GatherPiecesOnRank0(c, shareK.data(), pieceK, whole, false);
  if (c->GetLocalProcessId() != 0)
  {
    return {};
  }
  const int kd[3] = { dk[0], dk[1], dk[2] };
  return particleao::BuildPyramidCPU(std::move(levelK), kd, int(dims.size()) - K);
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
    particleao::GlobalParticles all;
    std::string error;
    // No particles on any rank (an empty frame): the empty box, so the grid is the one voxel
    // that RequestData makes (a unit box here would split 72³ voxels that the data lacks).
    if (particleao::ReduceLocalParticles(this->Controller, input,
          input ? this->GetInputArrayToProcess(0, input) : nullptr, this->Radius, local, all, error))
    {
      std::copy(all.SphereBounds, all.SphereBounds + 6, b);
    }
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  SetGridInformation(info, particleao::ComputeVoxelGrid(b, this->Resolution));
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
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
  particleao::GlobalParticles all;
  {
    particleao::ParticleSet local; // only its figures are needed
    std::string error;
    if (!particleao::ReduceLocalParticles(c, input, radii, this->Radius, local, all, error))
    {
      if (!error.empty())
      {
        vtkErrorMacro(<< "Cannot voxelize (rank " << rank << "): " << error);
      }
      else
      {
        vtkErrorMacro(<< "Cannot voxelize: another rank's particles are invalid (its error names them).");
      }
      return 0;
    }
  }
  double b[6];
  std::copy(this->UseBounds ? this->Bounds : all.SphereBounds,
    (this->UseBounds ? this->Bounds : all.SphereBounds) + 6, b);
  const particleao::VoxelGridLayout grid = particleao::ComputeVoxelGrid(b, this->Resolution);
  const double reduceMs = particleao::NowMs() - t0;
  // The pipeline information corrected to this grid (as the serial filter does).
  SetGridInformation(outInfo, grid);

  // 2. This rank's share of each level, and the level-0 voxels under them.
  const Extent whole = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  const std::vector<std::array<int, 3>> dims = particleao::PyramidDims(grid.Dims, this->NumberOfLevels);
  const LevelShares shares =
    ShareLevels(c, LevelZeroShare(outInfo, whole, rank, ranks), whole, dims, this->GatherVoxels);
  const int K = shares.K;

  // 3. Ghost particles: every rank's particles within the largest radius (and one voxel, for
  // the kernels' float rounding) of the cover.
  const double e1 = particleao::NowMs();
  vtkIdType ghosts = 0;
  vtkSmartPointer<vtkPolyData> particles = particleao::ParticlesWithinReach(c, input, radii,
    this->Radius, WorldBox(grid, shares.Cover), all.MaxRadius + grid.Spacing, ghosts);
  const double exchangeMs = particleao::NowMs() - e1;
  this->UpdateProgress(0.2);

  // 4. Level 0 of the cover and its levels 1..K, laid out as for all particles.
  Result result;
  bool done = true;
  if (!Empty(shares.Cover))
  {
    WholeSet set;
    std::copy(all.SphereBounds, all.SphereBounds + 6, set.SphereBounds);
    set.MaxRadius = all.MaxRadius;
    set.Count = all.Count;
    done = this->VoxelizeBox(particles, b, shares.Cover.data(), K + 1, &set, result);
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
  std::vector<std::vector<float>> pieces = CutShares(shares, result.Values, result.Dims);
  result.Values.clear();

  // 6. The coarse levels on rank 0: level K's shares gathered, then reduced further.
  const double g0 = particleao::NowMs();
  const std::vector<std::vector<float>> coarse =
    CoarseLevelsOnRank0(c, shares.Share[K], pieces[K], dims, K);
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
      image = MakeLevelImage(g, int(l), shares.Share[l].data(), pieces[l]);
    }
    else if (rank == 0)
    {
      const int level[6] = { 0, dims[l][0] - 1, 0, dims[l][1] - 1, 0, dims[l][2] - 1 };
      image = MakeLevelImage(g, int(l), level, coarse[l - K]);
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
