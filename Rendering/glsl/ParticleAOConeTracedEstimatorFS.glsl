// Voxel cone tracing on the density pyramid (one mipmapped R32F 3D texture; level L is pyramid
// level L, see Filters/ParticleAOSceneGPU.h). Scene units are voxels of level 0.
// Each cone marches front to back from one voxel above the surface: the sample's footprint is
// the cone's diameter d = max(1, 2 t tan(aperture / 2)) (beyond a near field, lifted along the
// normal to clear the tangent plane by d / 4); it is read at level log2(d) - bias (trilinear
// within a level, linear between levels, by the sampler), so the steps grow with the cone; the
// density rho (the covered fraction of a voxel of that level, edge 2^L) becomes the opacity of
// the step length s as 1 - (1 - rho)^(s / 2^L); the march stops at R or at opacity 0.99.
// A = sum_i w_i (1 - opacity_i), with cosine weights w_i that sum to 1.
// With PARTICLEAO_DIRECTIONAL the texture is the directional opacity pyramid instead (GL_RGB16F:
// each voxel's opacity when crossed along x, y and z; ParticleAOSceneGPU.h), and rho is the
// crossing along the cone's direction, the axes' opacities weighted by its squared components.
// With a near field (PARTICLEAO_NEAR_RAYS > 0, glsl/ParticleAOConeTracedEstimatorNearField.glsl: the rays' cover within
// uNearLength of the surface, against the spheres, as 4 bit planes), cone i starts at uFarStart (that
// length, in voxels) from the surface point itself, and w_i is the summed openness of its rays
// over the number of rays: A = mean over rays of (open near) x (the far transmittance of its cone).
// Where the near field is all open (the point faces empty space) but every cone meets something
// (the point is enclosed), the near field is run again up to the AO radius and gives A alone:
// an enclosing layer far away is what the pyramid's mean dilutes most.
// Beyond a near field the steps' opacities are partly correlated (FAR_CORRELATION): a body that
// covers part of a cone's cross-section covers much the same part at its next step.

uniform sampler3D uPyramid; // the density pyramid, or the directional one
uniform vec3 uInvPaddedDims; // 1 / texture level-0 dimensions
uniform int uCones;
uniform vec3 uConeDirs[32];  // in the (b1, b2, n) frame of the surface
uniform float uConeWeights[32];
uniform float uTanHalfAperture;
uniform float uMaxLod;       // the coarsest level built (only reachable levels are)
uniform float uStartOffset;  // voxels along the normal before the first sample
uniform float uStepFactor;   // step length / cone diameter
uniform float uLodBias;      // levels finer than the footprint's
uniform float uVoxelSize;    // h in world units
uniform vec3 uVoxelToGrid;   // the voxel grid's corner in the hash grid's frame (world units)
uniform int uConeRays[32];   // bit mask of the near-field rays (glsl/ParticleAOConeTracedEstimatorNearField.glsl) of cone i
uniform float uFarStart;     // voxels along the cone before its first sample, with a near field

