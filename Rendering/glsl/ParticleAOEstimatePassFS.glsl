// The deferred AO pass: one invocation per pixel of the particles' G-buffer, so hidden
// particles cost nothing. Background pixels write (0, 0): no estimate.
// PARTICLEAO_PASS (a #define) says which pixels estimate:
//  0: every pixel of the viewport (into the AO texture);
//  1: sparse: one fragment per 2 x 2 block of the viewport (into the half-size sparse texture),
//     estimating at the block's first covered pixel in the order of ParticleAOBlockPixel;
//     writes (A, 1, which pixel, the pixel's point id + 1), or 0 where the block has no particle;
//  2: fill (every pixel, into the AO texture): a pixel that the sparse pass estimated takes its A;
//     another takes the bilinear mean of the sparse estimates around it that lie on its own
//     sphere (the same point id), unless its sphere is under 8 pixels wide on screen (A
//     changes too fast across a pixel there) or a neighbour pixel lies on another surface (where
//     spheres meet A falls within a pixel or two; at a silhouette the samples may all lie on other
//     spheres). Those pixels, and those with no sample on their surface, go to a list instead;
//  3: the list's pixels estimated, one fragment each (fragment i of a uListWidth-wide viewport
//     takes entry uListOffset + i), written to the AO texture with imageStore. Packed so, those
//     few pixels keep the GPU's lanes busy: estimated in place in pass 2, each would hold up the
//     whole block of pixels shaded with it.
// A is smooth within one surface (it changes over the scale of a sphere), so the pixels that take
// it from their neighbours are close to their own estimate.
// With the surface cache (glsl/ParticleAOSurfaceCacheMap.glsl, included before this file):
//  4: request: every covered pixel marks the four fine texels around its normal on its sphere
//     (the G-buffer's normal.w is its point id + 1) that are still unknown, and lists them, as
//     long as the list's fine part (uFineCapacity: an interactive render's budget) has room; a
//     pixel that cannot be sure of its four (one left unknown, or claimed by another pixel at
//     that moment) also lists the unknown ones of its four coarse texels, without a limit. A
//     pixel of a sphere under uLeastPixels pixels in radius on screen goes to a list of pixels
//     instead (as pass 2's), estimated by pass 3 after pass 6;
//  5: the listed texels estimated, one fragment each (packed as in pass 3), into the cache;
//  6: lookup (every pixel, into the AO texture): the bilinear mean of the pixel's four fine
//     texels when all hold A, else of its four coarse ones when they do (they do unless the
//     pixel is in pass 4's list of pixels);
//  7: tiles (before pass 4, when the cache is a pool of tiles, Private/ParticleAOSurfaceCache.h):
//     a pixel of a sphere that has no tile yet, and is not under uLeastPixels pixels in radius,
//     gives it the pool's next one (one pixel per sphere wins). Which sphere gets which tile
//     depends on the order, which A does not.
#ifndef PARTICLEAO_PASS
#define PARTICLEAO_PASS 0
#endif

