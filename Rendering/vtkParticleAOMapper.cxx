// vtkParticleAOMapper: a frame with AO is G-buffer -> AO estimate -> composite (see the
// header; RenderPiece lists the steps). The GPU scene (hash grid, pyramid) is ParticleAOSceneGPU
// (Filters); in Private/: the framebuffers ParticleAOFrameBuffers, the estimate pass
// ParticleAOEstimatePass and the estimator AOMode picks, ParticleAOConeTracedEstimator or
// ParticleAORayCastEstimator (one interface, ParticleAOEstimator.h), the surface cache
// ParticleAOSurfaceCache, and what the mapper adds to VTK's impostor draw ParticleAOImpostors.
#include "vtkParticleAOMapper.h"

#include "ParticleAOConeSet.h"
#include "ParticleAOConeTracedEstimator.h"
#include "ParticleAOEstimatePass.h"
#include "ParticleAOSurfaceCache.h"
#include "ParticleAOFrameBuffers.h"
#include "ParticleAOImpostors.h"
#include "ParticleAOParticles.h"
#include "ParticleAORayCastEstimator.h"
#include "ParticleAOSceneGPU.h"
#include "ParticleAOViewMatrix.h"

// The shaders, embedded from glsl/<name>.glsl.
#include "ParticleAOFrameBuffersCompositeFS.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkInformation.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkPointSet.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkWeakPointer.h"

#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkParticleAOMapper);

namespace
{
// tan of half of the cones' full opening angle.
double TanHalfAperture(const particleao::ConeSet& cones)
{
  return std::tan(0.5 * cones.ApertureDegrees * 3.14159265358979323846 / 180.0);
}

// The pyramids the scene builds for AOMode `mode` and ConePyramid `kind` (ray casting reads none).
particleao::PyramidKind ScenePyramidKind(int mode, int kind)
{
  if (mode != vtkParticleAOMapper::CONE_TRACED)
  {
    return particleao::PyramidKind::Mean;
  }
  switch (kind)
  {
    case vtkParticleAOMapper::AUTOMATIC:
      return particleao::PyramidKind::Automatic;
    case vtkParticleAOMapper::DIRECTIONAL_OPACITY:
      return particleao::PyramidKind::Directional;
    default:
      return particleao::PyramidKind::Mean;
  }
}
}

struct vtkParticleAOMapper::Internals
{
  particleao::SceneGPU Scene;
  bool SceneBuilt = false;
  std::string SceneKey;
  std::string SceneError; // the last build's failure, reported once
  particleao::FrameBuffers Buffers;
  particleao::EstimatePass Estimate;
  particleao::ConeTracedEstimator ConeTraced; // the estimators: AOMode picks one
  particleao::RayCastEstimator RayCast;
  particleao::SurfaceCache Cache;
  bool CacheUsed = false; // the last cone-traced frame read the cache
  std::unique_ptr<vtkOpenGLQuadHelper> CompositeQuad;
  bool OverBudgetReported = false;
  std::string ViewKey;        // what must match exactly for the AO estimate to go on
  double ViewMatrix[16] = {}; // ... and what must match to a relative 1e-6

  // Whether (key, matrix) is the view the estimate started from (ParticleAOViewMatrix.h); if
  // not, it starts from this one. It is not compared with the last frame but with the start, so
  // that a slow drift still restarts once it adds up.
  bool SameView(const std::string& key, const double matrix[16])
  {
    if (key == this->ViewKey && particleao::SameViewMatrix(matrix, this->ViewMatrix))
    {
      return true;
    }
    this->ViewKey = key;
    std::copy(matrix, matrix + 16, this->ViewMatrix);
    return false;
  }
  unsigned int Frame = 0;
  bool WantAO = false;  // the next draw's shader has the AO code
  bool ShaderAO = false; // the current program has it
  int GBufferPass = 0;
  bool HaveImage = false;
  double Shift[3] = { 0, 0, 0 }; // subtracted from the centres before they become float
  vtkSmartPointer<vtkPointSet> Occluders; // SetAOScene: the scene, when it is not the input
  double SceneBounds[6] = { 0, -1, 0, -1, 0, -1 };
  double SceneMaxRadius = 0.0;
  double SceneUnionFraction = -1.0; // SetAOScene's, for Automatic (-1: the scene's own)
  double LargestRadius = 0.0; // the current scene's (UpdateScene)
  double LapStart = 0.0;      // Lap(): when the current pass started
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;