// The cones from the surface point p (in voxels) along n, beyond a near field whose rays'
// covered quarters are `closed` where nearDone, else from the surface. Returns A; leastOpacity
// is the smallest opacity of the cones traced.
float ParticleAOCones(vec3 p, vec3 n, vec3 b1, vec3 b2, bool nearDone, uvec4 closed,
  out float leastOpacity)
{
  // Beyond the loop budget (a pile of coincident spheres), cones from the surface instead.
  vec3 origin = nearDone ? p : p + n * uStartOffset;
  // Beyond a near field the cones read one level finer (measured on the accuracy suite, R = 6
  // radii on the drum: worst RMSE 0.083 -> 0.056; proteins within 0.006; 0.5, 0.75 and 1.5
  // levels, and opacity scaled by 0.8-0.9, trade the drum against the proteins).
  float lodBias = uLodBias + (nearDone ? 1.0 : 0.0);
  float A = 0.0;
  leastOpacity = 1.0;
  for (int i = 0; i < uCones; ++i)
  {
    float weight = uConeWeights[i];
    float t = 0.0;
#if PARTICLEAO_NEAR_RAYS > 0
    if (nearDone)
    {
      // The cone's near rays: their openness summed (each plane of `closed` one quarter of
      // every ray), each ray weighing 1 / PARTICLEAO_NEAR_RAYS.
      uint rays = uint(uConeRays[i]);
      int quarters = bitCount(closed.x & rays) + bitCount(closed.y & rays) +
        bitCount(closed.z & rays) + bitCount(closed.w & rays);
      weight = (float(bitCount(rays)) - 0.25 * float(quarters)) / float(PARTICLEAO_NEAR_RAYS);
      t = uFarStart;
    }
#endif
    if (weight <= 0.0)
    {
      continue;
    }
    vec3 dir = normalize(b1 * uConeDirs[i].x + b2 * uConeDirs[i].y + n * uConeDirs[i].z);
    float opacity = 0.0;
    while (t < uAORadius && opacity < 0.99)
    {
      float d = max(1.0, 2.0 * t * uTanHalfAperture);
      float step = min(d * uStepFactor, uAORadius - t);
      float lod = clamp(log2(d) - lodBias, 0.0, uMaxLod);
      // Beyond a near field the sample's footprint (a ball of diameter d) is lifted along n
      // until it is FOOTPRINT_CLEARANCE d / 2 above the tangent plane: a cone near the horizon
      // would otherwise read the density of the surface's own layer below it, which the near
      // field has already seen. The trilinear read reaches a voxel of the level read (d / 2,
      // one level finer) around the sample, so a ball just clear of the plane (1) still reads
      // the voxels that hold the surface's own spheres. Measured: a plane of touching spheres'
      // top points |A - 1| 0.048 (no lift) -> 0.020 (1); the accuracy suite's worst RMSE at
      // the larger radius, il2 / adk / drum, mean density, for 1, 1.25, 1.5, 1.75, 2: 0.038 /
      // 0.035 / 0.049, 0.035 / 0.032 / 0.049, 0.033 / 0.029 / 0.050, 0.033 / 0.028 / 0.052,
      // 0.037 / 0.029 / 0.056; directional opacity: drum 0.039, 0.035, 0.031, 0.030, 0.034.
      // Cones from the surface are not lifted: their first footprints are all the near field
      // they have (lifted, rho.pdb's RMSE without a near field 0.082 -> 0.100).
      const float FOOTPRINT_CLEARANCE = 1.5;
      float tc = t + 0.5 * step;
      float lift = nearDone ? max(0.0, FOOTPRINT_CLEARANCE * 0.5 * d - tc * uConeDirs[i].z) : 0.0;
      vec3 q = origin + dir * tc + n * lift;
#if PARTICLEAO_DIRECTIONAL
      float rho = clamp(dot(dir * dir, textureLod(uPyramid, q * uInvPaddedDims, lod).rgb), 0.0, 1.0);
#else
      float rho = clamp(textureLod(uPyramid, q * uInvPaddedDims, lod).r, 0.0, 1.0);
#endif
      float alpha = 1.0 - pow(1.0 - rho, step / exp2(lod));
      // FAR_CORRELATION: the share of a step's opacity that coincides with what the steps
      // before it already cover (0: independent steps, the product of transmittances; 1: the
      // largest). Measured beyond a near field on the accuracy suite's larger radius (worst
      // RMSE il2 / adk / drum; mean error): 0: 0.0297 / 0.0283 / 0.0285, -0.009 / -0.010 /
      // -0.011; 0.15: 0.0289 / 0.0280 / 0.0280; 0.3: 0.0285 / 0.0278 / 0.0282, -0.005 / -0.008
      // / -0.006 (the drum's largest error 0.17 -> 0.20). Checked on BenchmarkConePyramid's
      // scenes, which did not choose it (0 -> 0.3, the pyramid Automatic picks): the RSA
      // packing 0.0728 -> 0.0580, 1tii 0.0291 -> 0.0291, rho 0.0284 -> 0.0282.
      const float FAR_CORRELATION = 0.3;
      float c = nearDone ? FAR_CORRELATION : 0.0;
      opacity = mix(opacity + (1.0 - opacity) * alpha, max(opacity, alpha), c);
      t += step;
    }
    A += weight * (1.0 - min(opacity, 1.0));
    leastOpacity = min(leastOpacity, opacity);
  }
  return A;
}

vec4 ParticleAOEstimate(vec3 p, vec3 n, ivec2 pixel)
{
  vec3 b1, b2;
  ParticleAOBasis(n, b1, b2);
  float leastOpacity;
#if PARTICLEAO_NEAR_RAYS > 0
  // The extension: where no ray's quarter is covered within uNearLength (the point faces empty
  // space) and yet every cone beyond meets something (opacity at least EXTEND_ENCLOSED: the
  // point is enclosed), the cones are least to be trusted: an enclosing layer far away, which
  // the pyramid's mean dilutes. There the near field runs again up to the AO radius, if that
  // takes at most EXTEND_BUDGET loop steps (rows of cells and spheres; beyond them the walk gives
  // up and the cones' A stays), and A is its openness. Both walks are one call in a loop, so
  // that the shader holds one copy of it. Measured: a closed shell one sphere thick of radius 6
  // around a sphere of radius 1 (AO.closed), A inside 0.40 -> 0.000 (its walk takes 257-512
  // steps); shells of radius 5-10 (417-1,667 spheres) 0.000-0.036, 12 (2,400) 0.10 (over the
  // budget); no pixel extends on 1tii, il2, adk, rho or a random gas: a tenth of the proteins'
  // pixels face empty space within the near field, but some cone of each leaves the molecule
  // (RESULTS.md, "A far closed layer").
  const float EXTEND_ENCLOSED = 0.1;
  const uint EXTEND_BUDGET = 2048u;
  vec3 near = p * uVoxelSize + uVoxelToGrid + n * (1e-3 * uMaxRadius);
  float A = 1.0;
  for (int pass = 0; pass < 2; ++pass)
  {
    bool extended = pass == 1;
    uvec4 closed;
    bool done = ParticleAONearField(near, n, b1, b2, extended ? uAORadius * uVoxelSize : uNearLength,
      extended ? (uBudget > 0u ? min(uBudget, EXTEND_BUDGET) : EXTEND_BUDGET) : uBudget, closed);
    if (extended)
    {
      if (done)
      {
        int quarters = bitCount(closed.x) + bitCount(closed.y) + bitCount(closed.z) + bitCount(closed.w);
        A = 1.0 - 0.25 * float(quarters) / float(PARTICLEAO_NEAR_RAYS);
      }
      break;
    }
    A = ParticleAOCones(p, n, b1, b2, done, closed, leastOpacity);
    if (!done || leastOpacity < EXTEND_ENCLOSED || uFarStart >= uAORadius ||
      any(notEqual(closed, uvec4(0u))))
    {
      break;
    }
  }
#else
  float A = ParticleAOCones(p, n, b1, b2, false, uvec4(0u), leastOpacity);
#endif
  return vec4(A, 1.0, 0.0, 0.0);
}
