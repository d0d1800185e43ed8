#include "vtkParticlePQRReader.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkParticlePQRReader);

// The parsing lives in vtkParticlePDBReader::ReadFrame; PQR only switches it to free format.
vtkParticlePQRReader::vtkParticlePQRReader()
{
  this->PQR = true;
}

vtkParticlePQRReader::~vtkParticlePQRReader() = default;

void vtkParticlePQRReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
