/**
 * @class   vtkParticleGROReader
 * @brief   Reads a GROMACS .gro file (coordinates in nm) as spheres; several frames = time steps.
 *
 * A GRO frame is: a title line; the number of atoms; one fixed-column line per atom (residue
 * number 1-5, residue name 6-10, atom name 11-15, atom number 16-20, then x y z in nm as %8.3f
 * from column 21 and optionally the velocities vx vy vz in nm/ps in the next three fields);
 * and a last line with the box (3 numbers, or 9 for a triclinic box). The field width is taken
 * from the distance between the first two decimal points of the first atom line, as GROMACS
 * does, so files written with more precision read too. Frames follow each other; a file with
 * more than one is a time series whose times are the titles' "t=" values when every frame has
 * one and they increase, else the frame indices.
 *
 * Output: points in **nm** (double), one vertex cell per atom, point data "radius" (double, nm:
 * the Bondi van der Waals radius of the element / 10, see ParticleAOElementRadii.h; 0.17 nm for
 * unknown atoms), "element" (int, atomic number guessed from the atom name: "OW" oxygen, "HW1"
 * hydrogen, an atom named as its residue an ion), "id" and "residue" (int, as in the file: GRO
 * wraps them at 100,000), "atom_name", "residue_name" (strings), "velocity" (double, 3
 * components, nm/ps) when the file has velocities. Field data "box" (nm, 3 or 9 values).
 *
 * Errors name the line: a count that is not a number, an atom line too short for x y z, a
 * coordinate that is not a number, a missing or malformed box line (which is also how a wrong
 * atom count shows), a file that ends inside a frame.
 *
 * @warning Compressed files (the bundled bigbox.gro.bz2) are refused with the command that
 * decompresses them (bunzip2 -k); the reader reads plain text only.
 *
 * @code{.py}
 * reader = particleao.vtkParticleGROReader()
 * reader.SetFileName("bigbox.gro")
 * reader.Update()   # 132,303 atoms, radii in nm
 * @endcode
 *
 * @sa vtkParticleFileReader vtkParticlePDBReader
 */
#ifndef vtkParticleGROReader_h
#define vtkParticleGROReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkParticleFileReader.h"

class PARTICLEAOFILTERSIO_EXPORT vtkParticleGROReader : public vtkParticleFileReader
{
public:
  static vtkParticleGROReader* New();
  vtkTypeMacro(vtkParticleGROReader, vtkParticleFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkParticleGROReader();
  ~vtkParticleGROReader() override;

  bool ScanFrames(particleao::LineReader& reader) override;
  void ReadFrame(particleao::LineReader& reader, const Frame& frame, vtkPolyData* output) override;

private:
  vtkParticleGROReader(const vtkParticleGROReader&) = delete;
  void operator=(const vtkParticleGROReader&) = delete;
};

#endif
