// The GPU hash grid both estimators read (Filters/ParticleAOSceneGPU.h): cells of edge >= 2 r_max
// in world units from the grid's origin, each sphere in the cell of its centre; the spheres of a
// row of cells (x0..x1, y, z) are one contiguous run of the sorted particles.

layout(std430, binding = 0) readonly buffer ParticleAOCellStarts { uint cellStarts[]; };
layout(std430, binding = 1) readonly buffer ParticleAOSortedParticles { vec4 sortedParticles[]; };

uniform ivec3 uCellDims;
uniform float uInvCellSize;
uniform float uMaxRadius;
uniform uint uBudget;   // most loop iterations per pixel (llvmpipe stops loops at 65,535); 0 = none
