/**
 * @file ParticleAOHeadlessGL.h
 * @brief Making a headless GL context (EGL surfaceless, EGL device, OSMesa) and loading GL.
 *
 * Plain functions behind vtkParticleGLContext: they know EGL and OSMesa, not VTK. libEGL and
 * libOSMesa are opened with dlopen (RTLD_LOCAL), so neither is a link dependency and OSMesa's
 * exported gl* symbols can never interpose on the GLX ones VTK uses. The caller runs all of this
 * on one thread: the context is current on it between Create() and Destroy().
 */
#ifndef ParticleAOHeadlessGL_h
#define ParticleAOHeadlessGL_h

#include "particleaoFiltersGLModule.h" // For export macro

#include <string>

namespace particleao
{

/// Kinds of headless context, in the order Auto tries them.
enum class HeadlessKind
{
  None,
  EGLSurfaceless,
  EGLDevice,
  OSMesa
};

/// A context made current on the calling thread, or the reasons it could not be made.
struct HeadlessContext
{
  HeadlessKind Kind = HeadlessKind::None;
  void* Display = nullptr; // EGLDisplay
  void* Context = nullptr; // EGLContext or OSMesaContext
  std::string Failures;    // one line per kind that failed
  std::string Renderer;    // GL_RENDERER
  std::string Version;     // GL_VERSION
  long long MaxStorageBlockSize = 0;
  bool AtomicFloat = false;
};

/// Human-readable name of a kind ("EGL surfaceless", ...).
const char* HeadlessKindName(HeadlessKind kind);

/**
 * Make a GL 4.3+ core context current on this thread. `wantEGL`/`wantOSMesa` select which kinds
 * may be tried. On success the GL loader is loaded for it; on failure Kind is None and Failures
 * says why for each kind tried.
 */
HeadlessContext CreateHeadlessContext(bool wantEGL, bool wantOSMesa);

/// Release and destroy a context made by CreateHeadlessContext on this thread.
void DestroyHeadlessContext(HeadlessContext& context);

/**
 * Make sure the process-wide GL entry points belong to `kind` (EGL and GLX share glvnd's
 * dispatch; OSMesa has its own). Call on the thread where that context is current.
 */
PARTICLEAOFILTERSGL_EXPORT void EnsureGLLoaded(HeadlessKind kind);

}

#endif
