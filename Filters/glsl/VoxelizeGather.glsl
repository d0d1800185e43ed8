// Gather: one invocation per voxel, no atomics. The voxel reads only the hash-grid cells that
// its cube grown by the largest radius reaches, and sums the coverage of their particles.
layout(std430, binding = 0) readonly buffer CellStarts { uint cellStarts[]; };
layout(std430, binding = 1) readonly buffer SortedParticles { vec4 sortedParticles[]; };
layout(std430, binding = 2) buffer Density { float density[]; };

uniform uint uCount;          // voxels
uniform ivec3 uVoxelDims;
uniform vec3 uVoxelOffset;    // voxel grid origin relative to the hash grid origin
uniform float uVoxelSize;
uniform float uInvCellSize;
uniform ivec3 uCellDims;
uniform float uMaxRadius;
uniform int uSamplesPerAxis;  // 0 = exact
uniform int uAccumulate;      // 1: add the unclamped sum (a scatter and the clamp follow)

void main()
{
  uint v = ParticleAOLinearIndex();
  if (v >= uCount)
  {
    return;
  }
  uint nx = uint(uVoxelDims.x), ny = uint(uVoxelDims.y);
  ivec3 ijk = ivec3(int(v % nx), int((v / nx) % ny), int(v / (nx * ny)));
  vec3 lo = uVoxelOffset + vec3(ijk) * uVoxelSize;
  vec3 reach = vec3(uMaxRadius);
  ivec3 c0 = ParticleAOCellOf(lo - reach, vec3(uInvCellSize), uCellDims);
  ivec3 c1 = ParticleAOCellOf(lo + vec3(uVoxelSize) + reach, vec3(uInvCellSize), uCellDims);
  float invVoxelSize = 1.0 / uVoxelSize;
  float sum = 0.0;
  for (int z = c0.z; z <= c1.z; ++z)
  {
    for (int y = c0.y; y <= c1.y; ++y)
    {
      // Cells along x are contiguous, and so are their particles: one run per row.
      uint rowStart = ParticleAOCellIndex(ivec3(c0.x, y, z), uCellDims);
      uint first = cellStarts[rowStart];
      uint last = cellStarts[rowStart + uint(c1.x - c0.x) + 1u];
      for (uint k = first; k < last; ++k)
      {
        sum += paoVoxelCoverage(sortedParticles[k], lo, invVoxelSize, uSamplesPerAxis);
      }
    }
  }
  if (uAccumulate != 0)
  {
    density[v] += sum;
  }
  else
  {
    density[v] = min(sum, 1.0); // the clamp of DESIGN.md, before any mip level
  }
}
