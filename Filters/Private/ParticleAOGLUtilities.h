/**
 * @file ParticleAOGLUtilities.h
 * @brief RAII GL buffers and compute programs for ParticleAO's kernels.
 *
 * Include only from kernel .cxx files: it brings in the glad loader's header, which must never
 * meet VTK's GL headers in one translation unit. Errors throw std::runtime_error with the GL
 * message; the VTK classes turn them into vtkErrorMacro.
 */
#ifndef ParticleAOGLUtilities_h
#define ParticleAOGLUtilities_h

#include "ParticleAOTimer.h" // For NowMs()

#include <glad/gl.h>

#include <cstddef>
#include <string>
#include <vector>

namespace particleao
{

/// A shader storage buffer that deletes itself. Sizes are bytes.
class GLBuffer
{
public:
  GLBuffer() = default;
  ~GLBuffer() { this->Release(); }
  GLBuffer(const GLBuffer&) = delete;
  GLBuffer& operator=(const GLBuffer&) = delete;
  GLBuffer(GLBuffer&& other) noexcept;
  GLBuffer& operator=(GLBuffer&& other) noexcept;

  /// (Re)allocate `bytes` (at least 4) with optional initial data; keeps the name if it fits.
  void Allocate(std::size_t bytes, const void* data = nullptr);
  /// Set every 32-bit word to `value` (glClearBufferData).
  void Fill(unsigned int value);
  void Bind(unsigned int binding) const;
  /// Read `bytes` from `offset` into `out`.
  void Read(void* out, std::size_t bytes, std::size_t offset = 0) const;
  template <typename T>
  std::vector<T> ReadAll() const
  {
    std::vector<T> out(this->Size / sizeof(T));
    this->Read(out.data(), out.size() * sizeof(T));
    return out;
  }
  void Release();
  GLuint Name() const { return this->Id; }
  std::size_t Bytes() const { return this->Size; }

private:
  GLuint Id = 0;
  std::size_t Size = 0;
};

/// A compute program built from embedded GLSL sources (concatenated after a #version line).
class ComputeProgram
{
public:
  ComputeProgram() = default;
  ~ComputeProgram();
  ComputeProgram(const ComputeProgram&) = delete;
  ComputeProgram& operator=(const ComputeProgram&) = delete;

  /// Compile once; `name` appears in error messages. The work-group size `localSize` reaches the
  /// shader as PARTICLEAO_LOCAL_SIZE; `defines` go after the version line.
  void Build(const char* name, const std::vector<const char*>& sources, unsigned int localSize,
    const std::string& defines = std::string());
  bool IsBuilt() const { return this->Id != 0; }
  void Use() const;
  GLint Uniform(const char* name) const;
  /// Dispatch enough work groups for `count` invocations. Groups beyond 65,535 spill into y (the
  /// GL minimum per dimension); shaders compute their linear index with ParticleAOLinearIndex()
  /// from ParticleAOCommon.glsl and compare it with their count.
  void DispatchLinear(std::size_t count) const;

private:
  GLuint Id = 0;
  unsigned int LocalSize = 1;
  std::string Name;
};

/// glFinish(), then the time; for stage timings that include the GPU work.
double FinishAndNowMs();

/// Throw if glGetError() reports an error, naming `where`.
void CheckGL(const char* where);

}

#endif
