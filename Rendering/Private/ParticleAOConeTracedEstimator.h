/**
 * @file ParticleAOConeTracedEstimator.h
 * @brief vtkParticleAOMapper's ConeTraced estimator: voxel cone tracing on the scene's density
 * pyramid (glsl/ParticleAOConeTracedEstimatorFS.glsl) after an exact near field against the hash
 * grid's spheres (glsl/ParticleAOConeTracedEstimatorNearField.glsl), whose per-sphere cover of the
 * near rays is read from a table (ParticleAONearFieldCover.h).
 *
 * Scene coordinates are voxels of level 0 from the voxel grid's corner; the near field works in
 * world units from the hash grid's origin (uVoxelToGrid). One program per number of near-field
 * rays (a #define: the rays' share 1/n; the covers come from the table, no loop runs over the
 * rays) and pyramid kind. One draw gives the estimate.
 */
#ifndef ParticleAOConeTracedEstimator_h
#define ParticleAOConeTracedEstimator_h

#include "ParticleAOConeSet.h"
#include "ParticleAOEstimator.h"

#include <map>

namespace particleao
{

struct ConeTracedSettings
{
  ConeSet Cones;                 ///< directions and weights (MakeConeSet)
  double TanHalfAperture = 0.0;  ///< tan of half of Cones.ApertureDegrees
  double LevelBias = 0.0;        ///< pyramid levels finer than each sample's footprint
  int NearRays = 0;              ///< the near field's rays (0...32; 0: none)
  double NearLength = 0.0;       ///< the near field's length in world units (<= R; 0: none)
  bool Directional = false;      ///< read the scene's directional opacity pyramid, not the mean
};

class ConeTracedEstimator : public AOEstimator
{
public:
  ConeTracedEstimator();
  void SetSettings(const ConeTracedSettings& settings);

  std::string FragmentSource() const override;
  void SceneFrame(const SceneGPU& scene, const double*& origin, double& scale) const override;
  void Bind(
    vtkOpenGLRenderWindow* window, vtkShaderProgram* program, const SceneGPU& scene) override;
  void Unbind(vtkOpenGLRenderWindow* window) override;
  void Release(vtkOpenGLRenderWindow* window) override;

  /// The near rays' half-width (tan) for `rays` rays: half a ray's share of the hemisphere.
  static double NearTanHalfWidth(int rays);

private:
  // The near field's cover table (ParticleAONearFieldCover.h) for the present number of rays as
  // a 3D RGBA32UI texture, made once per number of rays (4 MiB each); bound (active texture
  // already chosen) by the call.
  void UploadNearCover();

  ConeTracedSettings Settings;
  int NearRays = 0;  // the rays traced: 0 when NearLength is 0
  int PyramidUnit = -1; // the texture unit Bind gave the pyramid
  int NearCoverUnit = -1; // the one it gave the near field's cover table
  std::map<int, unsigned int> NearCoverTextures; // per number of rays
};

}

#endif
