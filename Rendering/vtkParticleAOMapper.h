/**
 * @class   vtkParticleAOMapper
 * @brief   Draws particles as sphere impostors with ambient occlusion (cone-traced or ray-cast).
 *
 * vtkParticleAOMapper draws every point of its vtkPolyData input as a sphere impostor: a
 * screen-aligned quad whose fragment shader ray-traces the sphere, writing the true depth
 * (gl_FragDepth), so spheres intersect each other and other actors correctly, under perspective
 * and parallel cameras. The radius of each sphere comes from the point-data array named by
 * RadiusArrayName (default "radius"), else the constant Radius; colours follow the usual VTK
 * scalar mapping. As in vtkOpenGLSphereMapper, only points of vertex cells are drawn (readers of
 * particle files make one vertex per point; add them with vtkVertexGlyphFilter otherwise).
 * It extends vtkOpenGLSphereMapper and keeps its shader tags and names, so it composes with
 * VTK's picking and render passes such as vtkSSAOPass.
 *
 * **Ambient occlusion.** For a visible surface point p with normal n, the accessibility is
 * A(p) = (1/pi) * integral over the hemisphere of V_R(p, w) cos(theta) dw, where V_R is 0 when a
 * sphere is hit within the AO radius R along w (1 = open, 0 = fully occluded). A frame with AO
 * has three passes, all in the render window's context:
 *  1. a G-buffer: the impostors again, into the mapper's own framebuffer, keeping the visible
 *     surface point and normal of each pixel (deferred: hidden particles cost nothing);
 *  2. one full-screen pass estimating A for each covered pixel;
 *  3. the impostors as usual, each fragment's shaded colour multiplied by its pixel's A (the
 *     whole colour: ambient, diffuse and specular alike), or, with AOOnly, A itself as grey
 *     (1 = white), so that images of the two modes can be compared pixel by pixel.
 * Two estimators compute the same A with the same R:
 *  - ConeTraced: voxel cone tracing on a density pyramid that is voxelized on the GPU from a GPU
 *    hash grid (vtkParticleVoxelizer's kernels, run in the render context; nothing is read back),
 *    after an exact near field: fixed rays against the hash grid's spheres up to NearFieldLength.
 *    NumberOfCones cones tile the hemisphere (spherical Fibonacci directions, cosine weights
 *    that sum to 1); ConeAperture is each cone's full opening angle (0 = automatic: cones of
 *    equal solid angle, 2 pi / n each). VoxelResolution is the voxels along the longest edge of
 *    the particles' bounds; only the pyramid levels that cones of radius R can reach are built.
 *  - RayCast: cosine-weighted rays through the GPU hash grid with exact ray-sphere tests (the
 *    ground truth). Progressive: RaysPerFrame rays per pixel are added at each render while the
 *    camera, the window, the data and the settings stay the same, up to TotalRays; any change
 *    starts again. To render until converged, render until IsConverged() is true (for
 *    ConeTraced that matters only after interactive renders: SurfaceCacheInteractiveTexels):
 *    @code{.py}
 *    while not mapper.IsConverged():
 *        window.Render()
 *    @endcode
 * The grid and the pyramid are rebuilt only when the input or the voxel settings change (a
 * camera move only re-renders; GetNumberOfSceneBuilds() counts the builds). AOMode None builds
 * nothing and renders exactly as vtkOpenGLSphereMapper. AO needs OpenGL 4.3 in the render
 * window; without it, or on invalid particles (NaN, negative radius), the mapper reports an
 * error and draws without AO. Opaque particles only: a translucent actor is drawn without AO.
 *
 * @sa vtkParticleVoxelizer vtkOpenGLSphereMapper vtkSSAOPass
 */
#ifndef vtkParticleAOMapper_h
#define vtkParticleAOMapper_h

#include "particleaoRenderingModule.h" // For export macro
#include "vtkOpenGLSphereMapper.h"

#include <memory> // For the private implementation
#include <string> // For ivars

class vtkFloatArray;
namespace particleao
{
class AOEstimator;
}
class vtkOpenGLRenderWindow;
class vtkPointSet;

