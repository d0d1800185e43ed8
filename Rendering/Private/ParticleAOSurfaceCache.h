/**
 * @file ParticleAOSurfaceCache.h
 * @brief vtkParticleAOMapper's surface cache (vtkParticleAOMapper::SurfaceCacheResolution): the
 * cone-traced A over the whole surface of every drawn sphere, estimated once per scene and kept
 * across frames (glsl/ParticleAOSurfaceCacheMap.glsl).
 *
 * A at a surface point depends on the scene and the estimator's settings, not on the camera: a
 * frame estimates only the texels that its pixels need and no earlier frame estimated, and the
 * others read them. Each sphere has a tile of two octahedral maps, each with a border of one
 * texel (4 bytes a texel): the fine map of edge E, and a coarse one of edge max(1, E / 2) that
 * pixels read while their fine texels wait for a later frame (an interactive render's budget,
 * vtkParticleAOMapper::SurfaceCacheInteractiveTexels). The tiles lie in one storage buffer; a
 * second holds the spheres (centre, radius) in the estimator's scene coordinates, by point id,
 * and a third the texels one frame estimates: two counts (fine, coarse) and the list, its fine
 * part first (FineCapacity entries), then its coarse part. Prepare clears the cache when its key
 * (the scene, the settings, the input) changes. Every texel lies on one sphere: a tile takes
 * 4 TileTexels(E) bytes.
 *
 * Where every sphere's tile fits in the memory the cache may take (`maxBytes`), sphere i has
 * tile i. Else the tiles are a pool (Pooled): a fourth buffer holds each sphere's tile, or none
 * yet, and each tile's sphere, and a pass before the request (pass 7 of
 * glsl/ParticleAOEstimatePassFS.glsl) gives a tile to each sphere that a frame's pixels read
 * the cache of and that has none. The pool grows as views need more tiles (HoldTiles), up to
 * `maxBytes`; a view that needs more is drawn without the cache, and the pool starts again
 * empty. So a scene of many spheres keeps A for the spheres its views showed large enough on
 * screen (those smaller estimate for themselves), not for all.
 */
#ifndef ParticleAOSurfaceCache_h
#define ParticleAOSurfaceCache_h

#include "vtkType.h"

#include <cstddef>
#include <string>

class vtkPolyData;

namespace particleao
{

class SurfaceCache
{
public:
  SurfaceCache() = default;
  ~SurfaceCache() = default;
  SurfaceCache(const SurfaceCache&) = delete;
  SurfaceCache& operator=(const SurfaceCache&) = delete;

  /// The tiles a pool holds at first (it grows in the frame that needs more: one copy).
  static constexpr std::size_t FirstPoolTiles = 256;
  /// The coarse map's edge for a fine map of edge `edge`.
  static int CoarseEdge(int edge) { return edge > 1 ? edge / 2 : 1; }
  /// The texels of one sphere's tile: both maps with their borders.
  static std::size_t TileTexels(int edge);
  /// How many tiles of edge `edge` `maxBytes` hold.
  static std::size_t TilesIn(std::size_t maxBytes, int edge);
  /// Whether a cache of `spheres` spheres with tiles of edge `edge` can be made within
  /// `maxBytes` (edge >= 1, ids exact in float, at least one tile).
  static bool Fits(std::size_t spheres, int edge, std::size_t maxBytes);

