/**
 * @file ParticleAOSurfaceCache.h
 * @brief vtkParticleAOMapper's surface cache (vtkParticleAOMapper::SurfaceCacheResolution): the
 * cone-traced A over the whole surface of every drawn sphere, estimated once per scene and kept
 * across frames (glsl/ParticleAOSurfaceCacheMap.glsl).
 *
 * A at a surface point depends on the scene and the estimator's settings, not on the camera: a
 * frame estimates only the texels that its pixels need and no earlier frame estimated, and the
 * others read them. Each sphere has a tile of (edge + 2)^2 texels (an octahedral map with a
 * border of one texel, 4 bytes each), in one storage buffer; a second holds the spheres (centre,
 * radius) in the estimator's scene coordinates, by point id, and a third the texels one frame
 * estimates. Prepare clears the cache when its key (the scene, the settings, the input) changes.
 * Every texel lies on one sphere: a cache of N spheres takes 4 N (edge + 2)^2 bytes, so a scene
 * whose tiles exceed MaxTexels is not cached (Fits).
 */
#ifndef ParticleAOSurfaceCache_h
#define ParticleAOSurfaceCache_h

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

  /// The most texels a cache may hold (256 MiB).
  static constexpr std::size_t MaxTexels = std::size_t(1) << 26;
  /// Whether `spheres` spheres with tiles of edge `edge` fit (edge >= 1, ids exact in float).
  static bool Fits(std::size_t spheres, int edge);

  /**
   * Make the cache hold `input`'s spheres (radii from the point array `radii`, or `radius` where
   * it has none) in scene coordinates (x - origin) * scale, with tiles of edge `edge`, all texels
   * unknown, when `key` differs from the last call's; else keep what it holds. Returns false
   * (and holds nothing) when they do not Fit.
   */
  bool Prepare(const std::string& key, vtkPolyData* input, const char* radii, double radius,
    const double origin[3], double scale, int edge);
  /// The texel list's capacity for a viewport of `pixels` pixels: at most 4 per pixel.
  void ReserveList(std::size_t pixels);
  /// Bind the three buffers to their bindings (4, 5, 6), the list's count reset to 0.
  void Bind();
  void Unbind();
  /// The list's count (a read-back of 4 bytes), after the request pass.
  unsigned int ListCount();
  int Edge() const { return this->TileEdge; }
  /// The texels the last frame estimated (the request pass's list).
  unsigned int LastEstimated() const { return this->LastTexels; }
  void SetLastEstimated(unsigned int count) { this->LastTexels = count; }
  std::size_t GPUBytes() const { return this->TexelBytes + this->SphereBytes + this->ListBytes; }
  /// Delete the buffers (a context current), or forget them (`current` false: no context).
  void Release(bool current);

private:
  std::string Key;
  int TileEdge = 0;
  unsigned int Texels = 0;  // storage buffers
  unsigned int Spheres = 0;
  unsigned int List = 0;
  std::size_t TexelBytes = 0;
  std::size_t SphereBytes = 0;
  std::size_t ListBytes = 0;
  unsigned int LastTexels = 0;
};

}

#endif
