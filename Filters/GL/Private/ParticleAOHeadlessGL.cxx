// Headless GL context creation. See ParticleAOHeadlessGL.h for why everything is dlopen'ed.
#include "ParticleAOHeadlessGL.h"

#include <glad/gl.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <dlfcn.h>

#include <cstring>
#include <mutex>
#include <sstream>
#include <vector>

namespace particleao
{
namespace
{

// EGL entry points, fetched from libEGL.so.1 at run time.
struct EGLApi
{
  void* Library = nullptr;
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC QueryDevices = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
};

// OSMesa entry points, fetched from libOSMesa.so.8 at run time.
struct OSMesaApi
{
  void* Library = nullptr;
  OSMesaContext (*CreateContextAttribs)(const int*, OSMesaContext) = nullptr;
  GLboolean (*MakeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void (*DestroyContext)(OSMesaContext) = nullptr;
  OSMESAproc (*GetProcAddress)(const char*) = nullptr;
};

template <typename F>
bool Resolve(void* library, const char* name, F& out)
{
  out = reinterpret_cast<F>(dlsym(library, name));
  return out != nullptr;
}

EGLApi& GetEGL(std::string& why)
{
  static EGLApi api;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    api.Library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!api.Library)
    {
      failure = std::string("cannot open libEGL.so.1 (install libegl1 and libegl-mesa0): ") + dlerror();
      return;
    }
    bool ok = Resolve(api.Library, "eglGetProcAddress", api.GetProcAddress) &&
      Resolve(api.Library, "eglInitialize", api.Initialize) &&
      Resolve(api.Library, "eglTerminate", api.Terminate) &&
      Resolve(api.Library, "eglBindAPI", api.BindAPI) &&
      Resolve(api.Library, "eglCreateContext", api.CreateContext) &&
      Resolve(api.Library, "eglDestroyContext", api.DestroyContext) &&
      Resolve(api.Library, "eglMakeCurrent", api.MakeCurrent) &&
      Resolve(api.Library, "eglGetError", api.GetError) &&
      Resolve(api.Library, "eglQueryString", api.QueryString);
    if (ok)
    {
      api.GetPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        api.GetProcAddress("eglGetPlatformDisplayEXT"));
      api.QueryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(api.GetProcAddress("eglQueryDevicesEXT"));
    }
    if (!ok || !api.GetPlatformDisplay)
    {
      failure = "libEGL.so.1 lacks EGL 1.4 entry points or eglGetPlatformDisplayEXT";
      api.Library = nullptr;
    }
  });
  why = failure;
  return api;
}

OSMesaApi& GetOSMesa(std::string& why)
{
  static OSMesaApi api;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    api.Library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!api.Library)
    {
      failure = std::string("cannot open libOSMesa.so.8 (install libosmesa6): ") + dlerror();
      return;
    }
    if (!(Resolve(api.Library, "OSMesaCreateContextAttribs", api.CreateContextAttribs) &&
          Resolve(api.Library, "OSMesaMakeCurrent", api.MakeCurrent) &&
          Resolve(api.Library, "OSMesaDestroyContext", api.DestroyContext) &&
          Resolve(api.Library, "OSMesaGetProcAddress", api.GetProcAddress)))
    {
      failure = "libOSMesa.so.8 lacks OSMesaCreateContextAttribs (needs Mesa 17 or newer)";
      api.Library = nullptr;
    }
  });
  why = failure;
  return api;
}

// The GL loader's entry points are process-wide: remember which kind they were loaded for.
std::mutex LoaderMutex;
HeadlessKind LoadedFor = HeadlessKind::None;
std::vector<unsigned char> OSMesaBuffer(4); // 1x1 RGBA: OSMesa needs a colour buffer to bind

GLADapiproc EGLLoad(const char* name)
{
  std::string why;
  return reinterpret_cast<GLADapiproc>(GetEGL(why).GetProcAddress(name));
}

GLADapiproc OSMesaLoad(const char* name)
{
  std::string why;
  return reinterpret_cast<GLADapiproc>(GetOSMesa(why).GetProcAddress(name));
}

