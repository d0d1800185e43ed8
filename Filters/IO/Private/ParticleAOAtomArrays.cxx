#include "ParticleAOAtomArrays.h"

#include "vtkPointData.h"

namespace particleao
{

AtomArrays::AtomArrays()
{
  this->Radius->SetName("radius");
  this->Element->SetName("element");
  this->Id->SetName("id");
  this->Residue->SetName("residue");
  this->Chain->SetName("chain");
  this->HetAtm->SetName("ishetatm");
  this->AtomName->SetName("atom_name");
  this->ResidueName->SetName("residue_name");
  this->Occupancy->SetName("occupancy");
  this->BFactor->SetName("bfactor");
}

void AtomArrays::SetNumberOfValues(vtkIdType n)
{
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(this->Radius), static_cast<vtkAbstractArray*>(this->Element),
         static_cast<vtkAbstractArray*>(this->Id), static_cast<vtkAbstractArray*>(this->Residue),
         static_cast<vtkAbstractArray*>(this->Chain), static_cast<vtkAbstractArray*>(this->HetAtm),
         static_cast<vtkAbstractArray*>(this->AtomName), static_cast<vtkAbstractArray*>(this->ResidueName),
         static_cast<vtkAbstractArray*>(this->Occupancy), static_cast<vtkAbstractArray*>(this->BFactor) })
  {
    a->SetNumberOfValues(n);
  }
}

void AtomArrays::AddTo(vtkPointData* pd, bool occupancyAndBFactor) const
{
  pd->AddArray(this->Radius);
  pd->AddArray(this->Element);
  pd->AddArray(this->Id);
  pd->AddArray(this->Residue);
  pd->AddArray(this->Chain);
  pd->AddArray(this->HetAtm);
  pd->AddArray(this->AtomName);
  pd->AddArray(this->ResidueName);
  if (occupancyAndBFactor)
  {
    pd->AddArray(this->Occupancy);
    pd->AddArray(this->BFactor);
  }
}

}
