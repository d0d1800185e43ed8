/**
 * @class   vtkPParticleVDBWriter
 * @brief   vtkParticleVDBWriter for a distributed image: one `.vdb` file, written by rank 0.
 *
 * Each rank holds a piece of the image (an extent of it, as vtkPParticleVoxelizer gives; pieces
 * may share their boundary points) or of every block of a pyramid. Write() is collective: the
 * pieces of each image are gathered on rank 0 (extent, geometry and the values of the array
 * written), joined into the whole image, and written there as vtkParticleVDBWriter writes one
 * image; the file is the one a single process writes from the whole image. Every rank's
 * Write() returns rank 0's verdict, and its error code and statistics are rank 0's.
 *
 * The input asked for is this rank's piece (UPDATE_PIECE_NUMBER = rank, of the number of
 * ranks). With one process (or no controller) it is vtkParticleVDBWriter.
 *
 * Cost: rank 0 holds every image whole, once, as float (the gather's memory and time are in
 * the scaling model of Testing/Benchmarks/RESULTS.md).
 *
 * @sa vtkParticleVDBWriter vtkPParticleVoxelizer
 */
#ifndef vtkPParticleVDBWriter_h
#define vtkPParticleVDBWriter_h

#include "particleaoFiltersOpenVDBModule.h" // For export macro
#include "vtkParticleVDBWriter.h"

class vtkMultiProcessController;

class PARTICLEAOFILTERSOPENVDB_EXPORT vtkPParticleVDBWriter : public vtkParticleVDBWriter
{
public:
  static vtkPParticleVDBWriter* New();
  vtkTypeMacro(vtkPParticleVDBWriter, vtkParticleVDBWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The ranks. Default is vtkMultiProcessController::GetGlobalController().
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;

protected:
  vtkPParticleVDBWriter();
  ~vtkPParticleVDBWriter() override;

  void WriteData() override;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkPParticleVDBWriter(const vtkPParticleVDBWriter&) = delete;
  void operator=(const vtkPParticleVDBWriter&) = delete;
};

#endif
