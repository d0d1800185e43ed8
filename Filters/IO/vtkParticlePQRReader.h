/**
 * @class   vtkParticlePQRReader
 * @brief   Reads a PQR file (PDB2PQR, APBS): atoms with the radius and charge the file gives (Å).
 *
 * PQR is PDB's ATOM/HETATM records with occupancy and B-factor replaced by charge and radius,
 * and with whitespace-separated rather than fixed columns:
 * `ATOM serial name resName [chainID] resSeq x y z charge radius`. Records are read as in
 * vtkParticlePDBReader (first MODEL, until END); a record with other than 9 or 10 fields after
 * the record name, a coordinate, charge or radius that is not a number, or a negative radius is
 * an error naming the line.
 *
 * Output: points in Å (double), one vertex cell per atom, point data "radius" (double, Å, the
 * last field), "charge" (double, e, the field before it), "element" (int, atomic number guessed
 * from the atom name, see ParticleAOElementRadii.h; 0 = unknown), "id", "residue" (int; -1 where
 * not a number), "chain" (unsigned char; blank without a chain field), "ishetatm" (unsigned
 * char), "atom_name", "residue_name" (strings).
 *
 * @code{.py}
 * reader = particleao.vtkParticlePQRReader()
 * reader.SetFileName("adk_open.pqr")
 * reader.Update()   # 3,341 atoms, radii from the file
 * @endcode
 *
 * @sa vtkParticlePDBReader vtkParticleFileReader
 */
#ifndef vtkParticlePQRReader_h
#define vtkParticlePQRReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkParticlePDBReader.h"

class PARTICLEAOFILTERSIO_EXPORT vtkParticlePQRReader : public vtkParticlePDBReader
{
public:
  static vtkParticlePQRReader* New();
  vtkTypeMacro(vtkParticlePQRReader, vtkParticlePDBReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkParticlePQRReader();
  ~vtkParticlePQRReader() override;

private:
  vtkParticlePQRReader(const vtkParticlePQRReader&) = delete;
  void operator=(const vtkParticlePQRReader&) = delete;
};

#endif
