// Ray-cast AO through the hash grid (the ground truth): cosine-weighted rays, exact ray-sphere
// tests, V = 0 when a sphere is entered within R. Scene units are world units relative to the
// hash grid's origin. Cells have edge >= 2 r_max, each sphere sits in the cell of its centre.
// A ray is split into segments no longer than a cell; for each segment every cell of its box
// grown by r_max is searched. A sphere that the ray enters in a segment has its centre within
// r_max of that segment, so in that box: no sphere overlapping a neighbouring cell is missed.
// A box row of cells (x0..x1, y, z) is one contiguous run of the sorted particles.
// Output: (visible rays, rays traced); rays accumulate over frames by additive blending.

// The grid's buffers and uniforms: glsl/ParticleAOSceneGPUHashGrid.glsl.
layout(std430, binding = 2) buffer ParticleAOOverBudget { uint overBudget; };

uniform int uRays;      // rays per pixel in this frame
uniform uint uFrame;    // seeds the random numbers

uint ParticleAOHash(uint v)
{
  // PCG hash (Jarzynski & Olano 2020)
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

float ParticleAORandom(inout uint s)
{
  s = ParticleAOHash(s);
  return float(s) * (1.0 / 4294967296.0);
}

// 1: a sphere is entered within (0, R]; 0: none; -1: the work budget ran out first.
int ParticleAOAnyHit(vec3 o, vec3 d, float R, inout uint work)
{
  int segments = max(1, int(ceil(R * uInvCellSize)));
  float segLength = R / float(segments);
  ivec3 last = uCellDims - 1;
  for (int s = 0; s < segments; ++s)
  {
    vec3 a = o + d * (segLength * float(s));
    vec3 b = o + d * (segLength * float(s + 1));
    vec3 lo = floor((min(a, b) - uMaxRadius) * uInvCellSize);
    vec3 hi = floor((max(a, b) + uMaxRadius) * uInvCellSize);
    if (any(lessThan(hi, vec3(0.0))) || any(greaterThan(lo, vec3(last))))
    {
      continue; // the box misses the grid: no particle there
    }
    ivec3 c0 = clamp(ivec3(lo), ivec3(0), last);
    ivec3 c1 = clamp(ivec3(hi), ivec3(0), last);
    for (int z = c0.z; z <= c1.z; ++z)
    {
      for (int y = c0.y; y <= c1.y; ++y)
      {
        uint row = uint(uCellDims.x) * (uint(y) + uint(uCellDims.y) * uint(z));
        uint first = cellStarts[row + uint(c0.x)];
        uint end = cellStarts[row + uint(c1.x) + 1u];
        work += 1u + (end - first);
        if (uBudget > 0u && work > uBudget)
        {
          return -1;
        }
        for (uint i = first; i < end; ++i)
        {
          vec4 sphere = sortedParticles[i];
          vec3 oc = o - sphere.xyz;
          float bq = dot(oc, d);
          float cq = dot(oc, oc) - sphere.w * sphere.w;
          float disc = bq * bq - cq;
          if (disc >= 0.0)
          {
            float t0 = -bq - sqrt(disc);
            if (t0 > 0.0 && t0 <= R)
            {
              return 1;
            }
          }
        }
      }
    }
  }
  return 0;
}

vec4 ParticleAOEstimate(vec3 p, vec3 n, ivec2 pixel)
{
  vec3 b1, b2;
  ParticleAOBasis(n, b1, b2);
  // Start just outside the particle's own sphere (its surface is below the tangent plane).
  vec3 o = p + n * (1e-3 * uMaxRadius);
  uint seed = ParticleAOHash(uint(pixel.x) + ParticleAOHash(uint(pixel.y) + ParticleAOHash(uFrame)));
  uint work = 0u;
  float visible = 0.0;
  float traced = 0.0;
  for (int r = 0; r < uRays; ++r)
  {
    // Cosine-weighted direction: a uniform disc sample lifted to the hemisphere (Malley).
    float u1 = ParticleAORandom(seed);
    float u2 = ParticleAORandom(seed);
    float radius = sqrt(u1);
    float phi = 6.28318530718 * u2;
    vec3 local = vec3(radius * cos(phi), radius * sin(phi), sqrt(max(0.0, 1.0 - u1)));
    vec3 d = normalize(b1 * local.x + b2 * local.y + n * local.z);
    int hit = ParticleAOAnyHit(o, d, uAORadius, work);
    if (hit < 0)
    {
      atomicOr(overBudget, 1u); // reported on the CPU: fewer rays per frame are needed
      break;
    }
    visible += hit == 0 ? 1.0 : 0.0;
    traced += 1.0;
  }
  return vec4(visible, traced, 0.0, 0.0);
}
