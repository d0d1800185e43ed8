/**
 * @class   vtkParticleAORepresentation
 * @brief   ParaView's "Particle AO" representation: particles as sphere impostors with AO.
 *
 * vtkParticleAORepresentation is ParaView's Surface representation
 * (vtkGeometryRepresentationWithFaces) with its mappers replaced by vtkParticleAOMapper, so that
 * colouring, lookup tables, opacity, lighting, transforms and the other Surface properties work as
 * usual, and each point of a vertex cell is drawn as a sphere whose radius comes from a point
 * array (default "radius"), else the constant ParticleRadius, with ambient occlusion (None,
 * ConeTraced or RayCast; see vtkParticleAOMapper for the parameters, forwarded unchanged).
 *
 * What is delivered to the view is one vtkPolyData (instead of the superclass's multiblock): for
 * composite input (multiblock, partitioned data sets), the non-empty polydata leaves of ParaView's
 * geometry filter are appended, so that particles of all blocks occlude each other (arrays
 * missing from some block are dropped, as vtkAppendPolyData does; per-block colours, opacities
 * and visibilities are not applied). Points without any vertex cell get one vertex each, so a
 * point cloud without cells is drawn too.
 *
 * Level of detail is never used (a decimated copy would lose the radii): interaction renders the
 * full data. The backface representation is ignored (impostors have no back faces). The view's
 * bounds include the spheres (padded by the largest radius). Hardware selection (picking) is not
 * specialised for the impostors.
 *
 * In parallel (pvbatch, pvserver: more than one MPI rank), each rank draws its own particles and
 * IceT composites the images by depth. The AO of each rank reads the one global scene: the
 * ranks agree on the box of all spheres and the largest radius (so the voxel grid, its pyramid
 * and the default AO radius are those of one process), and each rank receives the other ranks'
 * particles within reach of its own (vtkParticleAOMapper::GetAOReach() plus the largest radius,
 * ParticleAOParticleExchange.h) as occluders. Shading therefore does not change at rank
 * boundaries. The exchange is collective and runs when the data or a setting that changes the
 * reach (AOMode, AORadius, cones, aperture, voxel resolution, radii) changes.
 *
 * @sa vtkParticleAOMapper vtkGeometryRepresentation
 */
#ifndef vtkParticleAORepresentation_h
#define vtkParticleAORepresentation_h

#include "particleaoRepresentationModule.h" // For export macro
#include "vtkGeometryRepresentationWithFaces.h"

class vtkParticleAOMapper;
class vtkPolyData;

class PARTICLEAOREPRESENTATION_EXPORT vtkParticleAORepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkParticleAORepresentation* New();
  vtkTypeMacro(vtkParticleAORepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  ///@{
  /**
   * Forwarded to the vtkParticleAOMapper (see there). SelectRadiusArray has the signature of
   * SetInputArrayToProcess so that the server-manager XML can use an ArrayListDomain; only the
   * name is used (a point array; a name the data does not have means constant radius).
   */
  void SelectRadiusArray(int idx, int port, int connection, int fieldAssociation, const char* name);
  void SetRadiusArrayName(const char* name);
  void SetParticleRadius(double radius);
  void SetAOMode(int mode);
  void SetAORadius(double radius);
  void SetNumberOfCones(int cones);
  void SetConeAperture(double degrees);
  void SetConeLevelBias(double bias);
  void SetConePyramid(int kind);
  void SetNearFieldRays(int rays);
  void SetNearFieldLength(double radii);
  void SetSurfaceCacheResolution(int resolution);
  void SetSurfaceCacheInteractiveTexels(int texels);
  void SetSurfaceCacheMemory(int mebibytes); // vtkParticleAOMapper::SurfaceCacheMaxMemoryInBytes
  void SetVoxelResolution(int resolution);
  void SetRaysPerFrame(int rays);
  void SetTotalRays(int rays);
  void SetAOOnly(bool aoOnly);
  ///@}

  /**
   * The mapper of the full-resolution data (for tests and scripts: its AO image, scene builds).
   */
  vtkParticleAOMapper* GetAOMapper();

  /**
   * Ignored: level of detail is always suppressed (see the class description).
   */
  void SetSuppressLOD(bool) override;

  /**
   * Ignored: always off. Each sphere has one colour, and VTK 9.2's vtkOpenGLSphereMapper (hence
   * vtkParticleAOMapper) crashes when it is on with scalar colouring (it makes the colour
   * texture map but not the texture vtkOpenGLPolyDataMapper::RenderPieceStart loads).
   */
  void SetInterpolateScalarsBeforeMapping(int) override;

  /**
   * As the superclass, for this representation's (non-composite) mapper.
   */
  void SetArrayIdNames(const char* pointArray, const char* cellArray) override;

protected:
  vtkParticleAORepresentation();
  ~vtkParticleAORepresentation() override;

  void UpdateColoringParameters() override;

private:
  friend class vtkParticleAORepresentationParticles;
  /// Under MPI: the occluders and global grid of every rank's AO (collective; see above).
  void UpdateAOScene(vtkPolyData* local);
  /// Under MPI, a setting that changes vtkParticleAOMapper::GetAOReach() re-runs the exchange.
  void AOReachChanged();

  vtkParticleAORepresentation(const vtkParticleAORepresentation&) = delete;
  void operator=(const vtkParticleAORepresentation&) = delete;
};

#endif
