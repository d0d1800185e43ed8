// The near field of cone tracing, from the spheres themselves: PARTICLEAO_NEAR_RAYS fixed thick rays
// (cosine-weighted, in the (b1, b2, n) frame of the surface; glsl source gets the count as a
// #define, so the loops unroll and the rays' openness stays in registers) against the spheres of
// the hash grid (glsl/ParticleAOSceneGPUHashGrid.glsl) up to uNearLength. A thick ray is the axis of a small
// cone of half-width tan = uNearTan: a sphere whose centre passes at distance d_perp from the axis
// covers it by clamp(1/2 + (r - d_perp) / (2 |oc| tan), 0, 1) (a linear ramp across the sphere's
// silhouette), and the ray's openness is 1 - the largest cover of the spheres it meets within
// uNearLength (a ray entering a sphere is closed: binary rays when uNearTan = 0).
// One pass over the spheres with centres within uNearLength + r_max of p, in the box of the
// half ball above the tangent plane; spheres out of reach, below the plane, or the pixel's own
// are skipped. The spheres' count is held to the loop budget uBudget (as the ray caster's):
// beyond it the near field gives up and the caller traces cones from the surface instead.
// Scene units: world units from the hash grid's origin.

uniform vec3 uNearDirs[PARTICLEAO_NEAR_RAYS]; // unit, (b1, b2, n) frame
uniform float uNearLength;
uniform float uNearTan;

// Returns false when the spheres to test exceed the loop budget uBudget (then `open` is partial).
bool ParticleAONearField(vec3 p, vec3 n, vec3 b1, vec3 b2, out float open[PARTICLEAO_NEAR_RAYS])
{
  for (int k = 0; k < PARTICLEAO_NEAR_RAYS; ++k)
  {
    open[k] = 1.0;
  }
  float reach = uNearLength + uMaxRadius;
  // The box of the half ball of radius `reach` above the tangent plane (an axis along n is cut
  // at the rim, reach sqrt(1 - n_a^2)), grown by r_max against n: a centre up to r_max below
  // the plane lies within r_max of a point of the half ball.
  vec3 rim = reach * sqrt(max(vec3(0.0), 1.0 - n * n));
  vec3 up = vec3(greaterThan(n, vec3(0.0)));
  vec3 lo = p - mix(vec3(reach), rim, up) - uMaxRadius * max(n, vec3(0.0));
  vec3 hi = p + mix(rim, vec3(reach), up) + uMaxRadius * max(-n, vec3(0.0));
  lo = floor(lo * uInvCellSize);
  hi = floor(hi * uInvCellSize);
  ivec3 last = uCellDims - 1;
  if (any(lessThan(hi, vec3(0.0))) || any(greaterThan(lo, vec3(last))))
  {
    return true;
  }
  uint work = 0u;
  ivec3 c0 = clamp(ivec3(lo), ivec3(0), last);
  ivec3 c1 = clamp(ivec3(hi), ivec3(0), last);
  float cell = 1.0 / uInvCellSize;
  float reach2 = reach * reach;
  for (int z = c0.z; z <= c1.z; ++z)
  {
    float dz = max(max(float(z) * cell - p.z, p.z - float(z + 1) * cell), 0.0);
    for (int y = c0.y; y <= c1.y; ++y)
    {
      // The row's cells that the ball of radius `reach` reaches: x within sqrt(reach^2 - d^2)
      // of p, d the distance from p to the row in (y, z).
      float dy = max(max(float(y) * cell - p.y, p.y - float(y + 1) * cell), 0.0);
      float d2 = dy * dy + dz * dz;
      if (d2 > reach2)
      {
        continue;
      }
      float extent = sqrt(reach2 - d2);
      int x0 = max(c0.x, int(floor((p.x - extent) * uInvCellSize)));
      int x1 = min(c1.x, int(floor((p.x + extent) * uInvCellSize)));
      if (x0 > x1)
      {
        continue;
      }
      uint row = uint(uCellDims.x) * (uint(y) + uint(uCellDims.y) * uint(z));
      uint first = cellStarts[row + uint(x0)];
      uint end = cellStarts[row + uint(x1) + 1u];
      work += 1u + (end - first);
      if (uBudget > 0u && work > uBudget)
      {
        return false;
      }
      for (uint i = first; i < end; ++i)
      {
        vec4 sphere = sortedParticles[i];
        vec3 oc = p - sphere.xyz;
        float oc2 = dot(oc, oc);
        float r2 = sphere.w * sphere.w;
        float far = uNearLength + sphere.w;
        // Out of reach, or below the tangent plane (the pixel's own sphere too: p lies on it, a
        // little outside, so oc is r along n).
        if (oc2 > far * far || dot(oc, n) > sphere.w)
        {
          continue;
        }
        vec3 local = vec3(dot(oc, b1), dot(oc, b2), dot(oc, n));
        if (oc2 <= r2)
        {
          // p inside another sphere (where two spheres meet, within the depth's rounding): a ray
          // into it (towards its centre) is closed at once.
          for (int k = 0; k < PARTICLEAO_NEAR_RAYS; ++k)
          {
            open[k] = dot(local, uNearDirs[k]) < 0.0 ? 0.0 : open[k];
          }
          continue;
        }
        float invWidth = uNearTan > 0.0 ? 1.0 / (2.0 * sqrt(oc2) * uNearTan) : 1e30;
        for (int k = 0; k < PARTICLEAO_NEAR_RAYS; ++k)
        {
          float bq = dot(local, uNearDirs[k]); // -(distance along the ray to the centre's foot)
          float perp2 = max(oc2 - bq * bq, 0.0);
          float reachK = sphere.w + 0.5 / invWidth;
          if (bq < 0.0 && perp2 < reachK * reachK)
          {
            float perp = sqrt(perp2);
            float cover = clamp(0.5 + (sphere.w - perp) * invWidth, 0.0, 1.0);
            float entry = -bq - sqrt(max(r2 - perp2, 0.0));
            open[k] = entry <= uNearLength ? min(open[k], 1.0 - cover) : open[k];
          }
        }
      }
    }
  }
  return true;
}
