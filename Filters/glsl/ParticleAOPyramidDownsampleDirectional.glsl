// One level of the directional opacity pyramid (the CPU version is BuildDirectionalPyramidCPU,
// Private/ParticleAOPyramidDirectional.cxx): 3 floats per coarse voxel, its opacity when crossed along x, y and z.
// Crossing a coarse voxel along axis a crosses one of its 4 pairs of children along a; the pair
// lets through the product of the two children's transmittances, and the coarse voxel the mean
// over the 4 pairs. A child outside the fine level (odd dimension) is empty.
layout(std430, binding = 0) readonly buffer Fine { float fine[]; };
layout(std430, binding = 1) writeonly buffer Coarse { float coarse[]; };

uniform uint uCount; // coarse voxels
uniform ivec3 uFineDims;
uniform ivec3 uCoarseDims;
uniform int uFineComponents; // 1: the fine level is the density (level 0); 3: directional
uniform int uExpand;         // 1: level 0 itself, the clamped density along every axis

float FineOpacity(ivec3 f, int axis)
{
  if (any(greaterThanEqual(f, uFineDims)))
  {
    return 0.0;
  }
  uint v = uint(f.x) + uint(uFineDims.x) * (uint(f.y) + uint(uFineDims.y) * uint(f.z));
  return uFineComponents == 1 ? clamp(fine[v], 0.0, 1.0) : fine[3u * v + uint(axis)];
}

void main()
{
  uint v = ParticleAOLinearIndex();
  if (v >= uCount)
  {
    return;
  }
  if (uExpand != 0)
  {
    float d = clamp(fine[v], 0.0, 1.0);
    coarse[3u * v] = d;
    coarse[3u * v + 1u] = d;
    coarse[3u * v + 2u] = d;
    return;
  }
  uint nx = uint(uCoarseDims.x), ny = uint(uCoarseDims.y);
  ivec3 base = 2 * ivec3(int(v % nx), int((v / nx) % ny), int(v / (nx * ny)));
  for (int axis = 0; axis < 3; ++axis)
  {
    ivec3 along = ivec3(axis == 0, axis == 1, axis == 2);
    ivec3 u = ivec3(axis == 1, axis == 2, axis == 0); // the two lateral axes
    ivec3 w = ivec3(axis == 2, axis == 0, axis == 1);
    float transmitted = 0.0;
    for (int du = 0; du < 2; ++du)
    {
      for (int dw = 0; dw < 2; ++dw)
      {
        ivec3 front = base + du * u + dw * w;
        transmitted += (1.0 - FineOpacity(front, axis)) * (1.0 - FineOpacity(front + along, axis));
      }
    }
    coarse[3u * v + uint(axis)] = 1.0 - 0.25 * transmitted;
  }
}