// Load GL for the current context and check that it really is 4.3+ core with compute shaders.
bool LoadAndCheck(HeadlessKind kind, HeadlessContext& out, std::string& why)
{
  int version = 0;
  {
    std::lock_guard<std::mutex> lock(LoaderMutex);
    version = kind == HeadlessKind::OSMesa ? gladLoadGL(OSMesaLoad) : gladLoadGL(EGLLoad);
    LoadedFor = kind;
  }
  if (version == 0 || !glGetString)
  {
    why = "the GL loader found no GL entry points";
    return false;
  }
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 43 || !glDispatchCompute)
  {
    std::ostringstream s;
    s << "the context is GL " << GLAD_VERSION_MAJOR(version) << "." << GLAD_VERSION_MINOR(version)
      << ", compute shaders need 4.3";
    why = s.str();
    return false;
  }
  out.Renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  out.Version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  GLint64 maxBlock = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
  out.MaxStorageBlockSize = static_cast<long long>(maxBlock);
  out.AtomicFloat = GLAD_GL_NV_shader_atomic_float != 0;
  return true;
}

const EGLint* ContextAttribs(int minor)
{
  static EGLint attribs45[] = { EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  static EGLint attribs43[] = { EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 3,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  return minor == 5 ? attribs45 : attribs43;
}

// Initialize `display`, make a 4.5 (else 4.3) core context current without a surface.
bool TryEGLDisplay(EGLApi& egl, EGLDisplay display, HeadlessKind kind, HeadlessContext& out,
  std::string& why)
{
  std::ostringstream s;
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !egl.Initialize(display, &major, &minor))
  {
    s << "no display (EGL error 0x" << std::hex << egl.GetError() << ")";
    why = s.str();
    return false;
  }
  const char* extensions = egl.QueryString(display, EGL_EXTENSIONS);
  if (!extensions || !std::strstr(extensions, "EGL_KHR_surfaceless_context") ||
    !std::strstr(extensions, "EGL_KHR_no_config_context"))
  {
    why = "display lacks EGL_KHR_surfaceless_context or EGL_KHR_no_config_context";
    egl.Terminate(display);
    return false;
  }
  if (!egl.BindAPI(EGL_OPENGL_API))
  {
    why = "eglBindAPI(EGL_OPENGL_API) failed";
    egl.Terminate(display);
    return false;
  }
  EGLContext context = EGL_NO_CONTEXT;
  for (int glMinor : { 5, 3 })
  {
    context = egl.CreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ContextAttribs(glMinor));
    if (context != EGL_NO_CONTEXT)
    {
      break;
    }
  }
  if (context == EGL_NO_CONTEXT)
  {
    s << "eglCreateContext for GL 4.5/4.3 core failed (EGL error 0x" << std::hex << egl.GetError()
      << ")";
    why = s.str();
    egl.Terminate(display);
    return false;
  }
  if (!egl.MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
  {
    s << "eglMakeCurrent failed (EGL error 0x" << std::hex << egl.GetError() << ")";
    why = s.str();
    egl.DestroyContext(display, context);
    egl.Terminate(display);
    return false;
  }
  out.Display = display;
  out.Context = context;
  out.Kind = kind;
  if (!LoadAndCheck(kind, out, why))
  {
    DestroyHeadlessContext(out);
    return false;
  }
  return true;
}

bool TryEGLSurfaceless(HeadlessContext& out, std::string& why)
{
  EGLApi& egl = GetEGL(why);
  if (!egl.Library)
  {
    return false;
  }
  EGLDisplay display =
    egl.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  return TryEGLDisplay(egl, display, HeadlessKind::EGLSurfaceless, out, why);
}

bool TryEGLDevice(HeadlessContext& out, std::string& why)
{
  EGLApi& egl = GetEGL(why);
  if (!egl.Library)
  {
    return false;
  }
  if (!egl.QueryDevices)
  {
    why = "libEGL lacks eglQueryDevicesEXT";
    return false;
  }
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (!egl.QueryDevices(16, devices, &count) || count == 0)
  {
    why = "no EGL devices";
    return false;
  }
  std::string last;
  for (EGLint i = 0; i < count; ++i)
  {
    EGLDisplay display = egl.GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (TryEGLDisplay(egl, display, HeadlessKind::EGLDevice, out, last))
    {
      return true;
    }
  }
  why = "no EGL device gave a context (last: " + last + ")";
  return false;
}

bool TryOSMesa(HeadlessContext& out, std::string& why)
{
  OSMesaApi& osmesa = GetOSMesa(why);
  if (!osmesa.Library)
  {
    return false;
  }
  OSMesaContext context = nullptr;
  for (int glMinor : { 5, 3 })
  {
    const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS,
      0, OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
      OSMESA_CONTEXT_MINOR_VERSION, glMinor, 0 };
    context = osmesa.CreateContextAttribs(attribs, nullptr);
    if (context)
    {
      break;
    }
  }
  if (!context)
  {
    why = "OSMesaCreateContextAttribs for GL 4.5/4.3 core failed";
    return false;
  }
  if (!osmesa.MakeCurrent(context, OSMesaBuffer.data(), GL_UNSIGNED_BYTE, 1, 1))
  {
    why = "OSMesaMakeCurrent failed";
    osmesa.DestroyContext(context);
    return false;
  }
  out.Context = context;
  out.Kind = HeadlessKind::OSMesa;
  if (!LoadAndCheck(HeadlessKind::OSMesa, out, why))
  {
    DestroyHeadlessContext(out);
    return false;
  }
  return true;
}

} // namespace

