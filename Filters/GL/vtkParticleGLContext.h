/**
 * @class   vtkParticleGLContext
 * @brief   A headless OpenGL 4.3+ core context for ParticleAO's compute kernels.
 *
 * vtkParticleGLContext makes an offscreen OpenGL context without any window system and runs work
 * in it. It tries, in order: EGL on the surfaceless platform (Mesa or NVIDIA), EGL on a device
 * (EGL_EXT_device_enumeration), then OSMesa. It asks for a 4.5 core profile and accepts 4.3 (the
 * first version with compute shaders). `PARTICLEAO_GL=egl|osmesa` in the environment, or
 * SetAPIToEGL()/SetAPIToOSMesa(), forces one kind.
 *
 * The context lives on a worker thread that this object owns; Run() executes a function there,
 * with the context current, and waits for it. Because the caller's thread never makes the headless
 * context current, this works while a VTK or ParaView GLX render context is current on the caller's
 * thread (glvnd refuses eglMakeCurrent with EGL_BAD_ACCESS then), and that context stays current.
 *
 * libEGL and libOSMesa are opened at run time (dlopen), so a machine lacking one still loads
 * ParticleAO, and OSMesa's own GL symbols never interpose on VTK's. All kernels use one GL loader
 * (glad, GL 4.5 core) whose entry points are reloaded when the kind of context changes.
 *
 * Most users never make one: every vtkParticleHashGrid and vtkParticleVoxelizer shares
 * GetGlobal() unless given another.
 *
 * @warning Initialization failure is not an error: IsAvailable() returns false, GetFailureReason()
 * says why each kind failed, and the filters fall back to their CPU backend with a warning.
 *
 * @code{.py}
 * ctx = particleao.vtkParticleGLContext.GetGlobal()
 * if ctx.Initialize(): print(ctx.GetAPIName(), ctx.GetRendererString())
 * @endcode
 *
 * @sa vtkParticleHashGrid
 */
#ifndef vtkParticleGLContext_h
#define vtkParticleGLContext_h

#include "particleaoFiltersGLModule.h" // For export macro
#include "vtkObject.h"

#include <functional> // For Run()
#include <memory>     // For the private implementation
#include <string>     // For ivars

class PARTICLEAOFILTERSGL_EXPORT vtkParticleGLContext : public vtkObject
{
public:
  static vtkParticleGLContext* New();
  vtkTypeMacro(vtkParticleGLContext, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The context shared by all ParticleAO filters of this process (made on first use).
   */
  static vtkParticleGLContext* GetGlobal();

  enum APIKinds
  {
    AUTO = 0,
    EGL = 1,
    OSMESA = 2
  };

  ///@{
  /**
   * Which kind of context to make. Default is AUTO (EGL surfaceless, EGL device, OSMesa), unless
   * the environment variable PARTICLEAO_GL is "egl" or "osmesa". Only has an effect before the
   * context is made (Initialize()).
   */
  vtkSetClampMacro(API, int, AUTO, OSMESA);
  vtkGetMacro(API, int);
  void SetAPIToAuto() { this->SetAPI(AUTO); }
  void SetAPIToEGL() { this->SetAPI(EGL); }
  void SetAPIToOSMesa() { this->SetAPI(OSMESA); }
  ///@}

  /**
   * Make the context (once) and return whether a GL 4.3+ core context is available. Thread-safe.
   */
  bool Initialize();

  /**
   * Whether Initialize() succeeded.
   */
  bool IsAvailable();

  /**
   * "EGL surfaceless", "EGL device", "OSMesa", or "none" before or after a failed Initialize().
   */
  std::string GetAPIName();

  /**
   * GL_RENDERER and GL_VERSION of the context ("" if none).
   */
  std::string GetRendererString();
  std::string GetVersionString();

  /**
   * Why no context could be made: one line per kind tried ("" after success).
   */
  std::string GetFailureReason();

  /**
   * The context's limits that ParticleAO plans memory with (0 when no context):
   * GL_MAX_SHADER_STORAGE_BLOCK_SIZE in bytes, and whether GL_NV_shader_atomic_float is present.
   */
  long long GetMaxStorageBlockSize();
  bool HasAtomicFloat();

  /**
   * Run `work` on the context's thread with the context current, and wait for it. An exception
   * thrown by `work` is rethrown here. Returns false (without running) when there is no context.
   * Calls may nest: Run() from inside `work` runs directly.
   */
  bool Run(const std::function<void()>& work);

protected:
  vtkParticleGLContext();
  ~vtkParticleGLContext() override;

  int API = AUTO;

private:
  vtkParticleGLContext(const vtkParticleGLContext&) = delete;
  void operator=(const vtkParticleGLContext&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