  // The estimator of the mapper's AOMode, with its settings (RayCast's are per pass: EstimateAO).
  particleao::AOEstimator& ChooseEstimator(const vtkParticleAOMapper& self)
  {
    if (self.AOMode == RAY_CAST)
    {
      return this->RayCast;
    }
    particleao::ConeTracedSettings settings;
    settings.Cones = particleao::MakeConeSet(self.NumberOfCones, self.ConeAperture);
    settings.TanHalfAperture = TanHalfAperture(settings.Cones);
    settings.LevelBias = self.ConeLevelBias;
    settings.NearRays = self.NearFieldRays;
    settings.Directional = this->Scene.DirectionalTexture() != 0; // the scene's choice
    settings.NearLength = std::min(self.AORadiusUsed, self.NearFieldLength * this->LargestRadius);
    this->ConeTraced.SetSettings(settings);
    return this->ConeTraced;
  }

  void Release(vtkWindow* window)
  {
    if (this->Window && (!window || window == this->Window))
    {
      this->Window->MakeCurrent();
      this->Scene.Release();
      this->Estimate.Release(this->Window);
      this->RayCast.Release(this->Window);
      this->ConeTraced.Release(this->Window);
      this->Cache.Release(true);
      this->Buffers.Release(this->Window);
      if (this->CompositeQuad)
      {
        this->CompositeQuad->ReleaseGraphicsResources(this->Window);
      }
    }
    this->Estimate.Release(nullptr);
    this->RayCast.Release(nullptr);
    this->ConeTraced.Release(nullptr);
    this->Cache.Release(false);
    this->CompositeQuad.reset();
    this->SceneBuilt = false;
    this->SceneKey.clear();
    this->ViewKey.clear();
    this->HaveImage = false;
  }
};

vtkParticleAOMapper::vtkParticleAOMapper()
  : Impl(new Internals)
{
  this->SetRadius(1.0f);
}

vtkParticleAOMapper::~vtkParticleAOMapper()
{
  this->Impl->Release(nullptr);
}

const char* vtkParticleAOMapper::GetAOModeAsString()
{
  switch (this->AOMode)
  {
    case CONE_TRACED:
      return "ConeTraced";
    case RAY_CAST:
      return "RayCast";
    default:
      return "None";
  }
}

bool vtkParticleAOMapper::IsConverged() const
{
  switch (this->AOMode)
  {
    case RAY_CAST:
      return this->AccumulatedRays >= this->TotalRays;
    case CONE_TRACED:
      return this->Impl->HaveImage && !(this->Impl->CacheUsed && this->Impl->Cache.Pending());
    default:
      return false;
  }
}

void vtkParticleAOMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Impl->Release(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

int vtkParticleAOMapper::ConeLevels(const double gridBounds[6], double aoRadius) const
{
  // The widest footprint a cone reaches at R, in voxels of level 0; its level is the last read.
  const double tanHalf =
    TanHalfAperture(particleao::MakeConeSet(this->NumberOfCones, this->ConeAperture));
  const double* b = gridBounds;
  const double edge = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  const double h = std::max(edge, 1e-30) / this->VoxelResolution;
  const double widest = std::max(1.0, 2.0 * aoRadius * tanHalf / h);
  return 2 + static_cast<int>(std::ceil(std::log2(widest)));
}

void vtkParticleAOMapper::SetAOScene(
  vtkPointSet* occluders, const double gridBounds[6], double maxRadius, double unionFraction)
{
  Internals& impl = *this->Impl;
  impl.Occluders = occluders;
  std::copy(gridBounds, gridBounds + 6, impl.SceneBounds);
  impl.SceneMaxRadius = maxRadius;
  impl.SceneUnionFraction = unionFraction;
  this->Modified();
}

int vtkParticleAOMapper::GetConePyramidUsed() const
{
  const Internals& impl = *this->Impl;
  if (!impl.SceneBuilt || !impl.Scene.PyramidTexture())
  {
    return -1;
  }
  return impl.Scene.DirectionalTexture() ? DIRECTIONAL_OPACITY : MEAN_DENSITY;
}

double vtkParticleAOMapper::GetSceneUnionFraction() const
{
  const Internals& impl = *this->Impl;
  if (!impl.SceneBuilt)
  {
    return -1.0;
  }
  return impl.Occluders && impl.SceneUnionFraction >= 0.0 ? impl.SceneUnionFraction
                                                           : impl.Scene.UnionFraction();
}

void vtkParticleAOMapper::ClearAOScene()
{
  if (this->Impl->Occluders)
  {
    this->Impl->Occluders = nullptr;
    this->Impl->SceneUnionFraction = -1.0;
    this->Modified();
  }
}

double vtkParticleAOMapper::GetAOReach(const double gridBounds[6], double maxRadius)
{
  const double radius = this->AORadius > 0.0 ? this->AORadius : 4.0 * maxRadius;
  if (this->AOMode != CONE_TRACED)
  {
    return radius;
  }
  const int levels = this->ConeLevels(gridBounds, radius);
  const double* b = gridBounds;
  const double h = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-30 }) / this->VoxelResolution;
  return radius + 2.0 * std::ldexp(h, levels - 1) + h;
}

void vtkParticleAOMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* input = this->GetInput();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return;
  }
  this->PrepareInput(input);
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!this->CanRenderAO(ren, act, window))
  {
    this->RenderWithoutAO(ren, act);
    return;
  }
  this->StartAOFrame(window);
  // 1. The GPU scene, rebuilt only when the data or the voxel settings change.
  if (!this->UpdateScene(window, input))
  {
    this->RenderWithoutAO(ren, act);
    return;
  }
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  this->Impl->Buffers.Resize(window, size[0], size[1]);
  // 2. Has the view changed since the AO of the last frame? Then start again.
  const bool reset = this->ViewChanged(ren, act, size);
  const int rays = this->AOMode == RAY_CAST ? this->RaysStillMissing() : 0;
  // The surface cache's texels that an interactive render left for later are estimated by the
  // next render, the view unchanged.
  const bool refine =
    this->AOMode == CONE_TRACED && this->Impl->CacheUsed && this->Impl->Cache.Pending();
  const bool estimate = reset || rays > 0 || refine;
  this->Impl->WantAO = true;
  // Render passes around this actor (vtkSSAOPass...) hook into its draws and their own
  // framebuffers; the G-buffer draw is the mapper's own, so it goes without them, and the final
  // colour is then a second draw of the impostors inside those passes (ShadeWithAO) rather than
  // the composite of the G-buffer, so that the passes see the particles.
  vtkInformation* keys = act->GetPropertyKeys();
  const bool passes = keys && keys->Has(vtkOpenGLRenderPass::RenderPasses());
  // 3. G-buffer: shaded colour, visible surface points and normals, depth.
  if (estimate || !passes)
  {
    this->RenderGBuffer(window, ren, act);
    this->Times[0] = this->Lap();
  }
  // 4. The AO estimate of each covered pixel.
  if (estimate)
  {
    if (!this->EstimateAO(window, ren, act, reset, rays))
    {
      this->RenderWithoutAO(ren, act);
      return;
    }
    this->Times[2] = this->Lap();
  }
  // 5. The shaded colour times A (or A alone).
  this->ShadeWithAO(window, ren, act, origin, passes);
  this->Times[3] = this->Lap();
}

void vtkParticleAOMapper::PrepareInput(vtkPolyData* input)
{
  // Impostors colour per particle: colours interpolated through a texture (ParaView's
  // default) have no meaning here, and VTK 9.2's sphere mapper crashes on them.
  if (this->InterpolateScalarsBeforeMapping)
  {
    this->InterpolateScalarsBeforeMappingOff();
  }
  // Radii: the named array when present, else the constant radius.
  const bool hasRadii = input->GetPointData()->GetArray(this->RadiusArrayName.c_str()) != nullptr;
  this->SetScaleArray(hasRadii ? this->RadiusArrayName.c_str() : nullptr);
}

bool vtkParticleAOMapper::CanRenderAO(
  vtkRenderer* ren, vtkActor* act, vtkOpenGLRenderWindow* window) const
{
  return this->AOMode != NONE && window && !ren->GetSelector() &&
    act->GetProperty()->GetOpacity() >= 1.0;
}

void vtkParticleAOMapper::StartAOFrame(vtkOpenGLRenderWindow* window)
{
  Internals& impl = *this->Impl;
  if (impl.Window != window)
  {
    impl.Release(nullptr);
    impl.Window = window;
  }
  impl.LapStart = vtkTimerLog::GetUniversalTime();
  std::fill(this->Times, this->Times + 4, 0.0);
  impl.Cache.SetLastFrame(0, impl.Cache.Pending()); // this render's count, if it estimates
}