const char* HeadlessKindName(HeadlessKind kind)
{
  switch (kind)
  {
    case HeadlessKind::EGLSurfaceless:
      return "EGL surfaceless";
    case HeadlessKind::EGLDevice:
      return "EGL device";
    case HeadlessKind::OSMesa:
      return "OSMesa";
    default:
      return "none";
  }
}

HeadlessContext CreateHeadlessContext(bool wantEGL, bool wantOSMesa)
{
  HeadlessContext out;
  std::string why;
  if (wantEGL)
  {
    if (TryEGLSurfaceless(out, why))
    {
      return out;
    }
    out.Failures += "EGL surfaceless: " + why + "\n";
    if (TryEGLDevice(out, why))
    {
      return out;
    }
    out.Failures += "EGL device: " + why + "\n";
  }
  if (wantOSMesa)
  {
    if (TryOSMesa(out, why))
    {
      return out;
    }
    out.Failures += "OSMesa: " + why + "\n";
  }
  out.Kind = HeadlessKind::None;
  return out;
}

void DestroyHeadlessContext(HeadlessContext& context)
{
  std::string why;
  if (context.Kind == HeadlessKind::OSMesa)
  {
    OSMesaApi& osmesa = GetOSMesa(why);
    osmesa.MakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    osmesa.DestroyContext(static_cast<OSMesaContext>(context.Context));
  }
  else if (context.Kind != HeadlessKind::None)
  {
    EGLApi& egl = GetEGL(why);
    egl.MakeCurrent(context.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl.DestroyContext(context.Display, context.Context);
    // The display is left initialized: EGL displays are per process and may be shared.
  }
  context.Kind = HeadlessKind::None;
  context.Context = nullptr;
  context.Display = nullptr;
}

void EnsureGLLoaded(HeadlessKind kind)
{
  // EGL and GLX entry points are the same glvnd dispatch stubs; OSMesa's are its own.
  const bool wantOSMesa = kind == HeadlessKind::OSMesa;
  std::lock_guard<std::mutex> lock(LoaderMutex);
  const bool haveOSMesa = LoadedFor == HeadlessKind::OSMesa;
  if (LoadedFor != HeadlessKind::None && wantOSMesa == haveOSMesa)
  {
    return;
  }
  if (wantOSMesa)
  {
    gladLoadGL(OSMesaLoad);
  }
  else
  {
    gladLoadGL(EGLLoad);
  }
  LoadedFor = kind;
}

}
