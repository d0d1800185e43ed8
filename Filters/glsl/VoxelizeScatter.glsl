// Scatter: one invocation per particle; it adds its coverage to every voxel its sphere's box
// touches, with atomics. The same shader serves unsorted input (Scatter) and the counting-sorted
// particles (ScatterSorted: neighbours write neighbouring voxels, so writes coalesce).
// PARTICLEAO_ATOMIC_FLOAT 1: GL_NV_shader_atomic_float (its #extension line comes with the define,
// before any code); 0: a compare-and-swap loop on the float's bits.
#if PARTICLEAO_ATOMIC_FLOAT
layout(std430, binding = 1) buffer Accumulated { float accumulated[]; };
#else
layout(std430, binding = 1) buffer Accumulated { uint accumulated[]; };
#endif
layout(std430, binding = 0) readonly buffer Particles { vec4 particles[]; };

uniform uint uCount;          // particles
uniform ivec3 uVoxelDims;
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
  uint i = ParticleAOLinearIndex();
  if (i >= uCount)
  {
    return;
  }
  vec4 p = particles[i];
  float invVoxelSize = 1.0 / uVoxelSize;
  vec3 rel = (p.xyz - uVoxelOffset) * invVoxelSize;
  float r = p.w * invVoxelSize;
  ivec3 v0 = clamp(ivec3(floor(rel - vec3(r))), ivec3(0), uVoxelDims - ivec3(1));
  ivec3 v1 = clamp(ivec3(floor(rel + vec3(r))), ivec3(0), uVoxelDims - ivec3(1));
  if (any(lessThan(rel + vec3(r), vec3(0.0))) || any(greaterThanEqual(rel - vec3(r), vec3(uVoxelDims))))
  {
    return; // outside user bounds
  }
  for (int z = v0.z; z <= v1.z; ++z)
  {
    for (int y = v0.y; y <= v1.y; ++y)
    {
      for (int x = v0.x; x <= v1.x; ++x)
      {
        vec3 lo = uVoxelOffset + vec3(x, y, z) * uVoxelSize;
        float c = paoVoxelCoverage(p, lo, invVoxelSize, uSamplesPerAxis);
        if (c > 0.0)
        {
          AddTo(uint(x) + uint(uVoxelDims.x) * (uint(y) + uint(uVoxelDims.y) * uint(z)), c);
        }
      }
    }
  }
}
