/**
 * @class   vtkParticleLAMMPSDataReader
 * @brief   Reads a LAMMPS data file of atom style sphere (diameters) as spheres.
 *
 * A data file (read_data / write_data) is a title line, a header ("N atoms", "xlo xhi", "ylo
 * yhi", "zlo zhi", "xy xz yz", other counts that are not needed here), then sections each named
 * by a keyword line. The "Atoms" section of atom style sphere has one line per atom:
 * `id type diameter density x y z [ix iy iz]`. Other sections (Velocities, Masses, ...) are
 * skipped. Supported atom styles: **sphere** only: an "Atoms # <style>" line naming another style
 * is an error that says so; an Atoms section without a style comment is read as sphere when its
 * lines have 7 or 10 values.
 *
 * Output: points = x y z as in the file (in the box; the image flags are not applied), double,
 * one vertex cell per atom; point data "radius" (double, diameter / 2, in the file's LAMMPS
 * length unit), "id" (vtkIdType), "type" (int), "density" (double), "image" (int, 3 components;
 * 0 where the file has none). Atoms stay in file order (write_data does not sort them). Field
 * data "box" (xlo, xhi, ylo, yhi, zlo, zhi) and "box_tilt" (xy, xz, yz) when the header has one.
 *
 * Errors name the line: no "atoms" count, no Atoms section, fewer or more Atoms lines than the
 * count, a line with other than 7 or 10 values, a value that is not a number, a negative
 * diameter, another atom style.
 *
 * @code{.py}
 * reader = particleao.vtkParticleLAMMPSDataReader()
 * reader.SetFileName("data.powerlaw")
 * reader.Update()   # 10,000 discs of diameter 1.0 to 163.8, z = 0
 * @endcode
 *
 * @sa vtkParticleLAMMPSDumpReader vtkParticleFileReader
 */
#ifndef vtkParticleLAMMPSDataReader_h
#define vtkParticleLAMMPSDataReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkParticleFileReader.h"

class PARTICLEAOFILTERSIO_EXPORT vtkParticleLAMMPSDataReader : public vtkParticleFileReader
{
public:
  static vtkParticleLAMMPSDataReader* New();
  vtkTypeMacro(vtkParticleLAMMPSDataReader, vtkParticleFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkParticleLAMMPSDataReader();
  ~vtkParticleLAMMPSDataReader() override;

  void ReadFrame(particleao::LineReader& reader, const Frame& frame, vtkPolyData* output) override;

private:
  vtkParticleLAMMPSDataReader(const vtkParticleLAMMPSDataReader&) = delete;
  void operator=(const vtkParticleLAMMPSDataReader&) = delete;
};

#endif
