// The surface cache's map (Private/ParticleAOSurfaceCache.h): A over the whole surface of every
// sphere the mapper draws, kept across frames. A at a surface point depends on the scene alone,
// not on the camera, so a frame estimates only the texels its pixels newly need.
// Each sphere has a tile of two maps: the fine one (edge uTileEdge) and a coarse one (edge
// uCoarseEdge), read by the pixels whose fine texels wait for a later frame (an
// interactive render's budget). Each map is an octahedral map of the sphere's directions,
// edge^2 texels inside a border of one texel whose directions continue across the map's folds,
// so that the four texels around any direction lie in the map. Texel (x, y) of a map holds A at
// the sphere's point of direction ParticleAOCacheDirection(x, y, edge), or a state: unknown,
// claimed (a pixel is listing it), requested (in this frame's list). A >= 0 is stored as its
// float bits, which are never one of the states. A texel whose point lies inside another sphere
// (never seen) holds the estimator's A there all the same: near a crease, where A falls steeply,
// it is what the interpolation needs (leaving such texels out and renormalising the weights was
// measured worse: RESULTS.md, "The surface cache").

// The tiles: cacheTexels[tile * ParticleAOTileTexels() ...] is the tile `tile`'s.
layout(std430, binding = 4) buffer ParticleAOSurfaceCacheTexels { uint cacheTexels[]; };
// Which tile each sphere has: cacheSlots[id] for the sphere of point id `id` (or
// PARTICLEAO_CACHE_NO_TILE), then cacheSlots[uCacheSpheres + tile], the sphere a tile belongs to.
// A cache that holds a tile for every sphere has tile = id; one that cannot (a pool of tiles,
// Private/ParticleAOSurfaceCache.h) gives the spheres tiles as the pixels of a frame first need
// them (pass 7 of glsl/ParticleAOEstimatePassFS.glsl), cacheTiles counting those it gave.
layout(std430, binding = 7) buffer ParticleAOSurfaceCacheSlots
{
  uint cacheTiles;
  uint cacheSlots[];
};
uniform uint uCacheSpheres; // the drawn spheres
// The drawn spheres in the estimator's scene coordinates (centre, radius), by point id.
layout(std430, binding = 5) readonly buffer ParticleAOSurfaceCacheSpheres { vec4 cacheSpheres[]; };
// The texels to estimate this frame: the fine ones the pixels asked for (cacheFine may exceed
// the list's fine part, uFineCapacity entries: the rest wait), then the coarse ones.
layout(std430, binding = 6) buffer ParticleAOSurfaceCacheList
{
  uint cacheFine;
  uint cacheCoarse;
  uint cacheList[];
};

uniform int uTileEdge;   // the fine map's edge
uniform int uCoarseEdge; // the coarse map's (Private/ParticleAOSurfaceCache.h, CoarseEdge)

const uint PARTICLEAO_CACHE_UNKNOWN = 0xffffffffu;
const uint PARTICLEAO_CACHE_REQUESTED = 0xfffffffeu;
const uint PARTICLEAO_CACHE_CLAIMED = 0xfffffffdu;
const uint PARTICLEAO_CACHE_NO_TILE = 0xffffffffu; // a sphere's slot: no tile (yet)
const uint PARTICLEAO_CACHE_TILE_PENDING = 0xfffffffeu; // a pixel is giving it one

bool ParticleAOCacheHoldsA(uint texel)
{
  return texel < PARTICLEAO_CACHE_CLAIMED;
}

vec2 ParticleAOSignNotZero(vec2 v)
{
  return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

// The octahedral map: unit d -> [-1, 1]^2.
vec2 ParticleAOOctahedral(vec3 d)
{
  vec2 q = d.xy / (abs(d.x) + abs(d.y) + abs(d.z));
  return d.z < 0.0 ? (1.0 - abs(q.yx)) * ParticleAOSignNotZero(q) : q;
}

// Its inverse, for q up to a texel outside the square: a point beyond an edge is the one
// mirrored across the fold there (the edge x = 1 folds (1, y) onto (1, -y)).
vec3 ParticleAOOctahedralDirection(vec2 q)
{
  q = q.x > 1.0 ? vec2(2.0 - q.x, -q.y) : (q.x < -1.0 ? vec2(-2.0 - q.x, -q.y) : q);
  q = q.y > 1.0 ? vec2(-q.x, 2.0 - q.y) : (q.y < -1.0 ? vec2(-q.x, -2.0 - q.y) : q);
  vec3 d = vec3(q, 1.0 - abs(q.x) - abs(q.y));
  if (d.z < 0.0)
  {
    d.xy = (1.0 - abs(d.yx)) * ParticleAOSignNotZero(d.xy);
  }
  return normalize(d);
}

int ParticleAOCoarseEdge()
{
  return uCoarseEdge;
}

// A sphere's tile: the fine map's (uTileEdge + 2)^2 texels, then the coarse map's.
uint ParticleAOTileTexels()
{
  uint fine = uint(uTileEdge + 2);
  uint coarse = uint(ParticleAOCoarseEdge() + 2);
  return fine * fine + coarse * coarse;
}

// The direction of texel (x, y) of a map of edge `edge` (0 ... edge + 1; 0 and edge + 1: the
// border).
vec3 ParticleAOCacheDirection(ivec2 texel, int edge)
{
  return ParticleAOOctahedralDirection((vec2(texel) - 0.5) / float(edge) * 2.0 - 1.0);
}

// The sphere and direction of cache texel `texel` (an index into cacheTexels).
void ParticleAOCacheTexelPoint(uint texel, out uint id, out vec3 d)
{
  uint texels = ParticleAOTileTexels();
  uint tile = texel / texels;
  id = cacheSlots[uCacheSpheres + tile];
  uint at = texel - tile * texels;
  uint side = uint(uTileEdge + 2);
  int edge = uTileEdge;
  if (at >= side * side)
  {
    at -= side * side;
    edge = ParticleAOCoarseEdge();
    side = uint(edge + 2);
  }
  d = ParticleAOCacheDirection(ivec2(int(at % side), int(at / side)), edge);
}

// The four texels around direction d of tile `tile` in its fine map, or its coarse one
// (t[0] + (0,0), (1,0), (0,1), (1,1) of the map), and their bilinear weights.
void ParticleAOCacheTexels(uint tile, vec3 d, bool coarse, out uint t[4], out vec4 w)
{
  int edge = coarse ? ParticleAOCoarseEdge() : uTileEdge;
  // Texel x's centre lies at (x - 1/2) / edge of the square's width.
  vec2 c = (ParticleAOOctahedral(d) * 0.5 + 0.5) * float(edge) + 0.5;
  ivec2 c0 = clamp(ivec2(floor(c)), ivec2(0), ivec2(edge));
  vec2 f = clamp(c - vec2(c0), 0.0, 1.0);
  uint side = uint(edge + 2);
  uint fineSide = uint(uTileEdge + 2);
  uint base = tile * ParticleAOTileTexels() + (coarse ? fineSide * fineSide : 0u) +
    uint(c0.y) * side + uint(c0.x);
  t = uint[4](base, base + 1u, base + side, base + side + 1u);
  w = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
}
