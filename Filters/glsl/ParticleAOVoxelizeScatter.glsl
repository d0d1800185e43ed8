// Scatter: one invocation per particle (per tile of its voxel box, see below); it adds its
// coverage to every voxel its sphere's box touches, with atomics. The same shader serves unsorted input (Scatter) and the counting-sorted
// particles (ScatterSorted: neighbours write neighbouring voxels, so writes coalesce).
// PARTICLEAO_ATOMIC_FLOAT 1: GL_NV_shader_atomic_float (its #extension line comes with the define,
// before any code); 0: a compare-and-swap loop on the float's bits.
#if PARTICLEAO_ATOMIC_FLOAT
layout(std430, binding = 1) buffer Accumulated { float accumulated[]; };
#else
layout(std430, binding = 1) buffer Accumulated { uint accumulated[]; };
#endif
layout(std430, binding = 0) readonly buffer Particles { vec4 particles[]; };
// Duplicates merged on the host (vtkParticleHashGrid::SetMergeDuplicates): particle i stands for
// multiplicity[i] (uMultiplicity 1: particles in input order) or multiplicity[ids[i]]
// (uMultiplicity 2: sorted particles) identical spheres; uMultiplicity 0: each counts once.
layout(std430, binding = 2) readonly buffer Ids { uint ids[]; };
layout(std430, binding = 3) readonly buffer Multiplicity { uint multiplicity[]; };
uniform uint uMultiplicity;

uniform uint uCount;          // particles x uTiles invocations
uniform uint uTiles;          // tiles per particle (1 when uTileSize is 0)
uniform uint uTileSize;       // voxels of the box per invocation, 0 = the whole box. Bounded work
                              // per invocation: llvmpipe stops loops after 65,535 iterations.
uniform ivec3 uVoxelDims;     // the voxels computed: a box of the grid
uniform ivec3 uIndexOffset;   // the box's first voxel in the grid
uniform vec3 uVoxelOffset;
uniform float uVoxelSize;
uniform int uSamplesPerAxis;

void AddTo(uint v, float value)
{
#if PARTICLEAO_ATOMIC_FLOAT
  atomicAdd(accumulated[v], value);
#else
  uint expected = accumulated[v];
  for (;;)
  {
    uint desired = floatBitsToUint(uintBitsToFloat(expected) + value);
    uint found = atomicCompSwap(accumulated[v], expected, desired);
    if (found == expected)
    {
      break;
    }
    expected = found;
  }
#endif
}

void main()
{
  uint invocation = ParticleAOLinearIndex();
  if (invocation >= uCount)
  {
    return;
  }
  uint i = invocation / uTiles;
  uint tile = invocation % uTiles;
  vec4 p = particles[i];
  float copies = uMultiplicity == 0u ? 1.0 : float(multiplicity[uMultiplicity == 1u ? i : ids[i]]);
  float invVoxelSize = 1.0 / uVoxelSize;
  vec3 rel = (p.xyz - uVoxelOffset) * invVoxelSize - vec3(uIndexOffset); // in the box
  float r = p.w * invVoxelSize;
  ivec3 v0 = clamp(ivec3(floor(rel - vec3(r))), ivec3(0), uVoxelDims - ivec3(1));
  ivec3 v1 = clamp(ivec3(floor(rel + vec3(r))), ivec3(0), uVoxelDims - ivec3(1));
  if (any(lessThan(rel + vec3(r), vec3(0.0))) || any(greaterThanEqual(rel - vec3(r), vec3(uVoxelDims))))
  {
    return; // outside user bounds
  }
  // One loop over the box's voxels (x fastest).
  ivec3 box = v1 - v0 + ivec3(1);
  int total = box.x * box.y * box.z;
  int begin = uTileSize == 0u ? 0 : int(tile * uTileSize);
  int end = uTileSize == 0u ? total : min(total, begin + int(uTileSize));
  for (int n = begin; n < end; ++n)
  {
    ivec3 v = v0 + ivec3(n % box.x, (n / box.x) % box.y, n / (box.x * box.y));
    vec3 lo = uVoxelOffset + vec3(v + uIndexOffset) * uVoxelSize;
    float c = paoVoxelCoverage(p, lo, invVoxelSize, uSamplesPerAxis);
    if (c > 0.0)
    {
      AddTo(uint(v.x) + uint(uVoxelDims.x) * (uint(v.y) + uint(uVoxelDims.y) * uint(v.z)), c * copies);
    }
  }
}