void vtkParticleAOMapper::RenderWithoutAO(vtkRenderer* ren, vtkActor* act)
{
  this->Impl->WantAO = false;
  this->AccumulatedRays = 0;
  this->Superclass::RenderPiece(ren, act);
}

double vtkParticleAOMapper::Lap()
{
  if (this->MeasureTimes)
  {
    glFinish();
  }
  const double now = vtkTimerLog::GetUniversalTime();
  const double ms = 1000.0 * (now - this->Impl->LapStart);
  this->Impl->LapStart = now;
  return ms;
}

int vtkParticleAOMapper::RaysStillMissing() const
{
  return std::min(this->RaysPerFrame, this->TotalRays - this->AccumulatedRays);
}

bool vtkParticleAOMapper::UpdateScene(vtkOpenGLRenderWindow* window, vtkPolyData* input)
{
  Internals& impl = *this->Impl;
  // The scene: the input, or the one SetAOScene gave, with its box and largest radius.
  vtkPointSet* scene = impl.Occluders ? impl.Occluders.Get() : input;
  impl.LargestRadius = impl.Occluders
    ? impl.SceneMaxRadius
    : particleao::LargestRadius(input, this->RadiusArrayName.c_str(), this->Radius);
  double gridBounds[6];
  if (impl.Occluders)
  {
    std::copy(impl.SceneBounds, impl.SceneBounds + 6, gridBounds);
  }
  else
  {
    input->GetBounds(gridBounds);
    for (int a = 0; a < 6; ++a)
    {
      gridBounds[a] += (a % 2 ? impl.LargestRadius : -impl.LargestRadius);
    }
  }
  this->AORadiusUsed = this->AORadius > 0.0 ? this->AORadius : 4.0 * impl.LargestRadius;
  const int levels =
    this->AOMode == CONE_TRACED ? this->ConeLevels(gridBounds, this->AORadiusUsed) : 0;
  const bool sceneRadii =
    scene->GetPointData()->GetArray(this->RadiusArrayName.c_str()) != nullptr;

  // Rebuilt when any of these changed.
  std::ostringstream sceneKey;
  sceneKey.precision(17);
  sceneKey << scene->GetMTime() << ' ' << this->RadiusArrayName << ' ' << this->Radius << ' '
           << sceneRadii << ' ' << (this->AOMode == CONE_TRACED) << ' ' << this->VoxelResolution
           << ' ' << levels << ' ' << this->ConePyramid;
  // SetAOScene's union fraction decides Automatic's kind here (the scene build does not).
  particleao::PyramidKind kind = ScenePyramidKind(this->AOMode, this->ConePyramid);
  if (impl.Occluders)
  {
    for (double v : impl.SceneBounds)
    {
      sceneKey << ' ' << v;
    }
    if (kind == particleao::PyramidKind::Automatic && impl.SceneUnionFraction >= 0.0)
    {
      kind = particleao::SceneGPU::UsesDirectional(kind, impl.SceneUnionFraction)
        ? particleao::PyramidKind::Directional
        : particleao::PyramidKind::Mean;
      sceneKey << " u" << impl.SceneUnionFraction;
    }
  }
  if (sceneKey.str() == impl.SceneKey)
  {
    return impl.SceneBuilt;
  }
  impl.SceneKey = sceneKey.str();
  impl.SceneBuilt = false;
  try
  {
    impl.Scene.Build(scene, sceneRadii ? this->RadiusArrayName.c_str() : "", this->Radius,
      this->VoxelResolution, levels, this->AOMode == CONE_TRACED,
      impl.Occluders ? impl.SceneBounds : nullptr, kind);
    impl.SceneBuilt = true;
    impl.SceneError.clear();
    ++this->SceneBuilds;
  }
  catch (const std::exception& e)
  {
    impl.SceneError = e.what();
    impl.Scene.Release();
    vtkErrorMacro(<< "Cannot compute ambient occlusion, drawing without it: " << impl.SceneError);
  }
  window->GetShaderCache()->ReleaseCurrentShader(); // the kernels used their own programs
  this->Times[1] = this->Lap();
  return impl.SceneBuilt;
}

