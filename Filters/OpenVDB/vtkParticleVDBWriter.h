/**
 * @class   vtkParticleVDBWriter
 * @brief   Writes a density image or the whole density pyramid to a sparse OpenVDB file.
 *
 * vtkParticleVDBWriter writes a vtkImageData (one grid) or a vtkMultiBlockDataSet of
 * vtkImageData (vtkParticleVoxelizer's output port 1: one grid per pyramid level) to a `.vdb`
 * file that Houdini, Blender and OpenVDB's own tools read. Each image becomes one
 * openvdb::FloatGrid of class fog volume, background 0:
 * - only voxels above the background (|value| > BackgroundTolerance) are active and stored;
 *   regions of one constant value (e.g. density 1 inside a dense cluster) are stored as tiles;
 *   unlike vtkOpenVDBWriter, which makes every voxel of the image active (see SetDense());
 * - the transform puts index (i,j,k) at the world position of the image's point (i,j,k)
 *   (origin + direction · (i,j,k) · spacing), on every level; OpenVDB's index is the voxel
 *   centre, and so is the voxelizer's point;
 * - names: the block's vtkCompositeDataSet::NAME() when set (the voxelizer's "density",
 *   "density_L1", ...), else the array's name for block 0 or a single image and
 *   "<array>_L<i>" for block i;
 * - grid metadata: `level` (block index; 0 for a single image), `resolution` (longest axis of
 *   level 0, in voxels: the voxelizer's Resolution), `voxel_size`, `source`, `background_tolerance`,
 *   and `coverage_method` / `voxelizer_method` / `voxelizer_backend` when the input carries the
 *   voxelizer's field data (`coverage_used`, `method_used`, `backend_used`); `creator` =
 *   "ParticleAO vtkParticleVDBWriter". File metadata: `creator`.
 *
 * Writing is safe: the file is written to a temporary file next to the target
 * (`<FileName>.tmp-<pid>-<n>`) and renamed onto FileName only when complete. On any failure (folder
 * missing or not writable, disk full, wrong input, empty image) the writer reports an error
 * saying what is wrong and what to do, sets the matching vtkErrorCode, removes the temporary
 * file, and leaves an existing FileName untouched; Write() returns 0.
 *
 * Cost: one pass over the values per grid (parallel, OpenVDB's copyFromDense), then compression
 * (Blosc or zlib, as libopenvdb was built) and an fsync; 0.2-0.7 s for a 256^3 level 0 on two
 * cores. The pyramid makes the file about a fifth bigger than level 0 alone (RESULTS.md).
 *
 * @warning Only built when OpenVDB is found at configure time; `particleao.vtkParticleVDBWriter`
 * is absent otherwise. Single-component point data only; other numeric types are converted to
 * float.
 *
 * @code{.py}
 * vox = particleao.vtkParticleVoxelizer(); vox.SetInputConnection(reader.GetOutputPort())
 * writer = particleao.vtkParticleVDBWriter()
 * writer.SetInputConnection(vox.GetOutputPort(1))  # the pyramid; port 0 = level 0 only
 * writer.SetFileName("density.vdb")
 * writer.HalfFloatOn()                             # optional: 16-bit values in the file
 * if not writer.Write(): ...                       # errors also arrive as ErrorEvent
 * @endcode
 *
 * @sa vtkParticleVoxelizer vtkOpenVDBWriter
 */
#ifndef vtkParticleVDBWriter_h
#define vtkParticleVDBWriter_h

#include "particleaoFiltersOpenVDBModule.h" // For export macro
#include "vtkWriter.h"

class PARTICLEAOFILTERSOPENVDB_EXPORT vtkParticleVDBWriter : public vtkWriter
{
public:
  static vtkParticleVDBWriter* New();
  vtkTypeMacro(vtkParticleVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The `.vdb` file to write. Its folder must exist. Default is none (an error on Write()).
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /**
   * Point-data array to write (one component). When the image has no array of this name, its
   * active point scalars are written. Default is "density".
   */
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  ///@{
  /**
   * Voxels with |value| <= BackgroundTolerance are background: inactive, not stored, and read
   * back as 0. Other values are stored exactly. Default is 0 (only exact zeros are background).
   */
  vtkSetClampMacro(BackgroundTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BackgroundTolerance, double);
  ///@}

  ///@{
  /**
   * Store values as 16-bit half floats in the file (about 3 significant digits, relative error
   * at most 2^-11; tools read them back as float). Default is off.
   */
  vtkSetMacro(HalfFloat, bool);
  vtkGetMacro(HalfFloat, bool);
  vtkBooleanMacro(HalfFloat, bool);
  ///@}

  ///@{
  /**
   * Make every voxel of the image active and store it, unpruned, as vtkOpenVDBWriter does
   * (for comparison, or for tools that expect it); BackgroundTolerance is then ignored.
   * Default is off.
   */
  vtkSetMacro(Dense, bool);
  vtkGetMacro(Dense, bool);
  vtkBooleanMacro(Dense, bool);
  ///@}

  ///@{
  /**
   * Where the data came from (e.g. the particle file), written as grid metadata `source`.
   * Default is empty: then "vtkParticleVoxelizer" when the input carries the voxelizer's field
   * data, else the input's class name.
   */
  vtkSetStringMacro(Source);
  vtkGetStringMacro(Source);
  ///@}

  ///@{
  /**
   * Statistics of the last successful Write(): grids written, active voxels of all grids
   * (tiles included), and bytes of the file. 0 before the first and after a failed Write().
   */
  vtkGetMacro(NumberOfGrids, int);
  vtkGetMacro(NumberOfActiveVoxels, vtkIdType);
  vtkGetMacro(FileSize, vtkIdType);
  ///@}

protected:
  vtkParticleVDBWriter();
  ~vtkParticleVDBWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  /// WriteData() for `input` (vtkPParticleVDBWriter passes the pieces gathered on rank 0).
  void WriteDataObject(vtkDataObject* input);

  char* FileName = nullptr;
  char* ArrayName = nullptr;
  double BackgroundTolerance = 0.0;
  bool HalfFloat = false;
  bool Dense = false;
  char* Source = nullptr;
  int NumberOfGrids = 0;
  vtkIdType NumberOfActiveVoxels = 0;
  vtkIdType FileSize = 0;

private:
  vtkParticleVDBWriter(const vtkParticleVDBWriter&) = delete;
  void operator=(const vtkParticleVDBWriter&) = delete;
};

#endif