// The surface point and normal of a pixel in view coordinates; false where no particle is.
bool ParticleAOSurfaceVC(ivec2 pixel, out vec3 p, out vec3 n)
{
  float depth = texelFetch(uGDepth, pixel, 0).r;
  if (depth >= 1.0)
  {
    return false;
  }
  // The surface point from the pixel centre and its depth (float32: ample for the tight clipping
  // range VTK sets), through the inverse projection.
  vec4 ndc = vec4((vec2(pixel) + 0.5) * uInvSize * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  vec4 positionVC = uDCToVC * ndc;
  p = positionVC.xyz / positionVC.w;
  n = texelFetch(uGNormal, pixel, 0).xyz;
  return true;
}

// The same in scene coordinates.
bool ParticleAOSurface(ivec2 pixel, out vec3 p, out vec3 n)
{
  vec3 pVC, nVC;
  if (!ParticleAOSurfaceVC(pixel, pVC, nVC))
  {
    return false;
  }
  p = (uVCToScene * vec4(pVC, 1.0)).xyz;
  n = normalize(uNormalToScene * nVC);
  return true;
}

#if PARTICLEAO_PASS == 2 || PARTICLEAO_PASS == 3 || PARTICLEAO_PASS == 4
// The fill's or the request's list: the pixels that estimate in pass 3, (x | y << 16).
layout(std430, binding = 3) buffer ParticleAOEstimateList { uint listCount; uint listPixels[]; };
#endif

#if PARTICLEAO_PASS == 1 || PARTICLEAO_PASS == 2
// Pixel k (0...3) of the 2 x 2 block `block`: (0, 0), (1, 1), (1, 0), (0, 1), the diagonal first
// so that the sparse samples of a surface spread evenly.
ivec2 ParticleAOBlockPixel(ivec2 block, int k)
{
  ivec2 offsets[4] = ivec2[4](ivec2(0, 0), ivec2(1, 1), ivec2(1, 0), ivec2(0, 1));
  return 2 * block + offsets[k];
}
#endif

#if PARTICLEAO_PASS == 2 || PARTICLEAO_PASS == 4 || PARTICLEAO_PASS == 7
uniform float uLeastPixels2; // (the least sphere radius on screen, in pixels: see the passes)^2

// Whether a sphere of radius `radius` (view units) spans fewer than uLeastPixels pixels at the
// depth of the pixel's surface point p (view coordinates).
bool ParticleAOUnderLeastPixels(ivec2 pixel, vec3 p, float radius)
{
  vec4 side = uDCToVC * vec4((vec2(pixel) + vec2(1.5, 0.5)) * uInvSize * 2.0 - 1.0,
                             texelFetch(uGDepth, pixel, 0).r * 2.0 - 1.0, 1.0);
  vec3 footprint = side.xyz / side.w - p;
  return dot(footprint, footprint) * uLeastPixels2 > radius * radius;
}
#endif

#if PARTICLEAO_PASS == 4
uniform uint uFineCapacity; // the list's fine part
uniform bool uFineLimited;  // whether the pixels may ask for more fine texels than it holds
#endif

#if PARTICLEAO_PASS == 3 || PARTICLEAO_PASS == 5
uniform uint uListOffset;
uniform uint uListWidth;
#if PARTICLEAO_PASS == 5
uniform uint uListEnd; // the range of the cache's list this draw estimates ends here
#endif
// Entry uListOffset + i of a packed list, for fragment i of a uListWidth-wide viewport.
uint ParticleAOPackedEntry()
{
  return uListOffset + uint(gl_FragCoord.y) * uListWidth + uint(gl_FragCoord.x);
}
#endif

#if PARTICLEAO_PASS == 4 || PARTICLEAO_PASS == 6 || PARTICLEAO_PASS == 7
// The pixel's point id (the G-buffer's normal.w - 1) and its normal in scene coordinates; false
// where no particle is.
bool ParticleAOCachePixel(ivec2 pixel, out uint id, out vec3 n)
{
  if (texelFetch(uGDepth, pixel, 0).r >= 1.0)
  {
    return false;
  }
  vec4 normal = texelFetch(uGNormal, pixel, 0);
  id = uint(max(normal.w - 1.0, 0.0) + 0.5);
  n = normalize(uNormalToScene * normal.xyz);
  return normal.w >= 1.0;
}
#endif

#if PARTICLEAO_PASS == 4 || PARTICLEAO_PASS == 7
// Whether pixel `pixel` of sphere `id` estimates for itself: its sphere is under uLeastPixels
// pixels in radius on screen, where its four texels would be four estimates of its own. The
// sphere's radius in view units: scene units per view unit are the length of a column of
// uVCToScene (a rigid view; the actor's scale taken as uniform).
bool ParticleAOCacheSkips(ivec2 pixel, uint id)
{
  vec3 pVC, nVC;
  ParticleAOSurfaceVC(pixel, pVC, nVC);
  return ParticleAOUnderLeastPixels(pixel, pVC, cacheSpheres[id].w / length(uVCToScene[0].xyz));
}
#endif

#if PARTICLEAO_PASS == 3
layout(rgba32f, binding = 0) writeonly uniform image2D uAOImage;
#endif

#if PARTICLEAO_PASS == 2
uniform sampler2D uSparse;     // the sparse pass's output, half the viewport's size (rounded up)
uniform float uRadius2;        // (the largest radius in view units)^2

// A from the sparse estimates on the pixel's own sphere (`sphere`: its point id + 1) around it;
// false when it must estimate. The G-buffer's ids tell the surfaces apart: no surface point is
// rebuilt here, and a sample's own is never fetched.
bool ParticleAOFromSparse(ivec2 pixel, vec3 p, float sphere, out float A)
{
  ivec2 block = pixel / 2;
  vec4 own = texelFetch(uSparse, block, 0);
  if (own.g > 0.0 && ParticleAOBlockPixel(block, int(own.b)) == pixel)
  {
    A = own.r;
    return true;
  }
  A = 1.0;
  // Spheres whose largest radius spans fewer than uLeastPixels pixels at this depth change A too
  // fast across a pixel to take it from neighbours: estimate.
  if (ParticleAOUnderLeastPixels(pixel, p, sqrt(uRadius2)))
  {
    return false;
  }
  // Where another sphere meets this one (a neighbour pixel on it) A changes steeply within a
  // pixel or two, and at a silhouette the pixel's samples may all lie on other spheres: estimate
  // there. A neighbour on the background (id 0) changes nothing.
  ivec2 size = textureSize(uGNormal, 0);
  for (int k = 0; k < 4; ++k)
  {
    ivec2 q = clamp(pixel + ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1))[k],
      ivec2(0), size - 1);
    float other = texelFetch(uGNormal, q, 0).w;
    if (other > 0.0 && other != sphere)
    {
      return false;
    }
  }
  // The 2 x 2 sparse blocks whose centres surround the pixel, those estimated on its sphere,
  // weighted bilinearly by the distance of the pixel to the estimated pixels themselves.
  ivec2 last = textureSize(uSparse, 0) - 1;
  ivec2 b0 = (pixel - 1) / 2;
  float weights = 0.0, sum = 0.0;
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 2; ++i)
    {
      ivec2 b = clamp(b0 + ivec2(i, j), ivec2(0), last);
      vec4 s = texelFetch(uSparse, b, 0);
      if (s.g <= 0.0 || s.a != sphere)
      {
        continue;
      }
      vec2 d = abs(vec2(ParticleAOBlockPixel(b, int(s.b)) - pixel));
      float w = max(0.0, 2.0 - d.x) * max(0.0, 2.0 - d.y);
      weights += w;
      sum += w * s.r;
    }
  }
  A = weights > 0.0 ? sum / weights : 1.0;
  return weights > 0.0;
}
#endif