vtkMTimeType vtkParticleAOMapper::AOSettingsTime()
{
  const vtkMTimeType own = this->vtkAbstractMapper::GetMTime(); // the mapper's and its planes'
  if (own != this->SeenTime)
  {
    std::string picture = this->PictureSettings();
    std::string ao = this->AOSettings();
    if (picture == this->SeenPicture || ao != this->SeenAO)
    {
      this->AOTime.Modified();
    }
    this->SeenTime = own;
    this->SeenPicture = std::move(picture);
    this->SeenAO = std::move(ao);
  }
  return this->AOTime.GetMTime();
}

std::string vtkParticleAOMapper::PictureSettings() const
{
  // The lookup table by address only (compared, never used).
  std::ostringstream out;
  out.precision(17);
  out << static_cast<const void*>(this->LookupTable) << ' ' << this->ScalarVisibility << ' '
      << this->ColorMode << ' ' << this->ScalarMode << ' ' << this->ScalarRange[0] << ' '
      << this->ScalarRange[1] << ' ' << this->UseLookupTableScalarRange << ' '
      << this->InterpolateScalarsBeforeMapping << ' ' << this->ArrayId << ' '
      << this->ArrayComponent << ' ' << this->ArrayAccessMode << ' ' << this->FieldDataTupleId
      << ' ' << this->AOOnly << ' ' << this->MeasureTimes << ' '
      << (this->ArrayName ? this->ArrayName : "");
  return out.str();
}

std::string vtkParticleAOMapper::AOSettings() const
{
  std::ostringstream out;
  out.precision(17);
  out << this->AOMode << ' ' << this->AORadius << ' ' << this->NumberOfCones << ' '
      << this->ConeAperture << ' ' << this->ConeLevelBias << ' ' << this->ConePyramid << ' '
      << this->NearFieldRays << ' ' << this->NearFieldLength << ' ' << this->SparseEstimate << ' '
      << this->SurfaceCacheResolution << ' ' << this->SurfaceCacheMaxMemoryInBytes << ' '
      << this->VoxelResolution << ' ' << this->RaysPerFrame << ' ' << this->TotalRays << ' '
      << this->Radius << ' ' << this->RadiusArrayName;
  return out.str();
}

bool vtkParticleAOMapper::ViewChanged(vtkRenderer* ren, vtkActor* act, const int size[2])
{
  // The view is the model -> clip matrix (projection x camera x actor) and the viewport's size,
  // compared by value to a relative 1e-6 (SameView): a screenshot (vtkWindowToImageFilter
  // renders through a copy of the camera whose view angle went through asin(sin())) or
  // ParaView's LOD actor (which copies, and so touches, its matrix at every render) must not
  // restart a converged estimate.
  Internals& impl = *this->Impl;
  vtkCamera* camera = ren->GetActiveCamera();
  std::ostringstream settingsKey;
  settingsKey << impl.SceneKey << ' ' << this->AOSettingsTime() << ' ' << size[0] << ' ' << size[1]
              << ' ' << this->AOMode;
  vtkNew<vtkMatrix4x4> modelToClip;
  vtkMatrix4x4::Multiply4x4(
    camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1),
    act->GetMatrix(), modelToClip);
  if (impl.SameView(settingsKey.str(), modelToClip->GetData()))
  {
    return false;
  }
  this->AccumulatedRays = 0;
  return true;
}

void vtkParticleAOMapper::RenderGBuffer(
  vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act)
{
  Internals& impl = *this->Impl;
  impl.GBufferPass = 1;
  impl.Buffers.ActivateAOTexture(); // not sampled in this pass, but the sampler needs a unit
  // The G-buffer draw is the mapper's own: without the actor's render passes (if any).
  vtkSmartPointer<vtkInformation> keys = act->GetPropertyKeys();
  const bool passes = keys && keys->Has(vtkOpenGLRenderPass::RenderPasses());
  if (passes)
  {
    vtkNew<vtkInformation> without;
    without->Copy(keys);
    without->Remove(vtkOpenGLRenderPass::RenderPasses());
    act->SetPropertyKeys(without);
  }
  impl.Buffers.RenderGBuffer(window, [&] { this->Superclass::RenderPiece(ren, act); });
  if (passes)
  {
    act->SetPropertyKeys(keys);
  }
  impl.Buffers.DeactivateAOTexture();
  impl.GBufferPass = 0;
}