class PARTICLEAORENDERING_EXPORT vtkParticleAOMapper : public vtkOpenGLSphereMapper
{
public:
  static vtkParticleAOMapper* New();
  vtkTypeMacro(vtkParticleAOMapper, vtkOpenGLSphereMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Point-data array with each particle's radius. Default is "radius". When the input has no
   * such array, every sphere has radius Radius (vtkOpenGLSphereMapper::SetRadius, default 1.0
   * here).
   */
  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  ///@}

  enum AOModes
  {
    NONE = 0,
    CONE_TRACED = 1,
    RAY_CAST = 2
  };

  ///@{
  /**
   * How ambient occlusion is computed: None (default), ConeTraced or RayCast.
   */
  vtkSetClampMacro(AOMode, int, NONE, RAY_CAST);
  vtkGetMacro(AOMode, int);
  void SetAOModeToNone() { this->SetAOMode(NONE); }
  void SetAOModeToConeTraced() { this->SetAOMode(CONE_TRACED); }
  void SetAOModeToRayCast() { this->SetAOMode(RAY_CAST); }
  const char* GetAOModeAsString();
  ///@}

  ///@{
  /**
   * AO radius R in the input's units: only spheres within R of a point occlude it. 0 (default)
   * means 4 times the largest particle radius. GetAORadiusUsed() is the value of the last render.
   */
  vtkSetClampMacro(AORadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AORadius, double);
  double GetAORadiusUsed() const { return this->AORadiusUsed; }
  ///@}

  ///@{
  /**
   * ConeTraced: number of cones (1...32, default 9) and each cone's full opening angle in
   * degrees (0 = automatic, default: cones of equal solid angle 2 pi / n; at most 160).
   * Why 9: on the AO accuracy suite (TestAOAccuracy.py, 14 views of il2, adk and the drum) at the
   * larger radius the worst view's RMSE is 0.033 / 0.029 / 0.031 with 6 cones and 0.029 / 0.028 /
   * 0.028 with 9 (largest errors 0.20 -> 0.17), for +5 % frame at 1024^2 (BenchmarkAOSetting
   * NumberOfCones 6,9: 565 -> 591 ms); at the smaller radius the near field covers R and the
   * cones change nothing. A near field of 3 radii instead is as exact for +11 % (RESULTS.md).
   */
  vtkSetClampMacro(NumberOfCones, int, 1, 32);
  vtkGetMacro(NumberOfCones, int);
  vtkSetClampMacro(ConeAperture, double, 0.0, 160.0);
  vtkGetMacro(ConeAperture, double);
  ///@}

  ///@{
  /**
   * ConeTraced: how many pyramid levels finer than the cone's footprint each sample reads
   * (default 0: the footprint's own level). The pyramid holds mean densities, so a thin closed
   * layer of spheres (a shell, a membrane) is diluted in coarse voxels and cones see through it:
   * inside a shell one sphere thick the cones alone give A = 0.68 where the truth is 0
   * (TestAOMapper.py's closed case). With the defaults the near field covers that case (a point
   * whose near field is empty and whose every cone meets something is traced exactly up to
   * AORadius: A = 0.000; NearFieldLength). A layer seen from a point with neighbours of its own
   * is still the cones' (before that extension, the same shell gave 0.38 with the defaults, and
   * 1 level finer 0.041, 2: 0.000, at the price of darker compact molecules: the accuracy
   * suite's worst RMSE at the larger AO radius went from 0.029 to 0.042 on il2.pdb and 0.036 on
   * adk; RESULTS.md, "The surface cache in interactive renders"). With a near field
   * (NearFieldRays > 0) the cones beyond it read one level finer than this bias says.
   */
  vtkSetClampMacro(ConeLevelBias, double, 0.0, 4.0);
  vtkGetMacro(ConeLevelBias, double);
  ///@}

  enum ConePyramidKind
  {
    MEAN_DENSITY = 0,
    DIRECTIONAL_OPACITY = 1,
    AUTOMATIC = 2
  };
  ///@{
  /**
   * ConeTraced: the pyramid the cones read beyond the near field.
   *  - MeanDensity: each coarser voxel the mean density of its 8 children, read as the opacity
   *    of one crossing of it (DESIGN.md's pyramid).
   *  - DirectionalOpacity: a second pyramid of 3 values per voxel, its opacity when crossed along
   *    x, y and z (1 - the mean over the 4 pairs of children along that axis of the pair's
   *    transmittance); a cone of direction d reads d_x^2 o_x + d_y^2 o_y + d_z^2 o_z. A layer
   *    crossed across stays opaque at every level, where the mean dilutes it.
   *  - Automatic (default): DirectionalOpacity when the spheres hardly overlap (the volume of
   *    their union, as the clamped density sees it, at least 0.9 of the sum of their volumes:
   *    a granular or colloidal packing),
   *    else MeanDensity (molecules: 0.4-0.8, their bonded atoms overlap). GetConePyramidUsed()
   *    says which the last scene build chose. Under MPI, ParaView's representation gives every
   *    rank the whole scene's union fraction (SetAOScene), so all ranks choose as one process.
   * Measured on the accuracy suite (TestAOAccuracy.py, 14 turned views; RESULTS.md, issue 18):
   * at the small AO radius both give the same worst RMSE (il2 / adk / drum 0.019 / 0.018 /
   * 0.022: the near field covers it); at the large one DirectionalOpacity takes the granular
   * drum from 0.050 (largest error 0.31) to 0.031 (0.18) and the closed shell of TestAOMapper.py
   * from A = 0.52 to 0.19 inside (0.03 with 32 cones), but the compact proteins from 0.033 / 0.029
   * to 0.060 / 0.053, too dark: coarse voxels that hold the molecule's own surface below a
   * cone read as opaque to any crossing, and a cone multiplies the transmittances of successive
   * voxels whose partial covers are correlated in a compact molecule. Weighting the directional
   * values towards the mean where a voxel's children differ evens the three out (0.035 / 0.033 /
   * 0.035) but gives the shell back (A = 0.43): locally a layer and a molecule's surface are the
   * same. Hence Automatic, which picks by what tells the two apart over the whole scene (suite
   * at the large radius with it: 0.033 / 0.029 / 0.031 with 6 cones, largest errors 0.20 / 0.16 /
   * 0.18; 0.029 / 0.028 / 0.028 with the default 9, largest errors 0.15 / 0.14 / 0.17; the
   * numbers before this paragraph are 6 cones'). Where it errs: a lone large sphere above a
   * plane of small disjoint ones (TestAOMapper.py's analytic case) is directional, and 0.044-0.092
   * too dark under it, where MeanDensity is within 0.043 (one solid sphere's crossed opacity is
   * counted again at each overlapping step of a cone).
   * Checked on scenes that did not choose the rule (BenchmarkConePyramid.py, worst RMSE mean /
   * directional): RSA packings of disjoint spheres 0.075 / 0.069 (monodisperse) and 0.051 /
   * 0.029 (polydisperse), directional chosen; 1tii.pdb 0.032 / 0.055 and rho.pdb 0.031 / 0.042,
   * mean chosen. A shell of overlapping spheres (a vesicle, a membrane) gets MeanDensity:
   * DirectionalOpacity must be asked for. The frame costs the same (1tii.pdb at 1024²: 625
   * against 644 ms, the medians of one run); Automatic reads level 0 back once per build where
   * the GPU voxelizes it.
   * The scene is rebuilt when this changes; DirectionalOpacity adds 6 bytes per voxel of GPU
   * memory and one more pyramid pass to the build. Under MPI, vtkParticleAORepresentation passes
   * every rank the whole scene's union fraction (SetAOScene), so Automatic decides on every rank
   * as one process would (ctest Parallel.pyramid); a mapper given a piece without it decides from
   * its own scene (its particles and the occluders it was given).
   */
  vtkSetClampMacro(ConePyramid, int, MEAN_DENSITY, AUTOMATIC);
  vtkGetMacro(ConePyramid, int);
  void SetConePyramidToMeanDensity() { this->SetConePyramid(MEAN_DENSITY); }
  void SetConePyramidToDirectionalOpacity() { this->SetConePyramid(DIRECTIONAL_OPACITY); }
  void SetConePyramidToAutomatic() { this->SetConePyramid(AUTOMATIC); }
  /// MEAN_DENSITY or DIRECTIONAL_OPACITY: what the last ConeTraced scene build used (-1 before).
  int GetConePyramidUsed() const;
  /// Automatic's measure of the last scene build: the clamped level-0 density's volume (the
  /// spheres' union, but for partly covered voxels) over the sum of the spheres' volumes (1: no
  /// two overlap; -1 when not Automatic or before a build); SetAOScene's when it gave one.
  double GetSceneUnionFraction() const;
  ///@}

  ///@{
  /**
   * ConeTraced: the near field, traced against the spheres. Within NearFieldLength (in units
   * of the largest particle radius, at most AORadius; default 2.5) of the surface, A is not read
   * from the pyramid but from NearFieldRays (0...32, default 32; 0 = none: cones from the
   * surface) fixed, cosine-weighted, stratified rays against the spheres of the hash grid. Each
   * ray is a thin cone (half as wide as its share of the hemisphere) cut into 4 quarters; a
   * sphere covers the quarters that its disc covers (of the part of the sphere a ray enters
   * within NearFieldLength: the cones beyond see the rest), and a ray is as open as its quarters
   * no sphere covers, so the spheres' union closes it and the estimate is smooth, not noisy.
   * The quarters one sphere covers come from a table indexed by its direction and angular size
   * (made once per number of rays, 0.05-0.15 s), one texture fetch per sphere: the number of
   * rays costs almost nothing, the walk through the hash grid around each pixel is the near
   * field's cost. Where no quarter is covered within NearFieldLength and yet every cone beyond
   * meets something (the point is enclosed: a vesicle, a cavity), the near field runs again up
   * to AORadius if it meets at most about 2,000 spheres and rows of cells (a closed shell one
   * sphere thick 4.2 radii away: A 0.40 -> 0.000; shells 5-10 radii away 0.00-0.04; none of the
   * proteins' pixels, so their frames are unchanged; RESULTS.md, "A far closed layer").
   * Each ray belongs to the closest cone, which continues it beyond NearFieldLength through the
   * pyramid (one level finer than without a near field); A = mean over the rays of (near
   * openness x far transmittance of its cone). The near field is where most of the occlusion of
   * a packed sphere surface comes from, and where the mean-density pyramid is coarsest relative
   * to the geometry (crevices too dark on proteins, granular heaps too bright).
   * Measured on the AO accuracy suite (TestAOAccuracy.py --cone-only --set ...: 14 views x il2,
   * adk, drum x 2 radii, worst view's RMSE against the Embree reference; the two numbers: AO
   * radius 4 and 10 A on the proteins, 2.5 and 6 mean radii on the drum) and the frame at 1024^2
   * on 1tii.pdb, a turned view, against vtkOpenGLSphereMapper + vtkSSAOPass kernel 32 timed in
   * turns (BenchmarkAOSetting.py, llvmpipe on 2 cores, medians of 5; about +-10 % run to run):
   *  | rays, length      | il2         | adk         | drum        | frame / SSAO-32 |
   *  | none              | 0.066 0.071 | 0.068 0.072 | 0.138 0.151 | 1.3-1.45        |
   *  | 16, 2.5           | 0.032 -     | 0.028 -     | 0.039 -     | 2.2             |
   *  | 32, 2             | 0.022 0.056 | 0.018 0.054 | 0.022 0.056 | 2.0             |
   * (those three rows from before the far cones' footprint was lifted off the tangent plane,
   * before the rays' quarters and 9 cones; RESULTS.md has them.) Measured again 2026-12-24:
   *  | 32, 2.5 (default) | 0.019 0.029 | 0.018 0.028 | 0.022 0.028 | 1.88-1.93       |
   *  | 32, 3             | 0.019 0.028 | 0.018 0.024 | 0.022 0.025 | 1.94            |
   *  | 32, 4             | 0.019 0.023 | 0.018 0.020 | 0.022 0.023 | 2.12-2.15       |
   *  | 32, 8 (covers R)  | 0.019 0.020 | 0.018 0.019 | 0.022 0.025 | as 4 (6: 2.14)  |
   * (the frame at 1tii's default AO radius, 4 radii: a length of 4 covers it and no cone is
   * traced). The default, 32 rays over 2.5 radii, keeps every view within RMSE 0.03 at both
   * radii; a near field that covers the AO radius is as exact as the table of quarters allows
   * (RMSE 0.019-0.025, largest errors 0.11-0.13 against 0.16-0.20) for 13 % more frame time at
   * 1tii's default radius, and more for larger radii (the spheres walked grow as the cube of the
   * length).
   * The near field costs the walk through the hash grid around each pixel: 1.9-2.2 x SSAO-32
   * against 1.3-1.45 x without it on llvmpipe, so it misses issue 18's 1.5 x; NearFieldRays 0 is
   * the fast, less exact choice (RESULTS.md, "The near field's cover table", "A far closed
   * layer").
   */
  vtkSetClampMacro(NearFieldRays, int, 0, 32);
  vtkGetMacro(NearFieldRays, int);
  vtkSetClampMacro(NearFieldLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NearFieldLength, double);
  ///@}

  ///@{
  /**
   * ConeTraced: estimate one pixel of each 2 x 2 block first, then every other pixel from the
   * estimates around it that lie on its own surface (the same tangent plane within a tenth of
   * the largest radius, normals within 18 degrees). A pixel estimates itself where its spheres
   * are under 8 pixels in radius on screen, where a neighbour pixel shows another surface (where
   * spheres meet and at silhouettes) and where no estimate around it lies on its surface; those
   * pixels are packed into a list and estimated together, so that they keep the GPU's lanes
   * busy. Default on; off: every pixel estimates. RESULTS.md ("Sparse estimate") has the frame
   * times and errors of both; with it on, the image is the same where spheres are small on screen
   * and close to every pixel's estimate (TestAOSparse) where they are large.
   */
  vtkSetMacro(SparseEstimate, bool);
  vtkGetMacro(SparseEstimate, bool);
  vtkBooleanMacro(SparseEstimate, bool);
  ///@}

  ///@{
  /**
   * ConeTraced: keep A over the whole surface of every sphere across frames, at
   * SurfaceCacheResolution^2 texels per sphere (an octahedral map of its directions, plus a
   * border of one texel; default 32; 0: no cache). A at a point of a sphere depends on the scene and these
   * settings, not on the camera, so a frame estimates only the texels that its pixels need and
   * that no frame before it estimated (a turned camera: those newly in view), and every pixel
   * takes the bilinear mean of its four texels (a texel inside another sphere holds the
   * estimator's A there too: near creases that interpolates best).
   * The pixels of a sphere under 6 pixels in radius on screen estimate for themselves instead:
   * their four texels would be four estimates of their own (1tii at 256², atoms about 5 pixels:
   * a cold frame 2.7 x faster, a turning camera's frames the same; RESULTS.md, "Small spheres
   * on screen"). The cache is cleared when the scene or a setting changes. A cache takes
   * 4 ((SurfaceCacheResolution + 2)^2 + (SurfaceCacheResolution / 2 + 2)^2) bytes per sphere
   * (with the coarse map of SurfaceCacheInteractiveTexels): 5,920 at 32. Where the scene's
   * spheres need more than SurfaceCacheMaxMemoryInBytes, only the spheres that views show large
   * enough on screen get tiles (see there). Scenes of 2^24 spheres or more are drawn without it
   * (GetSurfaceCacheUsed). With the cache on,
   * SparseEstimate applies only to the renders drawn without it (a new key's first view, a view
   * the cache's memory cannot hold). Why 32: at 16 the proteins' small visible patches between
   * creases are interpolated too coarsely (il2: RMSE 0.037, largest error 0.36, against the
   * suite's 0.03 / 0.25; at 24 0.0299); at 32 the accuracy suite is as without the cache or
   * better. On 1tii at 1024² a turning camera's frames take 1.1-1.4 x vtkSSAOPass-32's; a cold
   * frame (new data or settings) 2.8 x, against 2.5 x without the cache (RESULTS.md, "The surface
   * cache"). One image of new data or settings (a script's render, the command line, each time
   * step of Play) would pay that for a cache no frame reuses: a still render that is the first
   * estimate of new data, new settings or a new mapper takes the sparse estimate instead (2.4 x;
   * 1tii at 512²: 2.7 x against the cache's 6.6 x), as do its still renders after it while the
   * camera and the actor stay (a screenshot at another size), and the cache is filled at the
   * first estimate of another view (the camera turned). Interactive renders always use the
   * cache (SurfaceCacheInteractiveTexels).
   * GetSurfaceCacheTexelsEstimated: the texels (of both maps) that the last render estimated (0
   * when its view and settings were the frame's before and nothing waited).
   */
  vtkSetClampMacro(SurfaceCacheResolution, int, 0, 128);
  vtkGetMacro(SurfaceCacheResolution, int);
  bool GetSurfaceCacheUsed() const;
  vtkIdType GetSurfaceCacheTexelsEstimated() const;
  ///@}

  ///@{
  /**
   * ConeTraced with the surface cache: the most texels of the cache's maps (of edge
   * SurfaceCacheResolution) that one interactive render estimates (default 16384; 0: no limit).
   * A render is interactive when the window's DesiredUpdateRate is at least 1 frame a second,
   * as vtkRenderWindowInteractor sets it while the user drags (vtkSmartVolumeMapper's rule), and
   * ConvergeInOneRender is off. Each sphere also has a coarse map of half the edge: the pixels
   * whose texels must wait read it (all its texels they need are estimated in the same render),
   * and later renders, even of an unchanged view, estimate the waiting texels until
   * IsConverged() is true. A still render (the one that ends an interaction, a script's Render,
   * a screenshot) estimates everything it needs; the converged A is a still render's, bit for
   * bit. So an interactive frame after new data costs the coarse map and the budget instead of
   * the whole fine map: on 1tii at 1024², 2.9 x vtkSSAOPass-32's frame -> 1.95 x (its A within
   * RMS 0.009 of the converged one), the rest filled over 14 renders. Why 16384: 32768 fills
   * it in 7, but a camera turning 10 degrees a frame then takes 1.5 x instead of 1.4 x. The
   * coarse map costs 4 (SurfaceCacheResolution / 2 + 2)^2 bytes a sphere more (RESULTS.md, "The
   * surface cache in interactive renders"). Setting it does not mark the mapper modified (as
   * ConvergeInOneRender): it changes how fast the cache fills, not what it holds, so the texels
   * estimated so far are kept.
   */
  void SetSurfaceCacheInteractiveTexels(int texels)
  {
    this->SurfaceCacheInteractiveTexels = texels > 0 ? texels : 0;
  }
  vtkGetMacro(SurfaceCacheInteractiveTexels, int);
  ///@}

  ///@{
  /**
   * ConeTraced with the surface cache: the most GPU memory its tiles may take (default 256 MiB,
   * as vtkGPUVolumeRayCastMapper's MaxMemoryInBytes counts bytes; under one tile: no cache; the
   * spheres and their tiles' slots take 24 bytes a sphere more, the list of texels to estimate
   * up to 32 bytes a pixel). Where every sphere's tile fits
   * (1tii.pdb's 5,684 atoms: 34 MB at resolution 32), each sphere has its own from the start.
   * Where not (rho.pdb's 51,983 atoms would take 308 MB), the tiles are a pool: a render gives
   * one to each sphere whose pixels read the cache (those of spheres at least 6 pixels in radius
   * on screen) and that has none, and the pool grows as views need more, up to this limit. A
   * view that needs more tiles than the limit holds is drawn without the cache (as with
   * SurfaceCacheResolution 0), and the pool starts again empty at the next render. The A of a
   * sphere is the same from its own tile as from the pool's, bit for bit.
   */
  vtkSetClampMacro(SurfaceCacheMaxMemoryInBytes, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(SurfaceCacheMaxMemoryInBytes, vtkIdType);
  ///@}

  ///@{
  /**
   * ConeTraced: voxels along the longest edge of the particles' bounds (default 64).
   */
  vtkSetClampMacro(VoxelResolution, int, 1, 2048);
  vtkGetMacro(VoxelResolution, int);
  ///@}

  ///@{
  /**
   * RayCast: rays per pixel added at each render (default 4) and the total per pixel after which
   * renders stop adding rays (default 256).
   */
  vtkSetClampMacro(RaysPerFrame, int, 1, 1024);
  vtkGetMacro(RaysPerFrame, int);
  vtkSetClampMacro(TotalRays, int, 1, VTK_INT_MAX);
  vtkGetMacro(TotalRays, int);
  ///@}

  ///@{
  /**
   * RayCast: when on, one render adds every ray still missing up to TotalRays (in passes of
   * RaysPerFrame, which keeps each pass within the GPU's per-pixel loop budget), so that a single
   * render gives the converged image: for still images (a screenshot at another size than the
   * window, batch rendering). Default off: each render adds RaysPerFrame and stays interactive.
   * ParaView's "Particle AO" representation turns it on while the view captures a screenshot.
   * Setting it does not mark the mapper modified: it changes how fast the estimate converges,
   * not what it converges to, so the rays accumulated so far are kept.
   */
  void SetConvergeInOneRender(bool on) { this->ConvergeInOneRender = on; }
  vtkGetMacro(ConvergeInOneRender, bool);
  vtkBooleanMacro(ConvergeInOneRender, bool);
  ///@}

  ///@{
  /**
   * Draw the accessibility A itself as grey (1 = white) instead of the shaded colour times A.
   * It changes the picture, not A: like recolouring (vtkMapper's colour settings, the lookup
   * table), it keeps the AO estimate, the ray-cast accumulation and the surface cache.
   */
  vtkSetMacro(AOOnly, bool);
  vtkGetMacro(AOOnly, bool);
  vtkBooleanMacro(AOOnly, bool);
  ///@}

  /**
   * RayCast: rays per pixel accumulated so far in the current view (0 before the first AO render
   * and in the other modes), and whether that has reached TotalRays. IsConverged() is also true
   * for ConeTraced once a render drew A and left no surface-cache texel for later (an
   * interactive render may: SurfaceCacheInteractiveTexels); false for None.
   */
  int GetNumberOfAccumulatedRays() const { return this->AccumulatedRays; }
  bool IsConverged() const;

  ///@{
  /**
   * The AO scene, when it is not the input: `occluders` (points = centres, radii in the
   * RadiusArrayName array, else Radius) occlude, the input's particles are drawn, the voxel grid
   * is laid over `gridBounds`, and `maxRadius` stands for the largest radius (AORadius 0 = 4 x
   * it). ParaView's parallel representation passes, on each MPI rank, the rank's particles plus
   * the other ranks' within GetAOReach(), with the box and largest radius of all ranks: every
   * rank then reads the same global pyramid where its pixels look, and shading does not change
   * at rank boundaries. `unionFraction` (>= 0) is the one Automatic (ConePyramid) decides by,
   * instead of the occluders' own: the whole scene's, summed over the ranks
   * (particleao::SceneGPU::UnionVolumes), so that every rank reads the same kind of pyramid; -1:
   * the occluders'. ClearAOScene() (the default): the input is the scene.
   */
  void SetAOScene(vtkPointSet* occluders, const double gridBounds[6], double maxRadius,
    double unionFraction = -1.0);
  void ClearAOScene();
  ///@}

  /**
   * How far beyond a particle the AO of its pixels reads the scene, with the current settings,
   * for a scene over `gridBounds` with radii up to `maxRadius`: AORadius for RayCast (and None);
   * for ConeTraced, AORadius plus two voxels of the coarsest pyramid level the cones read (the
   * trilinear footprint of their last sample) plus one of level 0.
   */
  double GetAOReach(const double gridBounds[6], double maxRadius);

  /**
   * How many times the hash grid (and, for ConeTraced, the pyramid) has been built: once per
   * change of input, radius or voxel settings, not per render.
   */
  int GetNumberOfSceneBuilds() const { return this->SceneBuilds; }

  /**
   * Whether the last ConeTraced scene's density was voxelized on the CPU (every core, exact
   * coverage) and uploaded as a texture, rather than by compute shaders in the render context.
   * The CPU is used where the render window's GL itself runs on the CPU (Mesa's llvmpipe,
   * softpipe, swrast; SwiftShader): there it is the faster path (rho.pdb's 52k atoms: 0.09 s
   * against 4.2 s, RESULTS.md). PARTICLEAO_SCENE_VOXELIZER=cpu or gpu overrides the choice.
   */
  bool GetSceneDensityOnCPU() const;

  /**
   * Bytes the AO holds on the GPU: the hash grid, the pyramid texture and the off-screen buffers
   * (0 in mode None before any AO render, and after ReleaseGraphicsResources).
   */
  vtkIdType GetGPUBytes() const;

  /**
   * A of every pixel of the last AO render of this mapper's renderer viewport (row by row from
   * the bottom, width x height of the viewport), NaN where no particle is (or, RayCast, where no
   * ray has finished yet: see the loop-budget warning); read back from the GPU.
   * Returns false (and leaves `out` empty) when there was no AO render. For tests and benchmarks.
   */
  bool GetAOImage(vtkFloatArray* out, int size[2]);

  ///@{
  /**
   * With MeasureTimes on (default off; it waits for the GPU after each pass), the wall time in ms
   * of each pass of the last render: G-buffer, scene build (0 when nothing was rebuilt), AO
   * estimate, and the final shaded impostors.
   */
  vtkSetMacro(MeasureTimes, bool);
  vtkGetMacro(MeasureTimes, bool);
  double GetGBufferTime() const { return this->Times[0]; }
  double GetSceneBuildTime() const { return this->Times[1]; }
  double GetAOTime() const { return this->Times[2]; }
  double GetShadeTime() const { return this->Times[3]; }
  ///@}

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  /// Pyramid levels the cones read for a grid over gridBounds and an AO radius.
  int ConeLevels(const double gridBounds[6], double aoRadius) const;

  vtkParticleAOMapper();
  ~vtkParticleAOMapper() override;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  /// As vtkOpenGLSphereMapper's, but radii of any type are converted to float (the superclass
  /// reads the scale array's memory as float: a double "radius" array gave garbage spheres),
  /// and the centres are uploaded relative to the middle of their bounds (computed in double),
  /// so that data far from the origin keeps its precision.
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  /// The spheres' bounds: the centres' grown by the largest radius (VTK's camera clipping range
  /// comes from these; the centres alone let the near plane cut the front spheres).
  void ComputeBounds() override;
  /// As vtkOpenGLSphereMapper's, with the centres' shift (see BuildBufferObjects) added back.
  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;

  std::string RadiusArrayName = "radius";
  int AOMode = NONE;
  double AORadius = 0.0;
  double AORadiusUsed = 0.0;
  int NumberOfCones = 9;
  double ConeAperture = 0.0;
  double ConeLevelBias = 0.0;
  int ConePyramid = AUTOMATIC;
  int NearFieldRays = 32;
  double NearFieldLength = 2.5;
  bool SparseEstimate = true;
  int SurfaceCacheResolution = 32;
  int SurfaceCacheInteractiveTexels = 16384;
  vtkIdType SurfaceCacheMaxMemoryInBytes = vtkIdType(256) << 20;
  int VoxelResolution = 64;
  int RaysPerFrame = 4;
  int TotalRays = 256;
  bool ConvergeInOneRender = false;
  bool AOOnly = false;
  bool MeasureTimes = false;
  int AccumulatedRays = 0;
  int SceneBuilds = 0;
  double Times[4] = { 0, 0, 0, 0 };

private:
  vtkParticleAOMapper(const vtkParticleAOMapper&) = delete;
  void operator=(const vtkParticleAOMapper&) = delete;

  ///@{
  /// The steps of RenderPiece, in order.
  /// Before any draw: no interpolated scalars, the radius array as the scale array.
  void PrepareInput(vtkPolyData* input);
  /// Whether this draw can have AO: a mode, an OpenGL window, no selection, an opaque actor.
  bool CanRenderAO(vtkRenderer* ren, vtkActor* act, vtkOpenGLRenderWindow* window) const;
  /// A frame with AO begins: in this window (the GPU resources of another are dropped), the
  /// pass times start.
  void StartAOFrame(vtkOpenGLRenderWindow* window);
  /// Whether this render is interactive (SurfaceCacheInteractiveTexels).
  bool InteractiveRender(vtkOpenGLRenderWindow* window) const;
  /// Draw as vtkOpenGLSphereMapper does, without AO (and no rays accumulated).
  void RenderWithoutAO(vtkRenderer* ren, vtkActor* act);
  /// The GPU scene (hash grid, and the pyramid for ConeTraced), rebuilt only when the scene, the
  /// radii or the voxel settings changed; sets AORadiusUsed. False when there is none (error).
  bool UpdateScene(vtkOpenGLRenderWindow* window, vtkPolyData* input);
  /// Whether the view (or a setting, the scene, the viewport's size) changed since the estimate
  /// started: then it starts again (the rays accumulated so far are dropped).
  /**
   * The time of the last change of the mapper that A depends on, read at a render: a change of
   * the mapper's own time (its settings, its clipping planes; not its lookup table's, which
   * vtkMapper::GetMTime adds) counts unless it changed only the picture. The picture's settings
   * (vtkMapper's colour settings, another lookup table, AOOnly, MeasureTimes) change the colours,
   * not A: a recolouring (ParaView's Color By, a colour map edit) keeps the AO estimate, the
   * ray-cast accumulation and the surface cache. vtkMapper sets some of them through functions
   * that are not virtual (SetLookupTable, ColorByArrayComponent, which marks the mapper modified
   * before it changes the array), so the change is read from the values at the render.
   */
  vtkMTimeType AOSettingsTime();
  std::string PictureSettings() const; // as text
  std::string AOSettings() const;      // the mapper's AO settings, as text
  vtkTimeStamp AOTime;
  vtkMTimeType SeenTime = 0; // the mapper's own time, its picture and AO settings at the last read
  std::string SeenPicture;
  std::string SeenAO;
  bool ViewChanged(vtkRenderer* ren, vtkActor* act, const int size[2]);
  /// The impostors into the G-buffer (colour, normals, depth), without the actor's render passes.
  void RenderGBuffer(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act);
  /// A for every covered pixel: `rays` more rays (RayCast; all still missing with
  /// ConvergeInOneRender), from scratch when `reset`. False when the estimator cannot run.
  bool EstimateAO(
    vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act, bool reset, int rays);
  /// ConeTraced with SurfaceCacheResolution: the surface cache ready for this frame (cleared
  /// when its key changed). False when there is none (off, RayCast, the scene does not fit, or
  /// a still render of new data or settings whose view has not moved: SurfaceCache::SkipFirstView).
  bool PrepareSurfaceCache(
    particleao::AOEstimator& estimator, vtkRenderer* ren, vtkActor* act, bool interactive);
  /// The final colour: the G-buffer's times A composited over the viewport, or, inside the
  /// actor's render passes, the impostors drawn again and shaded with A.
  void ShadeWithAO(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act,
    const int origin[2], bool insidePasses);
  ///@}
  /// Milliseconds since the last lap (after glFinish with MeasureTimes).
  double Lap();
  /// RayCast: the rays the next pass adds (RaysPerFrame, at most what TotalRays still misses).
  int RaysStillMissing() const;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
