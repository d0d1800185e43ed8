/**
 * @class   vtkParticleFileReader
 * @brief   Base of ParticleAO's particle file readers: file name, frames as time steps, errors.
 *
 * A particle reader turns a text file of atoms or grains into a vtkPolyData that
 * vtkParticleVoxelizer, vtkParticleAOMapper and vtkOpenGLSphereMapper take as it is:
 * - points (double) = particle centres, in the file's length unit;
 * - one vertex cell per point (vtkOpenGLSphereMapper draws vertex cells only);
 * - point data "radius" (double, one component, the same unit as the points), plus what the
 *   format carries (the subclasses list their arrays).
 *
 * Files with several frames (LAMMPS dumps, multi-frame XYZ and GRO) are VTK time series:
 * RequestInformation scans the file once, records where each frame starts and reports
 * TIME_STEPS; RequestData seeks to the frame of UPDATE_TIME_STEP (the last frame whose time is
 * at most the requested time, clamped to the first and last) and reads only that frame. The scan
 * is repeated only when the file name, size or modification time changes.
 *
 * Pieces (MPI ranks under pvbatch/pvserver, streaming): piece p of n holds the particles
 * [p N / n, (p + 1) N / n) of the frame in file order, with their point data. Every piece parses
 * the whole frame (text formats have no index to seek to) and keeps its share.
 *
 * Errors: a file that cannot be opened or parsed gives one vtkErrorMacro per update, of the form
 * "<file>:<line>: <what is wrong>; expected <what the format wants>", an empty output, and
 * GetErrorCode() = vtkErrorCode::FileFormatError (CannotOpenFileError when the file cannot be
 * opened). The request itself succeeds, so no second message comes from the executive and the
 * pipeline downstream sees empty data. Compressed files (bzip2, gzip, xz, zip) are recognised
 * and refused with the command that decompresses them (vtkParticleMMCIFReader, which reads
 * through gemmi, reads gzip).
 *
 * (Not named vtkParticleReader: VTK's IOGeometry has a class of that name, and two classes of one
 * name in a process confuse the Python wrapping.)
 *
 * @sa vtkParticlePDBReader vtkParticlePQRReader vtkParticleGROReader vtkParticleXYZReader
 * vtkParticleLAMMPSDumpReader vtkParticleLAMMPSDataReader vtkParticleMMCIFReader
 */
#ifndef vtkParticleFileReader_h
#define vtkParticleFileReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For the private implementation
#include <string> // For the subclasses' interface

namespace particleao
{
class LineReader;
}

class PARTICLEAOFILTERSIO_EXPORT vtkParticleFileReader : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkParticleFileReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read. Default is none.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /**
   * Frames found by the last scan (call UpdateInformation() first); 0 when the file could not be
   * read. Single-frame formats report 1.
   */
  int GetNumberOfFrames();

  /**
   * Time value of a frame (LAMMPS dump: its TIMESTEP; GRO: "t=" of its title when every frame
   * has one; otherwise the frame index). Out-of-range frames give 0.
   */
  double GetFrameTime(int frame);

  /**
   * Frame that the last RequestData read (0-based); -1 before the first or after an error.
   */
  int GetCurrentFrame();

protected:
  vtkParticleFileReader();
  ~vtkParticleFileReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// One frame of the file: where it starts and its time value.
  struct Frame
  {
    long long Offset = 0;  ///< byte offset of its first line
    std::size_t Line = 1;  ///< 1-based number of its first line
    double Time = 0.0;     ///< time value (see GetFrameTime)
  };

  /**
   * Called by a subclass's ScanFrames for each frame, in file order.
   */
  void AddFrame(const Frame& frame);

  /**
   * Find the frames (throws particleao::ParseError). Return true when the format is a time
   * series (TIME_STEPS are reported when it is and there is at least one frame). The default is
   * one frame at the start of the file and false.
   */
  virtual bool ScanFrames(particleao::LineReader& reader);

  /**
   * Read one frame into `output` (points, arrays, field data; throws particleao::ParseError).
   * The reader is positioned at the frame's first line. The base adds the vertex cells.
   */
  virtual void ReadFrame(
    particleao::LineReader& reader, const Frame& frame, vtkPolyData* output) = 0;

  ///@{
  /**
   * What RequestInformation and RequestData call. The defaults open the file with a
   * particleao::LineReader (which refuses compressed files) and call ScanFrames, or Seek to the
   * frame and ReadFrame. A reader that parses through a library (vtkParticleMMCIFReader: gemmi,
   * gzip included) overrides these two instead; the same contract (throw particleao::ParseError,
   * AddFrame for each frame, the base adds the vertex cells and the pieces).
   */
  virtual bool ScanFile(const std::string& fileName);
  virtual void ReadFileFrame(const std::string& fileName, const Frame& frame, vtkPolyData* output);
  ///@}

  char* FileName = nullptr;

private:
  vtkParticleFileReader(const vtkParticleFileReader&) = delete;
  void operator=(const vtkParticleFileReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
