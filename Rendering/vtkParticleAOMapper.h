/**
 * @class   vtkParticleAOMapper
 * @brief   Draws particles as sphere impostors (ambient occlusion: see the warning).
 *
 * vtkParticleAOMapper draws every point of its vtkPolyData input as a sphere impostor: a
 * screen-aligned quad whose fragment shader ray-traces the sphere, writing the true depth
 * (gl_FragDepth), so spheres intersect each other and other actors correctly, under perspective
 * and parallel cameras. The radius of each sphere comes from the point-data array named by
 * RadiusArrayName (default "radius"), else the constant Radius; colours follow the usual VTK
 * scalar mapping. As in vtkOpenGLSphereMapper, only points of vertex cells are drawn (readers of
 * particle files make one vertex per point; add them with vtkVertexGlyphFilter otherwise).
 *
 * It extends vtkOpenGLSphereMapper and keeps its shader tags and names, so it composes with
 * VTK's picking and render passes such as vtkSSAOPass.
 *
 * @warning Ambient occlusion (cone-traced on the GPU density pyramid, and ray-cast) is not
 * implemented yet: the only mode today is AO off (see the project's open issue on the mapper).
 *
 * @sa vtkParticleVoxelizer vtkOpenGLSphereMapper
 */
#ifndef vtkParticleAOMapper_h
#define vtkParticleAOMapper_h

#include "particleaoRenderingModule.h" // For export macro
#include "vtkOpenGLSphereMapper.h"

#include <string> // For ivars

class PARTICLEAORENDERING_EXPORT vtkParticleAOMapper : public vtkOpenGLSphereMapper
{
public:
  static vtkParticleAOMapper* New();
  vtkTypeMacro(vtkParticleAOMapper, vtkOpenGLSphereMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Point-data array with each particle's radius. Default is "radius". When the input has no
   * such array, every sphere has radius Radius (vtkOpenGLSphereMapper::SetRadius, default 1.0
   * here).
   */
  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  ///@}

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;

protected:
  vtkParticleAOMapper();
  ~vtkParticleAOMapper() override;

  std::string RadiusArrayName = "radius";

private:
  vtkParticleAOMapper(const vtkParticleAOMapper&) = delete;
  void operator=(const vtkParticleAOMapper&) = delete;
};

#endif
