/**
 * @class   vtkParticlePDBReader
 * @brief   Reads every ATOM and HETATM record of a PDB file's first model as spheres (Å).
 *
 * Output (vtkParticleFileReader): points in Å (double), one vertex cell per atom, and point data
 * - "radius" (double, Å): Bondi van der Waals radius of the element (ParticleAOElementRadii.h;
 *   elements without a Bondi value and unknown atoms get 1.70 Å);
 * - "element" (int, atomic number, 0 = unknown): the element column (77-78) where the record
 *   has one, else guessed from the atom name (columns 13-16; rules in ParticleAOElementRadii.h);
 * - "id" (int, serial, columns 7-11; -1 where it is not a decimal number, e.g. hybrid-36),
 *   "residue" (int, columns 23-26; -1 likewise), "chain" (unsigned char, column 22),
 *   "ishetatm" (unsigned char, 1 for HETATM), "atom_name" and "residue_name" (strings),
 *   "occupancy" and "bfactor" (double, columns 55-60 and 61-66; 0 where absent).
 * Field data "cell" (a, b, c in Å, alpha, beta, gamma in degrees) where a CRYST1 record exists.
 *
 * Models: a file with several MODEL records is a time series, one model per time step, with the
 * time values 0, 1, ..., n - 1 (the model's index in the file; vtkParticleMMCIFReader does the
 * same with mmCIF's models). A time step reads from its MODEL record to its ENDMDL (or the next
 * MODEL, or END); the CRYST1 cell before the first MODEL is given to every model. A file without
 * MODEL records (or with one) has no time steps and is read to END. Coordinates
 * (columns 31-38, 39-46, 47-54) must be numbers: a record shorter than 54 characters or a
 * coordinate that is not a number is an error naming the line and the columns.
 *
 * Why not vtkPDBReader: VTK's vtkPDBReader (VTK 9.2, in ParaView 5.11) is meant for ball-and-stick
 * molecule rendering and lacks what a particle renderer needs. Measured on the bundled files:
 * - it drops hydrogens: il2.pdb has 2,084 ATOM records (1,059 of element H), vtkPDBReader gives
 *   1,025 points = 2,084 − 1,059; rho.pdb has 51,983 ATOM/HETATM records (28,044 H) and gives
 *   23,939 = 51,983 − 28,044. Hydrogens are half the atoms, and all of a water's surface;
 * - it makes no vertex cells (only bond lines, found with a point locator on every read), so
 *   vtkOpenGLSphereMapper draws nothing;
 * - "radius" is a 3-component float array (for vtkGlyph3D) with vtkPeriodicTable's radii, not
 *   Bondi's (N 1.60, O 1.55, P 1.95 Å instead of 1.55, 1.52, 1.80); points are float;
 * - it never reports a bad record: a coordinate "abcde" leaves that atom with the previous
 *   atom's y and z (sscanf's results are not checked);
 * - without an element column it takes the first two letters of the atom name: in il2.pdb cut
 *   to 76 columns, C-alpha ("CA") becomes calcium (126 atoms), "HG" mercury (120), "HE" helium
 *   (171), "CD" cadmium (108), and then it keeps all 2,084 atoms (the hydrogen test compares
 *   the two-letter name with "H");
 * - all MODELs go into one point set (array "model").
 * Its parsing is one function of its private reading loop (vtkMoleculeReaderBase::RequestData
 * then adds bonds, colours and the radius vectors), so a subclass would have replaced all of it:
 * this reader is written anew, with the same array names where they mean the same ("residue",
 * "chain", "ishetatm").
 *
 * @code{.py}
 * reader = particleao.vtkParticlePDBReader()
 * reader.SetFileName("il2.pdb")
 * reader.Update()
 * atoms = reader.GetOutput()   # 2,084 points, "radius" in Å
 * @endcode
 *
 * @sa vtkParticlePQRReader vtkParticleFileReader vtkPDBReader
 */
#ifndef vtkParticlePDBReader_h
#define vtkParticlePDBReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkParticleFileReader.h"

#include <vector> // For the header's cell

class PARTICLEAOFILTERSIO_EXPORT vtkParticlePDBReader : public vtkParticleFileReader
{
public:
  static vtkParticlePDBReader* New();
  vtkTypeMacro(vtkParticlePDBReader, vtkParticleFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkParticlePDBReader();
  ~vtkParticlePDBReader() override;

  bool ScanFrames(particleao::LineReader& reader) override;
  void ReadFrame(particleao::LineReader& reader, const Frame& frame, vtkPolyData* output) override;

  /// The CRYST1 values found before the first MODEL by the last scan (empty when none).
  std::vector<double> HeaderCell;

  /// PQR: whitespace-separated fields, charge and radius instead of occupancy and B-factor.
  bool PQR = false;

private:
  vtkParticlePDBReader(const vtkParticlePDBReader&) = delete;
  void operator=(const vtkParticlePDBReader&) = delete;
};

#endif
