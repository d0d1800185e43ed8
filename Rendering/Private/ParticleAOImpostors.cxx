#include "ParticleAOImpostors.h"

#include "ParticleAOEstimatePass.h" // ColumnMajor

// The shaders, embedded from glsl/<name>.glsl.
#include "ParticleAOImpostorsShadeDec.h"
#include "ParticleAOImpostorsShadeImpl.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShaderProgram.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <string>

namespace particleao
{

void ImpostorArrays(vtkPolyData* poly, const ImpostorColours& colours, vtkDataArray* radiusArray,
  float radius, double shift[3], vtkFloatArray* centres, vtkFloatArray* radii,
  vtkUnsignedCharArray* rgba)
{
  const vtkIdType numPts = poly->GetNumberOfPoints();
  double b[6];
  poly->GetPoints()->GetBounds(b);
  for (int a = 0; a < 3; ++a)
  {
    shift[a] = numPts > 0 ? 0.5 * (b[2 * a] + b[2 * a + 1]) : 0.0;
  }
  centres->SetNumberOfComponents(3);
  centres->SetNumberOfTuples(numPts);
  radii->SetNumberOfComponents(1);
  radii->SetNumberOfTuples(numPts);
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(numPts);
  const bool perPoint = radiusArray && radiusArray->GetNumberOfTuples() == numPts;
  const int n = colours.Components;
  for (vtkIdType i = 0; i < numPts; ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    for (int a = 0; a < 3; ++a)
    {
      centres->SetTypedComponent(i, a, static_cast<float>(p[a] - shift[a]));
    }
    radii->SetValue(i, perPoint ? static_cast<float>(radiusArray->GetComponent(i, 0)) : radius);
    const unsigned char* c = colours.Values + (colours.Count == numPts ? i * n : 0);
    const unsigned char value[4] = { c[0], n > 1 ? c[1] : c[0], n > 2 ? c[2] : c[0],
      n == 4 ? c[3] : (n == 2 ? c[1] : static_cast<unsigned char>(255)) };
    rgba->SetTypedTuple(i, value);
  }
}

void ShiftedModelView(vtkMatrix4x4* view, vtkMatrix4x4* actor, const double shift[3], float out[16])
{
  vtkNew<vtkMatrix4x4> translate, modelView, shifted;
  for (int a = 0; a < 3; ++a)
  {
    translate->SetElement(a, 3, shift[a]);
  }
  vtkMatrix4x4::Multiply4x4(view, actor, modelView);
  vtkMatrix4x4::Multiply4x4(modelView, translate, shifted);
  ColumnMajor(shifted, out);
}

float ImpostorRadiusScale(vtkMatrix4x4* actor)
{
  // A uniform scale s has |det| = s^3.
  vtkNew<vtkMatrix3x3> linear;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear->SetElement(r, c, actor->GetElement(r, c));
    }
  }
  return static_cast<float>(std::cbrt(std::abs(linear->Determinant())));
}

void AddImpostorShaderCode(std::map<vtkShader::Type, vtkShader*>& shaders, bool ao)
{
  // The point id (gl_VertexID: one point per impostor, in point order) goes on to the G-buffer
  // through the geometry shader.
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  if (vtkShaderProgram::Substitute(vs, "radiusVCVSOutput = radiusMC;",
        "radiusVCVSOutput = radiusMC * particleAORadiusScale;\n"
        "  particleAOIdVSOutput = gl_VertexID;"))
  {
    vtkShaderProgram::Substitute(vs, "//VTK::Camera::Dec",
      "uniform float particleAORadiusScale;\nflat out int particleAOIdVSOutput;\n//VTK::Camera::Dec");
    shaders[vtkShader::Vertex]->SetSource(vs);
  }
  std::string gs = shaders[vtkShader::Geometry]->GetSource();
  if (vtkShaderProgram::Substitute(gs, "radiusVCGSOutput = radiusVCVSOutput[0];",
        "radiusVCGSOutput = radiusVCVSOutput[0];\n  particleAOIdGSOutput = particleAOIdVSOutput[0];"))
  {
    vtkShaderProgram::Substitute(gs, "in float radiusVCVSOutput[];",
      "in float radiusVCVSOutput[];\nflat in int particleAOIdVSOutput[];\nflat out int particleAOIdGSOutput;");
    shaders[vtkShader::Geometry]->SetSource(gs);
  }
  if (ao)
  {
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    // VTK's tags stay after the additions: the sphere mapper and the render passes fill them.
    vtkShaderProgram::Substitute(
      fs, "//VTK::Normal::Dec", std::string(ParticleAOImpostorsShadeDec) + "//VTK::Normal::Dec");
    vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Impl",
      std::string(ParticleAOImpostorsShadeImpl) + "//VTK::DepthPeeling::Impl");
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
}

}
