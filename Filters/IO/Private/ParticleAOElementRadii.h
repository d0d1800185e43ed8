/**
 * @file ParticleAOElementRadii.h
 * @brief Elements of atoms and their van der Waals radii (Bondi 1964), for the particle readers.
 *
 * Radii: A. Bondi, "van der Waals Volumes and Radii", J. Phys. Chem. 68 (1964) 441, in Å, in
 * order of atomic number:
 *
 * | el | r (Å) | el | r (Å) | el | r (Å) | el | r (Å) | el | r (Å) |
 * |----|-------|----|-------|----|-------|----|-------|----|-------|
 * | H  | 1.20  | He | 1.40  | Li | 1.82  | C  | 1.70  | N  | 1.55  |
 * | O  | 1.52  | F  | 1.47  | Ne | 1.54  | Na | 2.27  | Mg | 1.73  |
 * | Si | 2.10  | P  | 1.80  | S  | 1.80  | Cl | 1.75  | Ar | 1.88  |
 * | K  | 2.75  | Ni | 1.63  | Cu | 1.40  | Zn | 1.39  | Ga | 1.87  |
 * | As | 1.85  | Se | 1.90  | Br | 1.85  | Kr | 2.02  | Pd | 1.63  |
 * | Ag | 1.72  | Cd | 1.58  | In | 1.93  | Sn | 2.17  | Te | 2.06  |
 * | I  | 1.98  | Xe | 2.16  | Pt | 1.72  | Au | 1.66  | Hg | 1.55  |
 * | Tl | 1.96  | Pb | 2.02  | U  | 1.86  |    |       |    |       |
 *
 * Every other element (Bondi gives no value, e.g. Ca, Fe, Mn) and every unknown name gets 1.70 Å
 * (the carbon value, as in the project's data sources). Deuterium ("D") is hydrogen.
 *
 * Element from an atom name where a file has no element column:
 * - PDB (ElementFromPDBAtomName): columns 13-14 hold the symbol right-justified, so a blank or
 *   digit in column 13 means a one-letter element in column 14 (" CA " is carbon). A name that
 *   starts in column 13 is hydrogen when it starts with H (four-character hydrogen names such as
 *   "HG21"), else the two-letter symbol when it is one ("FE  ", "CA  " = calcium), else its
 *   first letter. A name equal to its residue name is an ion ("NA" in residue "NA": sodium).
 * - Free-format names (GRO, PQR; ElementFromAtomName): leading digits dropped; an ion as above;
 *   else the first letter when it is an element ("OW", "HW1", "CA" = carbon), else the first two.
 */
#ifndef ParticleAOElementRadii_h
#define ParticleAOElementRadii_h

#include <string_view>

namespace particleao
{

/// Radius used for elements without a Bondi value and for unknown atoms (Å).
constexpr double DefaultVdWRadius = 1.70;

/// Atomic number of a symbol (case-insensitive, "D" = 1); 0 when unknown.
int ElementFromSymbol(std::string_view symbol);

/// Symbol of an atomic number ("" for 0 or out of range).
const char* ElementSymbol(int atomicNumber);

/// Bondi radius in Å; DefaultVdWRadius where Bondi gives none (and for 0).
double VdWRadius(int atomicNumber);

/// Element from a PDB atom name field (columns 13-16, exactly as in the file) and residue name.
int ElementFromPDBAtomName(std::string_view nameField, std::string_view residueName);

/// Element from a free-format atom name (GRO, PQR) and its residue name.
int ElementFromAtomName(std::string_view name, std::string_view residueName);

}

#endif
