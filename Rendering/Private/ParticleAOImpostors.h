/**
 * @file ParticleAOImpostors.h
 * @brief What vtkParticleAOMapper changes in vtkOpenGLSphereMapper's impostor draw: the arrays
 * its shaders read, the shader code it adds, and the transforms it sets.
 *
 * The impostors are VTK's own (one point per sphere, a square drawn around it by the geometry
 * shader, the sphere ray-cast per fragment). vtkParticleAOMapper adds three things to them:
 *  - centres shifted to the middle of their bounds before they become float (data far from the
 *    origin keeps float's precision around itself), the shift added back in double in the
 *    model-view matrix;
 *  - radii scaled with the actor (VTK's sphere mapper leaves them in model units, so a scaled
 *    actor would draw spheres that do not match its AO scene);
 *  - the point id on to the G-buffer (the surface cache's key), and the G-buffer's outputs or the
 *    shaded colour times A (glsl/ParticleAOImpostorsShadeDec.glsl and ShadeImpl.glsl).
 */
#ifndef ParticleAOImpostors_h
#define ParticleAOImpostors_h

#include "vtkShader.h"
#include "vtkType.h"

#include <map>

class vtkDataArray;
class vtkFloatArray;
class vtkMatrix4x4;
class vtkPolyData;
class vtkUnsignedCharArray;

namespace particleao
{

/// The colours the impostors take: one RGBA per point (`count` = the points) or one for all
/// (`count` = 1), each of `components` (1-4) bytes: grey, grey + alpha, RGB or RGBA.
struct ImpostorColours
{
  const unsigned char* Values;
  vtkIdType Count;
  int Components;
};

/**
 * The three arrays the sphere mapper's shaders read, for `poly`'s points: `centres` (vertexMC:
 * the points minus `shift`, which this sets to the middle of their bounds), `radii` (radiusMC:
 * the point array `radiusArray` when it has a tuple per point, else `radius`) and `rgba`
 * (scalarColor).
 */
void ImpostorArrays(vtkPolyData* poly, const ImpostorColours& colours, vtkDataArray* radiusArray,
  float radius, double shift[3], vtkFloatArray* centres, vtkFloatArray* radii,
  vtkUnsignedCharArray* rgba);

/// The model-view matrix of the shifted centres, column-major: view x actor x translate(shift),
/// composed in double.
void ShiftedModelView(vtkMatrix4x4* view, vtkMatrix4x4* actor, const double shift[3], float out[16]);

/// The factor the actor's matrix scales radii by: s for a uniform scale s, the geometric mean of
/// the axes' scales for another.
float ImpostorRadiusScale(vtkMatrix4x4* actor);

/**
 * vtkParticleAOMapper's additions to the sphere mapper's shaders (before the superclass fills
 * VTK's tags): the radius scale and the point id in the vertex and geometry shaders, and, with
 * `ao`, the G-buffer's outputs and the shading by A in the fragment shader.
 */
void AddImpostorShaderCode(std::map<vtkShader::Type, vtkShader*>& shaders, bool ao);

}

#endif
