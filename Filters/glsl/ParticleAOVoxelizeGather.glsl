// Gather: one invocation per voxel, no atomics. The voxel reads only the hash-grid cells that
// its cube grown by the largest radius reaches, and sums the coverage of their particles in
// fixed point (ParticleAOFixedPoint.glsl): the sum's bits do not depend on the order in which particles
// are visited, so a gather is reproducible run to run and over any split of the particles
// (passes, MPI ranks). ParticleAOVoxelizeClamp.glsl turns the sums into densities.
//
// Bounded work per invocation: some GL implementations cap the loop iterations of one shader
// invocation (Mesa's llvmpipe: 65,535 for all loops together, after which loops silently stop).
// With uBudget > 0 each pass spends at most uBudget units per voxel (a candidate that misses the
// voxel or contains it costs 1, one that cuts it uPerCall: the worst-case loop count of the
// coverage formula), records where it stopped in `progress`, and raises `more`; the host runs
// passes until no voxel has candidates left (usually one). uBudget 0 reads all in one pass.
// Lanes in lockstep pay for the dearest lane at each candidate: the host divides the budget by
// the lanes (VoxelizeSettings::SimdLanes).
//
// Work skipped (as the CPU's octant kernel, ParticleAOVoxelizeCPU.cxx): a voxel whose sum reached
// 1 (2^30 in fixed point, with the earlier passes' sum) takes no more candidates, as min(1, sum)
// cannot change: a voxel inside a sphere stops at it; a candidate identical to the one before
// (duplicates share a cell and sit side by side in it) adds the value computed for it, at cost 1.
// Duplicates merged on the host (vtkParticleHashGrid::SetMergeDuplicates): with uMultiplicity 1
// a sorted particle k stands for multiplicity[sortedIds[k]] identical spheres, whose value is
// added that many times at once (paoAddFixedTimes: the same sum as the copies one by one).
layout(std430, binding = 0) readonly buffer CellStarts { uint cellStarts[]; };
layout(std430, binding = 1) readonly buffer SortedParticles { vec4 sortedParticles[]; };
layout(std430, binding = 2) buffer Sums { uint sums[]; }; // fixed point, see above
layout(std430, binding = 3) writeonly buffer More { uint more; };
layout(std430, binding = 4) buffer Progress { uint progress[]; }; // next candidate, or ~0u: done
layout(std430, binding = 5) readonly buffer SortedIds { uint sortedIds[]; };
layout(std430, binding = 6) readonly buffer Multiplicity { uint multiplicity[]; };

uniform uint uCount;          // voxels
uniform ivec3 uVoxelDims;     // the voxels computed: a box of the grid
uniform ivec3 uIndexOffset;   // the box's first voxel in the grid
uniform vec3 uVoxelOffset;    // voxel grid origin relative to the hash grid origin
uniform float uVoxelSize;
uniform float uInvCellSize;
uniform ivec3 uCellDims;
uniform float uMaxRadius;
uniform int uSamplesPerAxis;  // 0 = exact
uniform uint uPass;           // 0 for the first pass
uniform uint uBudget;         // work units per voxel and pass, 0 = unlimited
uniform uint uPerCall;        // units of a candidate that cuts the voxel
uniform uint uMultiplicity;   // 1: read multiplicity[sortedIds[k]]; 0: every particle counts once

void main()
{
  uint v = ParticleAOLinearIndex();
  if (v >= uCount)
  {
    return;
  }
  uint nx = uint(uVoxelDims.x), ny = uint(uVoxelDims.y);
  ivec3 ijk = ivec3(int(v % nx), int((v / nx) % ny), int(v / (nx * ny)));
  vec3 lo = uVoxelOffset + vec3(ijk + uIndexOffset) * uVoxelSize;
  vec3 reach = vec3(uMaxRadius);
  ivec3 c0 = ParticleAOCellOf(lo - reach, vec3(uInvCellSize), uCellDims);
  ivec3 c1 = ParticleAOCellOf(lo + vec3(uVoxelSize) + reach, vec3(uInvCellSize), uCellDims);
  float invVoxelSize = 1.0 / uVoxelSize;
  uint start = 0u;
  if (uPass > 0u)
  {
    start = progress[v];
    if (start == 0xFFFFFFFFu)
    {
      return;
    }
  }
  uint sum = 0u;
  uint before = uPass > 0u ? sums[v] : 0u; // the earlier passes' sum
  uint seen = 0u; // candidates before the current row
  uint used = 0u; // work units spent by this pass
  uint stop = 0u; // where this pass stopped, when full
  bool full = false;
  bool saturated = before >= 1073741824u;
  vec4 previous = vec4(0.0);
  uint previousValue = 0u;
  bool havePrevious = false;
  for (int z = c0.z; z <= c1.z && !full && !saturated; ++z)
  {
    for (int y = c0.y; y <= c1.y && !full && !saturated; ++y)
    {
      // Cells along x are contiguous, and so are their particles: one run per row.
      uint rowStart = ParticleAOCellIndex(ivec3(c0.x, y, z), uCellDims);
      uint first = cellStarts[rowStart];
      uint last = cellStarts[rowStart + uint(c1.x - c0.x) + 1u];
      uint k = first + (start > seen ? min(start - seen, last - first) : 0u);
      for (; k < last; ++k)
      {
        vec4 particle = sortedParticles[k];
        bool repeat = havePrevious && all(equal(particle, previous));
        vec3 c = (particle.xyz - lo) * invVoxelSize;
        float r = particle.w * invVoxelSize;
        vec3 nearest = clamp(c, vec3(0.0), vec3(1.0)) - c;
        bool misses = dot(nearest, nearest) >= r * r; // coverage 0: no formula, cost 1
        vec3 farthest = max(abs(c), abs(c - vec3(1.0)));
        uint cost = (repeat || misses || dot(farthest, farthest) <= r * r) ? 1u : uPerCall;
        if (uBudget != 0u && used + cost > uBudget)
        {
          full = true;
          stop = seen + (k - first);
          break;
        }
        used += cost;
        if (!misses)
        {
          uint value = repeat ? previousValue
                              : paoToFixed(paoVoxelCoverage(particle, lo, invVoxelSize, uSamplesPerAxis));
          previous = particle;
          previousValue = value;
          havePrevious = true;
          sum = uMultiplicity != 0u ? paoAddFixedTimes(sum, value, multiplicity[sortedIds[k]])
                                    : paoAddFixed(sum, value);
          if (paoAddFixed(before, sum) >= 1073741824u)
          {
            saturated = true; // min(1, sum) is 1 whatever comes next
            break;
          }
        }
      }
      seen += last - first;
    }
  }
  full = full && !saturated;
  if (uBudget != 0u)
  {
    progress[v] = full ? stop : 0xFFFFFFFFu;
  }
  if (full)
  {
    more = 1u; // every writer writes the same value
  }
  if (uPass > 0u)
  {
    sums[v] = paoAddFixed(sums[v], sum);
  }
  else
  {
    sums[v] = sum;
  }
}