  /**
   * Make the cache hold `input`'s spheres (radii from the point array `radii`, or `radius` where
   * it has none) in scene coordinates (x - origin) * scale, with tiles of edge `edge` in at most
   * `maxBytes` of tiles (a pool of them where not every sphere's fits), all texels unknown, when
   * `key`, `edge` or `maxBytes` differ from the last call's; else keep what it holds. Returns
   * false (and holds nothing) when they do not Fit.
   */
  bool Prepare(const std::string& key, vtkPolyData* input, const char* radii, double radius,
    const double origin[3], double scale, int edge, std::size_t maxBytes);
  /// Whether the tiles are a pool (given by pass 7) rather than one for every sphere.
  bool Pooled() const { return this->PoolTiles < this->SphereCount; }
  /**
   * After pass 7: whether the pool holds the tiles given so far, grown (its tiles kept) where
   * they exceed it and `maxBytes` allows. Where they exceed that, the pool is emptied (every
   * sphere without a tile, every texel unknown) and the frame must go without the cache:
   * returns false, and Overflowed() is true until the next Bind.
   */
  bool HoldTiles();
  bool Overflowed() const { return this->LastOverflowed; }
  /**
   * Whether an estimate of the cache key `key` (the one Prepare would get), of the model-view
   * matrix `modelView` (camera x actor), should go without the cache: a still render of a new
   * key (a new mapper, new data, a changed setting) takes the sparse estimate, and so do the
   * key's still renders after it as long as the camera and the actor have not moved (a
   * screenshot at another size): filling the cache would cost more than the sparse estimate for
   * images that no frame reuses (one image from a script or the command line, a time step of
   * Play). The first estimate of another view (the camera turned) fills the cache, and the key
   * keeps it from then on. An interactive render always uses the cache (its budget makes the
   * first frame cheaper than the sparse estimate).
   */
  bool SkipFirstView(const std::string& key, const double modelView[16], bool interactive);
  /// The texel list for a viewport of `pixels` pixels (each lists at most 4 fine and 4 coarse
  /// texels), of which at most `fineBudget` fine texels.
  void ReserveList(std::size_t pixels, std::size_t fineBudget);
  /// The fine part's length: the fine texels a frame may estimate.
  unsigned int FineCapacity() const { return this->FineEntries; }
  /// Bind the four buffers to their bindings (4, 5, 6, 7), the list's counts reset to 0.
  void Bind();
  /// The drawn spheres (glsl/ParticleAOSurfaceCacheMap.glsl's uCacheSpheres).
  std::size_t Spheres() const { return this->SphereCount; }
  void Unbind();
  /// The list's counts (a read-back of 8 bytes), after the request pass: the fine texels the
  /// pixels asked for (more than FineCapacity when some must wait), and the coarse ones listed.
  void ListCounts(unsigned int& fine, unsigned int& coarse);
  int Edge() const { return this->TileEdge; }
  /// The texels the last frame estimated (the request pass's list, both parts).
  unsigned int LastEstimated() const { return this->LastTexels; }
  /// Whether fine texels that the last frame's pixels asked for were left for a later frame.
  bool Pending() const { return this->LastPending; }
  void SetLastFrame(unsigned int estimated, bool pending)
  {
    this->LastTexels = estimated;
    this->LastPending = pending;
  }
  std::size_t GPUBytes() const
  {
    return this->TexelBytes + this->SphereBytes + this->ListBytes + this->SlotBytes;
  }
  /// Delete the buffers (a context current), or forget them (`current` false: no context).
  void Release(bool current);

private:
  // Every sphere without a tile, the pool's first `used` tiles' texels unknown.
  void EmptyPool(std::size_t used);

  std::string Key;
  int TileEdge = 0;
  std::size_t MaxBytes = 0;
  std::size_t SphereCount = 0;
  std::size_t PoolTiles = 0; // the tiles the texel buffer holds
  std::size_t MostTiles = 0; // the tiles MaxBytes holds (at most SphereCount)
  bool LastOverflowed = false;
  unsigned int Texels = 0;  // storage buffers
  unsigned int SphereBuffer = 0;
  unsigned int List = 0;
  unsigned int Slots = 0;
  std::size_t TexelBytes = 0;
  std::size_t SphereBytes = 0;
  std::size_t ListBytes = 0;
  std::size_t SlotBytes = 0;
  unsigned int FineEntries = 0;
  std::string EstimatedKey; // the key of the last estimate, its first view, and whether the
  double FirstView[16] = {}; // cache is still left out for it
  bool SkippingKey = false;
  unsigned int LastTexels = 0;
  bool LastPending = false;
};

}

#endif
