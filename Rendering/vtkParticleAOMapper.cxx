#include "vtkParticleAOMapper.h"

#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkParticleAOMapper);

vtkParticleAOMapper::vtkParticleAOMapper()
{
  this->SetRadius(1.0f);
}

vtkParticleAOMapper::~vtkParticleAOMapper() = default;

void vtkParticleAOMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* input = this->GetInput();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return;
  }
  // Radii: the named array when present, else the constant radius.
  const bool hasRadii = input->GetPointData()->GetArray(this->RadiusArrayName.c_str()) != nullptr;
  this->SetScaleArray(hasRadii ? this->RadiusArrayName.c_str() : nullptr);

  this->Superclass::RenderPiece(ren, act);
}

void vtkParticleAOMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusArrayName: " << this->RadiusArrayName << "\n";
}
