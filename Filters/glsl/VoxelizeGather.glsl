// Gather: one invocation per voxel, no atomics. The voxel reads only the hash-grid cells that
// its cube grown by the largest radius reaches, and sums the coverage of their particles.
//
// Bounded work per invocation: some GL implementations cap the loop iterations of one shader
// invocation (Mesa's llvmpipe: 65,535 for all loops together, after which loops silently stop).
// With uBudget > 0 a pass reads at most uBudget candidates of each voxel, starting after the
// first uSkip, adds their sum to the voxel, and raises `more` when candidates remain; the host
// runs passes until none remain (usually one). uBudget 0 reads everything in one pass.
layout(std430, binding = 0) readonly buffer CellStarts { uint cellStarts[]; };
layout(std430, binding = 1) readonly buffer SortedParticles { vec4 sortedParticles[]; };
layout(std430, binding = 2) buffer Density { float density[]; };
layout(std430, binding = 3) writeonly buffer More { uint more; };

uniform uint uCount;          // voxels
uniform ivec3 uVoxelDims;
uniform vec3 uVoxelOffset;    // voxel grid origin relative to the hash grid origin
uniform float uVoxelSize;
uniform float uInvCellSize;
uniform ivec3 uCellDims;
uniform float uMaxRadius;
uniform int uSamplesPerAxis;  // 0 = exact
uniform int uAccumulate;      // 0: the first pass writes the voxel; 1: passes add to it
uniform uint uSkip;           // candidates read by earlier passes
uniform uint uBudget;         // candidates per pass, 0 = all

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
  uint seen = 0u;  // candidates before the current row
  uint done = 0u;  // candidates read by this pass
  bool full = false;
  for (int z = c0.z; z <= c1.z && !full; ++z)
  {
    for (int y = c0.y; y <= c1.y && !full; ++y)
    {
      // Cells along x are contiguous, and so are their particles: one run per row.
      uint rowStart = ParticleAOCellIndex(ivec3(c0.x, y, z), uCellDims);
      uint first = cellStarts[rowStart];
      uint last = cellStarts[rowStart + uint(c1.x - c0.x) + 1u];
      uint k = first + (uSkip > seen ? min(uSkip - seen, last - first) : 0u);
      seen += last - first;
      for (; k < last; ++k)
      {
        if (uBudget != 0u && done == uBudget)
        {
          full = true;
          break;
        }
        sum += paoVoxelCoverage(sortedParticles[k], lo, invVoxelSize, uSamplesPerAxis);
        done += 1u;
      }
    }
  }
  if (full)
  {
    more = 1u; // every writer writes the same value
  }
  if (uAccumulate != 0 || uSkip > 0u)
  {
    density[v] += sum;
  }
  else
  {
    density[v] = sum;
  }
}
