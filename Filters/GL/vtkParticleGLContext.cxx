#include "vtkParticleGLContext.h"

#include "ParticleAOHeadlessGL.h"

#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

vtkStandardNewMacro(vtkParticleGLContext);

// One worker thread owns the context. Run() queues a task and waits for it; the worker makes the
// context on its first task (lazily, so that merely constructing a filter costs nothing).
struct vtkParticleGLContext::Internals
{
  std::mutex Mutex;
  std::condition_variable Wake;
  std::deque<std::function<void()>> Tasks;
  std::thread Worker;
  std::thread::id WorkerId;
  bool Stop = false;
  bool Tried = false;
  particleao::HeadlessContext Context;

  void Loop()
  {
    for (;;)
    {
      std::function<void()> task;
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->Wake.wait(lock, [this] { return this->Stop || !this->Tasks.empty(); });
        if (this->Tasks.empty())
        {
          break; // Stop requested and nothing left to do
        }
        task = std::move(this->Tasks.front());
        this->Tasks.pop_front();
      }
      task();
    }
    particleao::DestroyHeadlessContext(this->Context);
  }

  // Run `work` on the worker and wait; exceptions travel back to the caller.
  void Call(const std::function<void()>& work)
  {
    if (std::this_thread::get_id() == this->WorkerId)
    {
      work();
      return;
    }
    std::mutex doneMutex;
    std::condition_variable doneWake;
    bool done = false;
    std::exception_ptr error;
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      if (!this->Worker.joinable())
      {
        this->Worker = std::thread([this] { this->Loop(); });
        this->WorkerId = this->Worker.get_id();
      }
      this->Tasks.emplace_back([&] {
        try
        {
          work();
        }
        catch (...)
        {
          error = std::current_exception();
        }
        std::lock_guard<std::mutex> doneLock(doneMutex);
        done = true;
        doneWake.notify_one();
      });
    }
    this->Wake.notify_one();
    std::unique_lock<std::mutex> doneLock(doneMutex);
    doneWake.wait(doneLock, [&] { return done; });
    if (error)
    {
      std::rethrow_exception(error);
    }
  }
};

vtkParticleGLContext::vtkParticleGLContext()
  : Impl(new Internals)
{
  if (const char* env = std::getenv("PARTICLEAO_GL"))
  {
    if (!std::strcmp(env, "egl"))
    {
      this->API = EGL;
    }
    else if (!std::strcmp(env, "osmesa"))
    {
      this->API = OSMESA;
    }
    else if (*env && std::strcmp(env, "auto") != 0)
    {
      vtkWarningMacro(
        "PARTICLEAO_GL=" << env << " is not one of egl, osmesa, auto; using auto.");
    }
  }
}

vtkParticleGLContext::~vtkParticleGLContext()
{
  {
    std::lock_guard<std::mutex> lock(this->Impl->Mutex);
    this->Impl->Stop = true;
  }
  this->Impl->Wake.notify_one();
  if (this->Impl->Worker.joinable())
  {
    this->Impl->Worker.join();
  }
}

vtkParticleGLContext* vtkParticleGLContext::GetGlobal()
{
  // Never destroyed: tearing a GL context down during static destruction races the driver's own
  // teardown (Mesa's threads). The OS reclaims it at exit.
  static vtkParticleGLContext* global = vtkParticleGLContext::New();
  return global;
}

bool vtkParticleGLContext::Initialize()
{
  Internals& impl = *this->Impl;
  const int api = this->API;
  impl.Call([&] {
    if (!impl.Tried)
    {
      impl.Tried = true;
      impl.Context = particleao::CreateHeadlessContext(api != OSMESA, api != EGL);
    }
  });
  return impl.Context.Kind != particleao::HeadlessKind::None;
}

bool vtkParticleGLContext::IsAvailable()
{
  return this->Initialize();
}

std::string vtkParticleGLContext::GetAPIName()
{
  return particleao::HeadlessKindName(this->Impl->Context.Kind);
}

std::string vtkParticleGLContext::GetRendererString()
{
  return this->Impl->Context.Renderer;
}

std::string vtkParticleGLContext::GetVersionString()
{
  return this->Impl->Context.Version;
}

std::string vtkParticleGLContext::GetFailureReason()
{
  this->Initialize();
  return this->Impl->Context.Failures;
}

long long vtkParticleGLContext::GetMaxStorageBlockSize()
{
  return this->Initialize() ? this->Impl->Context.MaxStorageBlockSize : 0;
}

bool vtkParticleGLContext::HasAtomicFloat()
{
  return this->Initialize() && this->Impl->Context.AtomicFloat;
}

bool vtkParticleGLContext::Run(const std::function<void()>& work)
{
  if (!this->Initialize())
  {
    return false;
  }
  Internals& impl = *this->Impl;
  impl.Call([&] {
    particleao::EnsureGLLoaded(impl.Context.Kind);
    work();
  });
  return true;
}

void vtkParticleGLContext::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "API: " << (this->API == EGL ? "EGL" : this->API == OSMESA ? "OSMesa" : "Auto")
     << "\n";
  os << indent << "APIName: " << this->GetAPIName() << "\n";
  os << indent << "Renderer: " << this->Impl->Context.Renderer << "\n";
  os << indent << "Version: " << this->Impl->Context.Version << "\n";
}
