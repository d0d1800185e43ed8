// The near field of cone tracing, from the spheres themselves: PARTICLEAO_NEAR_RAYS (<= 32) fixed
// thick rays (cosine-weighted, in the (b1, b2, n) frame of the surface) against the spheres of the
// hash grid (glsl/ParticleAOSceneGPUHashGrid.glsl) within a length of the point (uNearLength, or
// the whole AO radius where the caller extends it). A thick ray is a thin cone, cut into 4
// quarters; a sphere covers the quarters that its disc covers, and the ray's openness is the
// share of its quarters that no sphere covers (the spheres' union). The quarters one sphere
// covers depend only on the sphere's direction w from the point (in the surface frame) and on s,
// the sine of its angular radius: they are read from a table (Private/ParticleAONearFieldCover.h:
// an octahedral map of w by PARTICLEAO_NEAR_DIRECTION_BINS^2 cells x PARTICLEAO_NEAR_SIZE_BINS
// steps of s, each cell's quarters as 4 bit planes of the 32 rays), and the union over spheres is
// the OR of their cells: one fetch per sphere, whatever the number of rays.
// One pass over the spheres with centres within the length + r of p, in the box of the half
// ball above the tangent plane, each row of cells cut to the ball and to the centres that may
// reach above the plane; spheres out of reach, below the plane, or the pixel's own are skipped.
// The spheres' count is held to a loop budget (the ray caster's, uBudget, or less): beyond it the
// near field gives up and the caller traces cones from the surface instead.
// Scene units: world units from the hash grid's origin.

uniform highp usampler3D uNearCover;
uniform float uNearLength;

// The table's cell of the unit direction w (NearCoverDirectionBin, NearCoverSizeBin).
ivec3 ParticleAONearCoverCell(vec3 w, float s)
{
  vec2 q = w.xy / (abs(w.x) + abs(w.y) + abs(w.z));
  if (w.z < 0.0)
  {
    q = (1.0 - abs(q.yx)) * vec2(q.x >= 0.0 ? 1.0 : -1.0, q.y >= 0.0 ? 1.0 : -1.0);
  }
  ivec2 uv = clamp(ivec2((q * 0.5 + 0.5) * float(PARTICLEAO_NEAR_DIRECTION_BINS)), ivec2(0),
    ivec2(PARTICLEAO_NEAR_DIRECTION_BINS - 1));
  return ivec3(uv, int(min(s, 1.0) * float(PARTICLEAO_NEAR_SIZE_BINS - 1) + 0.5));
}

// The 4 bit planes of the rays' covered quarters, of the spheres within nearLength of p.
// Returns false when the spheres to test exceed `budget` loop steps (0: none; then `closed` is
// partial).
bool ParticleAONearField(vec3 p, vec3 n, vec3 b1, vec3 b2, float nearLength, uint budget,
  out uvec4 closed)
{
  closed = uvec4(0u);
  float reach = nearLength + uMaxRadius;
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
      float xlo = p.x - extent, xhi = p.x + extent;
      // And the row's centres that may reach above the tangent plane: n . (c - p) >= -r_max,
      // with the row's (y, z) at its most favourable corner (g: how far below the plane x may
      // take it).
      float g = uMaxRadius + n.y * ((n.y > 0.0 ? float(y + 1) : float(y)) * cell - p.y) +
        n.z * ((n.z > 0.0 ? float(z + 1) : float(z)) * cell - p.z);
      if (abs(n.x) > 1e-3)
      {
        float bound = p.x - g / n.x;
        xlo = n.x > 0.0 ? max(xlo, bound) : xlo;
        xhi = n.x < 0.0 ? min(xhi, bound) : xhi;
      }
      else if (g < 0.0)
      {
        continue;
      }
      int x0 = max(c0.x, int(floor(xlo * uInvCellSize)));
      int x1 = min(c1.x, int(floor(xhi * uInvCellSize)));
      if (x0 > x1)
      {
        continue;
      }
      uint row = uint(uCellDims.x) * (uint(y) + uint(uCellDims.y) * uint(z));
      uint first = cellStarts[row + uint(x0)];
      uint end = cellStarts[row + uint(x1) + 1u];
      work += 1u + (end - first);
      if (budget > 0u && work > budget)
      {
        return false;
      }
      for (uint i = first; i < end; ++i)
      {
        vec4 sphere = sortedParticles[i];
        vec3 oc = p - sphere.xyz;
        float oc2 = dot(oc, oc);
        float r2 = sphere.w * sphere.w;
        float far = nearLength + sphere.w;
        // Out of reach, or below the tangent plane (the pixel's own sphere too: p lies on it, a
        // little outside, so oc is r along n).
        if (oc2 > far * far || dot(oc, n) > sphere.w)
        {
          continue;
        }
        // The sphere's direction from p in the surface frame, and the sine s of the angular
        // radius of its part that a ray enters within nearLength: its whole silhouette (r / d)
        // when the tangent rays' length sqrt(d^2 - r^2) is within, else the circle where the
        // sphere meets the ball of radius nearLength around p (cos = (d^2 + L^2 - r^2) / 2dL),
        // so that the cones beyond see the rest. s >= 1 (p inside another sphere, where two
        // meet, within the depth's rounding) closes the half space towards it.
        float inv = inversesqrt(max(oc2, 1e-30));
        vec3 w = -vec3(dot(oc, b1), dot(oc, b2), dot(oc, n)) * inv;
        float s = sphere.w * inv;
        if (oc2 - r2 > nearLength * nearLength)
        {
          float c = (oc2 + nearLength * nearLength - r2) * inv / (2.0 * nearLength);
          s = sqrt(max(0.0, 1.0 - c * c));
        }
        closed |= texelFetch(uNearCover, ParticleAONearCoverCell(w, s), 0);
      }
    }
  }
  return true;
}
