/**
 * @class   vtkParticleXYZReader
 * @brief   Reads an XYZ file (element x y z per atom, Å) as spheres; several frames = time steps.
 *
 * An XYZ frame is: the number of atoms; a comment line; one line per atom with the element
 * (symbol, any case, or atomic number) and x y z in Å, separated by whitespace (further columns,
 * as in extended XYZ, are ignored). Frames follow each other (trajectories); a file with more
 * than one is a time series with the frame index as time.
 *
 * Output: points in Å (double), one vertex cell per atom, point data "radius" (double, Å: the
 * Bondi van der Waals radius of the element, ParticleAOElementRadii.h; 1.70 Å when unknown) and
 * "element" (int, atomic number; 0 = unknown; a name that is not a symbol, such as "OW" or
 * "C12", is read as an atom name).
 *
 * Errors name the line: a count that is not a number (also how a count that is too small
 * shows: the next frame's "count" is an atom line), an atom line with fewer than 4 fields, a
 * coordinate that is not a number, a file that ends inside a frame.
 *
 * VTK has vtkXYZMolReader (vtkMoleculeReaderBase: drops hydrogens, no vertex cells, like
 * vtkPDBReader) and vtkXYZMolReader2 (its output is a vtkMolecule, not a vtkPolyData).
 *
 * @code{.py}
 * reader = particleao.vtkParticleXYZReader()
 * reader.SetFileName("water.xyz")
 * reader.UpdateInformation()
 * print(reader.GetNumberOfFrames())
 * reader.UpdateTimeStep(2.0)   # the third frame
 * @endcode
 *
 * @sa vtkParticleFileReader vtkParticlePDBReader
 */
#ifndef vtkParticleXYZReader_h
#define vtkParticleXYZReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkParticleFileReader.h"

class PARTICLEAOFILTERSIO_EXPORT vtkParticleXYZReader : public vtkParticleFileReader
{
public:
  static vtkParticleXYZReader* New();
  vtkTypeMacro(vtkParticleXYZReader, vtkParticleFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkParticleXYZReader();
  ~vtkParticleXYZReader() override;

  bool ScanFrames(particleao::LineReader& reader) override;
  void ReadFrame(particleao::LineReader& reader, const Frame& frame, vtkPolyData* output) override;

private:
  vtkParticleXYZReader(const vtkParticleXYZReader&) = delete;
  void operator=(const vtkParticleXYZReader&) = delete;
};

#endif