void main()
{
  if (texCoord.x < -1.0)
  {
    discard; // never: keeps VTK's quad attribute alive (its VAO binds it)
  }
  vec3 p, n;
#if PARTICLEAO_PASS == 4
  uint id;
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (ParticleAOCachePixel(pixel, id, n))
  {
    // A sphere small on screen: the pixel estimates for itself (pass 3), cheaper than its four
    // texels. Every other sphere has a tile (pass 7).
    if (ParticleAOCacheSkips(pixel, id))
    {
      listPixels[atomicAdd(listCount, 1u)] = uint(pixel.x) | (uint(pixel.y) << 16);
      discard;
    }
    uint tile = cacheSlots[id];
    uint t[4];
    vec4 w;
    ParticleAOCacheTexels(tile, n, false, t, w);
    // With a limit, a texel is claimed first and, once the list has a place for it, requested;
    // else put back (unknown). Without, the list holds every texel a frame can ask for.
    uint claim = uFineLimited ? PARTICLEAO_CACHE_CLAIMED : PARTICLEAO_CACHE_REQUESTED;
    bool sure = true; // the four will hold A after pass 5
    for (int k = 0; k < 4; ++k)
    {
      uint state = cacheTexels[t[k]];
      if (state == PARTICLEAO_CACHE_UNKNOWN)
      {
        state = atomicCompSwap(cacheTexels[t[k]], PARTICLEAO_CACHE_UNKNOWN, claim);
        if (state == PARTICLEAO_CACHE_UNKNOWN)
        {
          uint slot = atomicAdd(cacheFine, 1u);
          state = slot < uFineCapacity ? PARTICLEAO_CACHE_REQUESTED : PARTICLEAO_CACHE_UNKNOWN;
          if (slot < uFineCapacity)
          {
            cacheList[slot] = t[k];
          }
          if (uFineLimited)
          {
            atomicExchange(cacheTexels[t[k]], state);
          }
        }
      }
      sure = sure && state != PARTICLEAO_CACHE_UNKNOWN && state != PARTICLEAO_CACHE_CLAIMED;
    }
    if (!sure)
    {
      ParticleAOCacheTexels(tile, n, true, t, w);
      for (int k = 0; k < 4; ++k)
      {
        if (cacheTexels[t[k]] == PARTICLEAO_CACHE_UNKNOWN &&
          atomicCompSwap(cacheTexels[t[k]], PARTICLEAO_CACHE_UNKNOWN,
            PARTICLEAO_CACHE_REQUESTED) == PARTICLEAO_CACHE_UNKNOWN)
        {
          cacheList[uFineCapacity + atomicAdd(cacheCoarse, 1u)] = t[k];
        }
      }
    }
  }
  discard; // nothing drawn
#elif PARTICLEAO_PASS == 7
  uint id;
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (ParticleAOCachePixel(pixel, id, n) && cacheSlots[id] == PARTICLEAO_CACHE_NO_TILE &&
    !ParticleAOCacheSkips(pixel, id) &&
    atomicCompSwap(cacheSlots[id], PARTICLEAO_CACHE_NO_TILE, PARTICLEAO_CACHE_TILE_PENDING) ==
      PARTICLEAO_CACHE_NO_TILE)
  {
    // Each sphere wins once, so the count stays within the spheres; the pool's size is checked
    // on the CPU (SurfaceCache::HoldTiles) before any texel of a tile past it is touched.
    uint tile = atomicAdd(cacheTiles, 1u);
    cacheSlots[uCacheSpheres + tile] = id;
    atomicExchange(cacheSlots[id], tile);
  }
  discard; // nothing drawn
#elif PARTICLEAO_PASS == 5
  uint entry = ParticleAOPackedEntry();
  if (entry >= uListEnd)
  {
    return;
  }
  uint texel = cacheList[entry];
  uint id;
  ParticleAOCacheTexelPoint(texel, id, n);
  vec4 sphere = cacheSpheres[id];
  float A = ParticleAOEstimate(sphere.xyz + sphere.w * n, n, ivec2(0)).r;
  cacheTexels[texel] = floatBitsToUint(max(A, 0.0));
#elif PARTICLEAO_PASS == 6
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  uint id;
  if (!ParticleAOCachePixel(pixel, id, n))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  uint tile = cacheSlots[id];
  if (tile == PARTICLEAO_CACHE_NO_TILE)
  {
    discard; // a sphere small on screen, in the request's list of pixels: pass 3 estimates it
  }
  uint t[4];
  vec4 w;
  ParticleAOCacheTexels(tile, n, false, t, w);
  uint texels[4];
  bool fine = true;
  for (int k = 0; k < 4; ++k)
  {
    texels[k] = cacheTexels[t[k]];
    fine = fine && ParticleAOCacheHoldsA(texels[k]);
  }
  if (!fine)
  {
    ParticleAOCacheTexels(tile, n, true, t, w);
    bool coarse = true;
    for (int k = 0; k < 4; ++k)
    {
      texels[k] = cacheTexels[t[k]];
      coarse = coarse && ParticleAOCacheHoldsA(texels[k]);
    }
    if (!coarse)
    {
      discard; // a pixel of the request's list: pass 3 estimates it
    }
  }
  float A = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    A += w[k] * uintBitsToFloat(texels[k]);
  }
  gl_FragData[0] = vec4(A, 1.0, 0.0, 0.0);
