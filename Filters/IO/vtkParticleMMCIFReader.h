/**
 * @class   vtkParticleMMCIFReader
 * @brief   Reads the atoms of a PDBx/mmCIF file (.cif, .pdbx, .mmcif, gzipped too) as spheres (Å),
 *          through gemmi; several models are time steps.
 *
 * Parsing is gemmi's (gemmi-dev, header-only C++; the PDB's own library for its primary format):
 * the _atom_site loop, models (pdbx_PDB_model_num), alternate locations, insertion codes, and
 * gzip (a name ending in .gz is decompressed while reading).
 *
 * Output: the same as vtkParticlePDBReader's (vtkParticleFileReader): points in Å (double), one
 * vertex cell per atom, point data
 * - "radius" (double, Å): Bondi van der Waals radius of the element (ParticleAOElementRadii.h,
 *   1.70 Å where Bondi gives none or the element is unknown);
 * - "element" (int, atomic number, 0 = unknown): type_symbol, else guessed from the atom name as
 *   for GRO/PQR (ParticleAOElementRadii.h);
 * - "id" (int, _atom_site.id), "residue" (int, auth_seq_id; -1 where absent), "chain" (unsigned
 *   char, the first character of auth_asym_id), "ishetatm" (unsigned char, 1 for HETATM),
 *   "atom_name" and "residue_name" (strings), "occupancy" and "bfactor" (double);
 * - and what mmCIF adds: "chain_name" (string, the whole auth_asym_id: mmCIF chains can have up
 *   to 4 characters), "insertion_code" and "altloc" (unsigned char, ' ' where none).
 * Field data "cell" (a, b, c in Å, alpha, beta, gamma in degrees) when the file has a crystal
 * cell (_cell).
 *
 * Every atom site is read, alternate locations included (as vtkParticlePDBReader does). Models:
 * a file with more than one model is a time series with the time values 0, 1, ..., n - 1 (the
 * model's index in the file), one model per time step; the whole file is parsed once (on the
 * first update, again when the file changes) and each time step takes its model from that parse.
 *
 * Errors (one vtkErrorMacro, an empty output, GetErrorCode() != 0; no crash): a file that is
 * not CIF (gemmi's message, with its line and column), a CIF without atom sites, a coordinate
 * that is not a number (gemmi reads it as NaN; the message names the atom), a file that
 * cannot be opened.
 *
 * @code{.py}
 * reader = particleao.vtkParticleMMCIFReader()
 * reader.SetFileName("4x8u.pdbx")
 * reader.Update()
 * atoms = reader.GetOutput()   # 60 points, "radius" in Å
 * @endcode
 *
 * @sa vtkParticlePDBReader vtkParticleFileReader
 */
#ifndef vtkParticleMMCIFReader_h
#define vtkParticleMMCIFReader_h

#include "particleaoFiltersIOModule.h" // For export macro
#include "vtkParticleFileReader.h"

#include <memory> // For the parsed structure

class PARTICLEAOFILTERSIO_EXPORT vtkParticleMMCIFReader : public vtkParticleFileReader
{
public:
  static vtkParticleMMCIFReader* New();
  vtkTypeMacro(vtkParticleMMCIFReader, vtkParticleFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkParticleMMCIFReader();
  ~vtkParticleMMCIFReader() override;

  bool ScanFile(const std::string& fileName) override;
  void ReadFileFrame(const std::string& fileName, const Frame& frame, vtkPolyData* output) override;
  /// Not used: the file is read through gemmi (ReadFileFrame), not line by line.
  void ReadFrame(particleao::LineReader& reader, const Frame& frame, vtkPolyData* output) override;

private:
  vtkParticleMMCIFReader(const vtkParticleMMCIFReader&) = delete;
  void operator=(const vtkParticleMMCIFReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
