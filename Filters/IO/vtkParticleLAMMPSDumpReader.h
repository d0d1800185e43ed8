/**
 * @class   vtkParticleLAMMPSDumpReader
 * @brief   Reads a LAMMPS text dump (dump atom/custom) as spheres; each frame is a time step.
 *
 * A dump is a sequence of frames, each "ITEM: TIMESTEP" (its value), "ITEM: NUMBER OF ATOMS"
 * (its value), "ITEM: BOX BOUNDS ..." (three lines: lo hi, plus a tilt factor for a triclinic
 * box), and "ITEM: ATOMS <column names>" followed by one line per atom. Other items (TIME, UNITS)
 * are skipped. A frame with 0 atoms is legal (LAMMPS writes one before particles are inserted:
 * the bundled drum.lammpstrj starts with one) and gives an empty output with its time.
 *
 * Time: RequestInformation scans the file once and reports TIME_STEPS = the frames' TIMESTEP
 * values (the frame indices, with a warning, if they do not increase); RequestData reads only
 * the frame of UPDATE_TIME_STEP.
 *
 * Columns are found by their names in the ITEM: ATOMS line, in any order:
 * - centres from x y z, else xu yu zu (unwrapped), else xs ys zs or xsu ysu zsu (scaled by the
 *   box: x = xlo + xs lx + ys xy + zs xz, y = ylo + ys ly + zs yz, z = zlo + zs lz);
 * - "radius" from the radius column, else half the diameter column, else DefaultRadius;
 * - "id" (vtkIdType) and "type" (int) from id and type, "element" (int, atomic number) from an
 *   element column;
 * - every other column as a double array of its name ("mass", "vx", "c_ke", ...).
 * Atoms stay in file order (LAMMPS does not sort them; match them across frames by "id").
 * Lengths are in the file's LAMMPS units (lattice units for scaled columns are converted with the
 * box). Field data: "timestep" and "box" (xlo, xhi, ylo, yhi, zlo, zhi; for a triclinic box the
 * parallelepiped's lo/hi before tilt, as in LAMMPS' own "xlo xhi"), and "box_tilt" (xy, xz, yz)
 * for a triclinic box.
 *
 * Errors name the line: a frame that does not start with ITEM: TIMESTEP, an atom line with a
 * different number of values than ITEM: ATOMS has columns, a value that is not a number, no
 * coordinate columns, a negative radius, a frame that ends before its NUMBER OF ATOMS lines
 * (truncated file, or the next frame's ITEM: TIMESTEP among its atom lines).
 *
 * @code{.py}
 * reader = particleao.vtkParticleLAMMPSDumpReader()
 * reader.SetFileName("drum.lammpstrj")
 * reader.UpdateInformation()
 * steps = reader.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS())
 * reader.UpdateTimeStep(steps[-1])   # the last frame: 4,000 grains
 * @endcode
 *
 * @sa vtkParticleLAMMPSDataReader vtkParticleFileReader
 */
#ifndef vtkParticleLAMMPSDumpReader_h
#define vtkParticleLAMMPSDumpReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkParticleFileReader.h"

class PARTICLEAOFILTERSIO_EXPORT vtkParticleLAMMPSDumpReader : public vtkParticleFileReader
{
public:
  static vtkParticleLAMMPSDumpReader* New();
  vtkTypeMacro(vtkParticleLAMMPSDumpReader, vtkParticleFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Radius of every atom of a dump without a radius or diameter column (no warning: dump atom
   * and many custom dumps have none). In the dump's length unit. Default is 0.5.
   */
  vtkSetClampMacro(DefaultRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DefaultRadius, double);
  ///@}

protected:
  vtkParticleLAMMPSDumpReader();
  ~vtkParticleLAMMPSDumpReader() override;

  bool ScanFrames(particleao::LineReader& reader) override;
  void ReadFrame(particleao::LineReader& reader, const Frame& frame, vtkPolyData* output) override;

  double DefaultRadius = 0.5;

private:
  vtkParticleLAMMPSDumpReader(const vtkParticleLAMMPSDumpReader&) = delete;
  void operator=(const vtkParticleLAMMPSDumpReader&) = delete;
};

#endif
