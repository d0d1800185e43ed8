/**
 * @file ParticleAOSoftwareGL.h
 * @brief Whether a GL implementation runs on the CPU itself (Mesa's llvmpipe, softpipe, swrast;
 * SwiftShader), where ParticleAO's CPU kernels (every core, exact coverage by octant volumes)
 * are several times faster than the same work as compute shaders (RESULTS.md).
 *
 * One rule for the AO mapper's scene (ParticleAOSceneGPU) and vtkParticleVoxelizer's Backend
 * Auto.
 */
#ifndef ParticleAOSoftwareGL_h
#define ParticleAOSoftwareGL_h

#include <string>

namespace particleao
{

/// True when GL_RENDERER `renderer` names a GL that runs on the CPU (case-insensitive).
bool IsSoftwareGL(const std::string& renderer);

}

#endif
