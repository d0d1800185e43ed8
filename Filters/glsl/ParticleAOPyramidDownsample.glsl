// One mip level: each coarse voxel is the mean of its 2x2x2 children; a child outside the fine
// level (odd dimension) counts as 0.
layout(std430, binding = 0) readonly buffer Fine { float fine[]; };
layout(std430, binding = 1) writeonly buffer Coarse { float coarse[]; };

uniform uint uCount; // coarse voxels
uniform ivec3 uFineDims;
uniform ivec3 uCoarseDims;

void main()
{
  uint v = ParticleAOLinearIndex();
  if (v >= uCount)
  {
    return;
  }
  uint nx = uint(uCoarseDims.x), ny = uint(uCoarseDims.y);
  ivec3 ijk = ivec3(int(v % nx), int((v / nx) % ny), int(v / (nx * ny)));
  float sum = 0.0;
  for (int dz = 0; dz < 2; ++dz)
  {
    for (int dy = 0; dy < 2; ++dy)
    {
      for (int dx = 0; dx < 2; ++dx)
      {
        ivec3 f = 2 * ijk + ivec3(dx, dy, dz);
        if (all(lessThan(f, uFineDims)))
        {
          sum += fine[uint(f.x) + uint(uFineDims.x) * (uint(f.y) + uint(uFineDims.y) * uint(f.z))];
        }
      }
    }
  }
  coarse[v] = sum * 0.125;
}
