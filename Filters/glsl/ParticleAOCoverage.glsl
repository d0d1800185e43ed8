// Coverage of a voxel by a sphere, written in the subset of GLSL and C++ (GLM) that both share:
// the compute shaders and the CPU reference (through ParticleAOGLSLShim.h) compile this same text.
// Needs paoCoverageExact (ParticleAOCoverageExact.glsl) before it. All quantities are in voxel units,
// relative to the voxel's min corner: the voxel is the unit cube [0,1]^3.

// Sampled(k): the fraction of the k^3 regular sub-samples (cell centres of a k x k x k split of
// the voxel) that lie inside the sphere (the thesis' method). Exact for the cheap cases.
float paoCoverageSampled(vec3 c, float r, int k)
{
  // Nearest and farthest points of the unit cube from the centre.
  vec3 near = clamp(c, vec3(0.0f), vec3(1.0f)) - c;
  vec3 far = max(abs(c), abs(c - vec3(1.0f)));
  float r2 = r * r;
  if (dot(near, near) > r2)
  {
    return 0.0f;
  }
  if (dot(far, far) <= r2)
  {
    return 1.0f;
  }
  float step = 1.0f / float(k);
  int inside = 0;
  for (int z = 0; z < k; ++z)
  {
    float dz = (float(z) + 0.5f) * step - c.z;
    for (int y = 0; y < k; ++y)
    {
      float dy = (float(y) + 0.5f) * step - c.y;
      float dyz = dy * dy + dz * dz;
      for (int x = 0; x < k; ++x)
      {
        float dx = (float(x) + 0.5f) * step - c.x;
        if (dx * dx + dyz <= r2)
        {
          inside += 1;
        }
      }
    }
  }
  return float(inside) / float(k * k * k);
}

// c(p, v) for a particle (xyz, r: world units relative to some origin) and a voxel whose min
// corner `voxelLo` is relative to the same origin. samplesPerAxis 0 = Exact, k > 0 = Sampled(k).
float paoVoxelCoverage(vec4 particle, vec3 voxelLo, float invVoxelSize, int samplesPerAxis)
{
  vec3 c = (vec3(particle.x, particle.y, particle.z) - voxelLo) * invVoxelSize;
  float r = particle.w * invVoxelSize;
  if (samplesPerAxis > 0)
  {
    return paoCoverageSampled(c, r, samplesPerAxis);
  }
  return paoCoverageExact(c, r);
}