bool vtkParticleAOMapper::EstimateAO(
  vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkActor* act, bool reset, int rays)
{
  // One pass, or with ConvergeInOneRender (RayCast) passes of RaysPerFrame rays, added up, until
  // TotalRays.
  Internals& impl = *this->Impl;
  particleao::AOEstimator& estimator = impl.ChooseEstimator(*this);
  // At least one pass (ConeTraced: a view that changed, or the surface cache's waiting texels).
  bool first = true;
  for (int passRays = rays; first || passRays > 0; first = false)
  {
    const bool clear = first && reset;
    particleao::RayCastSettings raySettings;
    raySettings.Rays = passRays;
    raySettings.Frame = impl.Frame++; // every pass counts, in both modes
    impl.RayCast.SetSettings(raySettings);
    std::string error;
    particleao::SparseSettings sparse;
    sparse.Enabled = this->SparseEstimate;
    sparse.LargestRadius = impl.LargestRadius;
    const bool interactive = this->InteractiveRender(window);
    sparse.Cache = this->PrepareSurfaceCache(estimator, ren, act, interactive) ? &impl.Cache : nullptr;
    sparse.FineBudget = interactive ? static_cast<unsigned int>(this->SurfaceCacheInteractiveTexels) : 0u;
    if (!impl.Estimate.Draw(window, ren, act, impl.Scene, impl.Buffers, estimator,
          this->AORadiusUsed, clear, sparse, error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
    impl.CacheUsed = impl.CacheUsed && !impl.Cache.Overflowed(); // drawn without it
    if (!estimator.Accumulates())
    {
      break;
    }
    if (estimator.OverBudget() && !impl.OverBudgetReported)
    {
      impl.OverBudgetReported = true;
      vtkWarningMacro(<< "RayCast: some pixels needed more than this GPU's per-pixel loop "
                      << "budget (" << impl.Scene.LoopBudget() << " iterations, "
                      << impl.Scene.Renderer() << ") for " << passRays
                      << " rays; they keep the rays they finished (a pixel that finished none "
                      << "shows A = 1). Use fewer RaysPerFrame (now " << this->RaysPerFrame
                      << ") or a smaller AORadius.");
    }
    this->AccumulatedRays += passRays;
    passRays = this->ConvergeInOneRender ? this->RaysStillMissing() : 0;
  }
  impl.HaveImage = true;
  return true;
}

bool vtkParticleAOMapper::PrepareSurfaceCache(
  particleao::AOEstimator& estimator, vtkRenderer* ren, vtkActor* act, bool interactive)
{
  Internals& impl = *this->Impl;
  impl.CacheUsed = false;
  if (this->AOMode != CONE_TRACED || this->SurfaceCacheResolution <= 0 || !this->CurrentInput)
  {
    return false;
  }
  // Cleared when the scene, a setting (the mapper's time) or the drawn spheres change.
  std::ostringstream key;
  key.precision(17);
  key << impl.SceneKey << ' ' << this->AOSettingsTime() << ' ' << this->CurrentInput->GetMTime() << ' '
      << this->AORadiusUsed;
  // The still renders of new data or settings take the sparse estimate until the view moves.
  vtkNew<vtkMatrix4x4> modelView;
  vtkMatrix4x4::Multiply4x4(
    ren->GetActiveCamera()->GetModelViewTransformMatrix(), act->GetMatrix(), modelView);
  if (impl.Cache.SkipFirstView(key.str(), modelView->GetData(), interactive))
  {
    return false;
  }
  const double* origin = nullptr;
  double scale = 1.0;
  estimator.SceneFrame(impl.Scene, origin, scale);
  vtkPolyData* input = this->CurrentInput;
  const bool radii = input->GetPointData()->GetArray(this->RadiusArrayName.c_str()) != nullptr;
  impl.CacheUsed = impl.Cache.Prepare(key.str(), input, radii ? this->RadiusArrayName.c_str() : "",
    this->Radius, origin, scale, this->SurfaceCacheResolution,
    static_cast<std::size_t>(this->SurfaceCacheMaxMemoryInBytes));
  return impl.CacheUsed;
}

bool vtkParticleAOMapper::InteractiveRender(vtkOpenGLRenderWindow* window) const
{
  // Interactive as for vtkSmartVolumeMapper: the window asks for at least one frame a second
  // (vtkInteractorStyle sets the interactor's DesiredUpdateRate, 15, while the user drags, and
  // the still rate, 0.0001, for the render that ends the interaction; ParaView 5 and 0.002).
  return window->GetDesiredUpdateRate() >= 1.0 && !this->ConvergeInOneRender;
}

bool vtkParticleAOMapper::GetSurfaceCacheUsed() const
{
  return this->Impl->CacheUsed;
}

vtkIdType vtkParticleAOMapper::GetSurfaceCacheTexelsEstimated() const
{
  return this->Impl->CacheUsed ? static_cast<vtkIdType>(this->Impl->Cache.LastEstimated()) : 0;
}

void vtkParticleAOMapper::ShadeWithAO(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkActor* act, const int origin[2], bool insidePasses)
{
  Internals& impl = *this->Impl;
  if (insidePasses)
  {
    // The impostors again, shaded and multiplied by A (or A alone), inside the passes.
    impl.Buffers.ActivateAOTexture();
    this->Superclass::RenderPiece(ren, act);
    impl.Buffers.DeactivateAOTexture();
    return;
  }
  // The G-buffer's colour times A (or A alone), with its depth, over the viewport.
  if (!impl.CompositeQuad)
  {
    impl.CompositeQuad.reset(new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
      ParticleAOFrameBuffersCompositeFS, ""));
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(impl.CompositeQuad->Program);
  }
  if (impl.CompositeQuad->Program && impl.CompositeQuad->Program->GetCompiled())
  {
    impl.Buffers.Composite(window, impl.CompositeQuad.get(), origin, this->AOOnly);
  }
  else
  {
    vtkErrorMacro(<< "Cannot compile the AO composite shader.");
  }
}

void vtkParticleAOMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* poly = this->CurrentInput;
  if (!poly)
  {
    return;
  }
  this->MapScalars(1.0); // sets this->Colors when scalars are coloured
  const vtkIdType numPts = poly->GetNumberOfPoints();
  unsigned char actorColour[4];
  unsigned char* colours = actorColour;
  vtkIdType numColours = 1;
  int components = 4;
  if (this->Colors)
  {
    colours = this->Colors->GetPointer(0);
    numColours = numPts;
    components = this->Colors->GetNumberOfComponents();
  }
  else
  {
    const double* c = act->GetProperty()->GetColor();
    for (int i = 0; i < 3; ++i)
    {
      actorColour[i] = static_cast<unsigned char>(std::min(255.0, std::max(0.0, c[i] * 255.0)));
    }
    actorColour[3] =
      static_cast<unsigned char>(std::min(255.0, std::max(0.0, act->GetProperty()->GetOpacity() * 255.0)));
  }
  // Centres relative to the middle of their bounds (SetCameraShaderParameters adds the shift
  // back in double), radii, colours.
  vtkNew<vtkFloatArray> centres, radiusArray;
  vtkNew<vtkUnsignedCharArray> colourArray;
  vtkDataArray* radii = this->ScaleArray ? poly->GetPointData()->GetArray(this->ScaleArray) : nullptr;
  particleao::ImpostorArrays(poly, { colours, numColours, components }, radii, this->Radius,
    this->Impl->Shift, centres, radiusArray, colourArray);
  this->VBOs->CacheDataArray("vertexMC", centres, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("radiusMC", radiusArray, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("scalarColor", colourArray, ren, VTK_UNSIGNED_CHAR);
  this->VBOs->BuildAllVBOs(ren);
  this->Primitives[PrimitivePoints].IBO->IndexCount = 0;
  this->Primitives[PrimitiveLines].IBO->IndexCount = 0;
  this->Primitives[PrimitiveTriStrips].IBO->IndexCount = 0;
  this->Primitives[PrimitiveTris].IBO->IndexCount = numPts; // one impostor per point
  this->VBOBuildTime.Modified();
}

void vtkParticleAOMapper::ComputeBounds()
{
  this->Superclass::ComputeBounds();
  vtkPolyData* input = this->GetInput();
  if (!input || input->GetNumberOfPoints() == 0 || !vtkMath::AreBoundsInitialized(this->Bounds))
  {
    return;
  }
  const double r =
    std::max(0.0, particleao::LargestRadius(input, this->RadiusArrayName.c_str(), this->Radius));
  for (int a = 0; a < 3; ++a)
  {
    this->Bounds[2 * a] -= r;
    this->Bounds[2 * a + 1] += r;
  }
}

void vtkParticleAOMapper::SetCameraShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetCameraShaderParameters(cellBO, ren, act);
  vtkShaderProgram* program = cellBO.Program;
  if (program->IsUniformUsed("MCVCMatrix"))
  {
    float m[16];
    particleao::ShiftedModelView(
      ren->GetActiveCamera()->GetModelViewTransformMatrix(), act->GetMatrix(), this->Impl->Shift, m);
    program->SetUniformMatrix4x4("MCVCMatrix", m);
  }
  if (program->IsUniformUsed("particleAORadiusScale"))
  {
    program->SetUniformf("particleAORadiusScale", particleao::ImpostorRadiusScale(act->GetMatrix()));
  }
}

bool vtkParticleAOMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  return this->Impl->WantAO != this->Impl->ShaderAO ||
    this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
}

void vtkParticleAOMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  this->Impl->ShaderAO = this->Impl->WantAO;
  particleao::AddImpostorShaderCode(shaders, this->Impl->WantAO);
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
}

void vtkParticleAOMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkShaderProgram* program = cellBO.Program;
  if (!this->Impl->ShaderAO || !program->IsUniformUsed("particleAOGBuffer"))
  {
    return;
  }
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  program->SetUniformi("particleAOGBuffer", this->Impl->GBufferPass);
  program->SetUniformi("particleAOOnly", this->AOOnly ? 1 : 0);
  program->SetUniform2i("particleAOOrigin", origin);
  program->SetUniformi("particleAOTexture", this->Impl->Buffers.AOTextureUnit());
}

bool vtkParticleAOMapper::GetSceneDensityOnCPU() const
{
  return this->Impl->SceneBuilt && this->Impl->Scene.DensityOnCPU();
}

vtkIdType vtkParticleAOMapper::GetGPUBytes() const
{
  return static_cast<vtkIdType>(this->Impl->Scene.GPUBytes() + this->Impl->Buffers.GPUBytes() +
    this->Impl->Cache.GPUBytes());
}

bool vtkParticleAOMapper::GetAOImage(vtkFloatArray* out, int size[2])
{
  Internals& impl = *this->Impl;
  out->Initialize();
  if (!impl.HaveImage || !impl.Window)
  {
    return false;
  }
  impl.Window->MakeCurrent();
  std::vector<float> sums = impl.Buffers.ReadAOTexture(impl.Window, size);
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(vtkIdType(size[0]) * size[1]);
  for (vtkIdType i = 0; i < out->GetNumberOfTuples(); ++i)
  {
    const float count = sums[4 * i + 1];
    out->SetValue(i, count > 0 ? sums[4 * i] / count : std::numeric_limits<float>::quiet_NaN());
  }
  return true;
}

void vtkParticleAOMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusArrayName: " << this->RadiusArrayName << "\n";
  os << indent << "AOMode: " << this->GetAOModeAsString() << "\n";
  os << indent << "AORadius: " << this->AORadius << " (used " << this->AORadiusUsed << ")\n";
  os << indent << "NumberOfCones: " << this->NumberOfCones << "\n";
  os << indent << "ConeAperture: " << this->ConeAperture << "\n";
  os << indent << "ConeLevelBias: " << this->ConeLevelBias << "\n";
  os << indent << "ConePyramid: "
     << (this->ConePyramid == AUTOMATIC         ? "Automatic"
          : this->ConePyramid == DIRECTIONAL_OPACITY ? "DirectionalOpacity"
                                                     : "MeanDensity")
     << " (used: " << this->GetConePyramidUsed() << ")\n";
  os << indent << "NearFieldRays: " << this->NearFieldRays << "\n";
  os << indent << "NearFieldLength: " << this->NearFieldLength << "\n";
  os << indent << "SparseEstimate: " << this->SparseEstimate << "\n";
  os << indent << "SurfaceCacheResolution: " << this->SurfaceCacheResolution << "\n";
  os << indent << "SurfaceCacheInteractiveTexels: " << this->SurfaceCacheInteractiveTexels << "\n";
  os << indent << "SurfaceCacheMaxMemoryInBytes: " << this->SurfaceCacheMaxMemoryInBytes << "\n";
  os << indent << "VoxelResolution: " << this->VoxelResolution << "\n";
  os << indent << "RaysPerFrame: " << this->RaysPerFrame << "\n";
  os << indent << "TotalRays: " << this->TotalRays << "\n";
  os << indent << "ConvergeInOneRender: " << this->ConvergeInOneRender << "\n";
  os << indent << "AccumulatedRays: " << this->AccumulatedRays << "\n";
  os << indent << "AOOnly: " << this->AOOnly << "\n";
  os << indent << "SceneBuilds: " << this->SceneBuilds << "\n";
}
