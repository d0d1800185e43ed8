/**
 * @file ParticleAOAtomArrays.h
 * @brief The per-atom point arrays that the PDB, PQR and mmCIF readers share, named as their
 * class descriptions say.
 */
#ifndef ParticleAOAtomArrays_h
#define ParticleAOAtomArrays_h

#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

class vtkPointData;

namespace particleao
{

struct AtomArrays
{
  vtkNew<vtkDoubleArray> Radius;            ///< "radius" (Å)
  vtkNew<vtkIntArray> Element;              ///< "element" (atomic number, 0 unknown)
  vtkNew<vtkIntArray> Id;                   ///< "id" (the atom's serial)
  vtkNew<vtkIntArray> Residue;              ///< "residue" (sequence number)
  vtkNew<vtkUnsignedCharArray> Chain;       ///< "chain" (the chain's first character)
  vtkNew<vtkUnsignedCharArray> HetAtm;      ///< "ishetatm" (1 for HETATM)
  vtkNew<vtkStringArray> AtomName;          ///< "atom_name"
  vtkNew<vtkStringArray> ResidueName;       ///< "residue_name"
  vtkNew<vtkDoubleArray> Occupancy;         ///< "occupancy" (PDB and mmCIF, not PQR)
  vtkNew<vtkDoubleArray> BFactor;           ///< "bfactor" (PDB and mmCIF, not PQR)

  /// The arrays, named and empty.
  AtomArrays();
  /// Size every array for `n` atoms (for SetValue).
  void SetNumberOfValues(vtkIdType n);
  /// Add the arrays to `pd` in the order above; occupancy and bfactor only when asked for.
  void AddTo(vtkPointData* pd, bool occupancyAndBFactor) const;
};

}

#endif