#elif PARTICLEAO_PASS == 3
  uint entry = ParticleAOPackedEntry();
  if (entry >= listCount)
  {
    return;
  }
  ivec2 pixel = ivec2(int(listPixels[entry] & 0xffffu), int(listPixels[entry] >> 16));
  ParticleAOSurface(pixel, p, n);
  imageStore(uAOImage, pixel, ParticleAOEstimate(p, n, pixel));
#elif PARTICLEAO_PASS == 1
  ivec2 block = ivec2(gl_FragCoord.xy);
  for (int k = 0; k < 4; ++k)
  {
    ivec2 pixel = ParticleAOBlockPixel(block, k);
    if (all(lessThan(vec2(pixel), 1.0 / uInvSize)) && ParticleAOSurface(pixel, p, n))
    {
      gl_FragData[0] = vec4(ParticleAOEstimate(p, n, pixel).r, 1.0, float(k),
        texelFetch(uGNormal, pixel, 0).w);
      return;
    }
  }
  gl_FragData[0] = vec4(0.0);
#else
  ivec2 pixel = ivec2(gl_FragCoord.xy);
#if PARTICLEAO_PASS == 2
  // Compared in view coordinates: no pixel estimates here.
  if (!ParticleAOSurfaceVC(pixel, p, n))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  float A;
  if (ParticleAOFromSparse(pixel, p, texelFetch(uGNormal, pixel, 0).w, A))
  {
    gl_FragData[0] = vec4(A, 1.0, 0.0, 0.0);
    return;
  }
  listPixels[atomicAdd(listCount, 1u)] = uint(pixel.x) | (uint(pixel.y) << 16);
  discard; // pass 3 writes it
#else
  if (!ParticleAOSurface(pixel, p, n))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  gl_FragData[0] = ParticleAOEstimate(p, n, pixel);
#endif
#endif
}
