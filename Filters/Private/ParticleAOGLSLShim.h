/**
 * @file ParticleAOGLSLShim.h
 * @brief Compiles the shared GLSL math files (Filters/glsl/ParticleAOCoverageExact.glsl,
 * ParticleAOCoverage.glsl) as C++.
 *
 * Formulas that both the GL compute kernels and the CPU reference need (the sphere/voxel coverage)
 * are written once, in the subset of GLSL 4.50 and C++ that both accept: float, int, bool, vec3/vec4,
 * built-ins that GLM also provides, `f`-suffixed literals, no arrays, no out parameters. Shaders
 * paste the .glsl text after their `#version` line; this header includes the same text inside a
 * namespace where GLM supplies vec3, abs, sqrt, dot, ..., so the CPU reference runs the very same
 * code, in float like the GPU. (The files use their own paoAtan/paoAtan2: GLSL leaves the precision
 * of the trigonometric built-ins to the implementation.)
 *
 * The definitions get internal linkage (unnamed namespace), so any number of translation units may
 * include this header. There is no double-precision instantiation: the shared files spell their
 * types as GLSL does (float, vec3), and retyping them would need the preprocessor.
 */
#ifndef ParticleAOGLSLShim_h
#define ParticleAOGLSLShim_h

#include <glm/glm.hpp>

namespace pao_glsl
{
namespace
{
using namespace glm;
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include "glsl/ParticleAOCoverageExact.glsl"
#include "glsl/ParticleAOCoverage.glsl"
#include "glsl/ParticleAOFixedPoint.glsl"
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
} // namespace
} // namespace pao_glsl

/// |sphere(c, r) ∩ [0,1]^3|: c and r in voxel units, relative to the voxel's min corner (see the .glsl).
inline float paoCoverageExact(const glm::vec3& c, float r)
{
  return pao_glsl::paoCoverageExact(c, r);
}

#endif
