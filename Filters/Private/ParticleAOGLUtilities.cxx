#include "ParticleAOGLUtilities.h"

#include "ParticleAOComputeVersion.h" // embedded glsl/ParticleAOComputeVersion.glsl
#include "ParticleAOCommon.h"         // embedded glsl/ParticleAOCommon.glsl

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace particleao
{

GLBuffer::GLBuffer(GLBuffer&& other) noexcept
  : Id(std::exchange(other.Id, 0))
  , Size(std::exchange(other.Size, 0))
{
}

GLBuffer& GLBuffer::operator=(GLBuffer&& other) noexcept
{
  if (this != &other)
  {
    this->Release();
    this->Id = std::exchange(other.Id, 0);
    this->Size = std::exchange(other.Size, 0);
  }
  return *this;
}

void GLBuffer::Allocate(std::size_t bytes, const void* data)
{
  bytes = bytes < 4 ? 4 : bytes; // zero-sized buffers cannot be bound
  if (!this->Id)
  {
    glGenBuffers(1, &this->Id);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Id);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_COPY);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  this->Size = bytes;
  CheckGL("allocating a storage buffer (out of GPU memory?)");
}

void GLBuffer::Fill(unsigned int value)
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Id);
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &value);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void GLBuffer::Bind(unsigned int binding) const
{
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, this->Id);
}

void GLBuffer::Read(void* out, std::size_t bytes, std::size_t offset) const
{
  if (bytes == 0)
  {
    return;
  }
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Id);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(offset),
    static_cast<GLsizeiptr>(bytes), out);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  CheckGL("reading a storage buffer back");
}

void GLBuffer::Release()
{
  if (this->Id)
  {
    glDeleteBuffers(1, &this->Id);
    this->Id = 0;
    this->Size = 0;
  }
}

ComputeProgram::~ComputeProgram()
{
  if (this->Id)
  {
    glDeleteProgram(this->Id);
  }
}

void ComputeProgram::Build(const char* name, const std::vector<const char*>& sources,
  unsigned int localSize, const std::string& defines)
{
  if (this->Id)
  {
    return;
  }
  this->Name = name;
  this->LocalSize = localSize;
  std::vector<const char*> all;
  const std::string header =
    "#define PARTICLEAO_LOCAL_SIZE " + std::to_string(localSize) + "u\n" + defines;
  all.push_back(ParticleAOComputeVersion);
  all.push_back(header.c_str());
  all.push_back(ParticleAOCommon);
  all.insert(all.end(), sources.begin(), sources.end());
  GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(shader, static_cast<GLsizei>(all.size()), all.data(), nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
  {
    char log[4096] = { 0 };
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("compiling compute shader ") + name + ":\n" + log);
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  glDeleteShader(shader);
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok)
  {
    char log[4096] = { 0 };
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("linking compute shader ") + name + ":\n" + log);
  }
  this->Id = program;
}

void ComputeProgram::Use() const
{
  glUseProgram(this->Id);
}

GLint ComputeProgram::Uniform(const char* name) const
{
  return glGetUniformLocation(this->Id, name);
}

void ComputeProgram::DispatchLinear(std::size_t count) const
{
  const std::size_t groups = (count + this->LocalSize - 1) / this->LocalSize;
  if (groups == 0)
  {
    return;
  }
  const std::size_t maxX = 65535;
  const std::size_t x = groups < maxX ? groups : maxX;
  const std::size_t y = (groups + x - 1) / x;
  if (y > maxX)
  {
    throw std::runtime_error("dispatch of more than 65535^2 work groups");
  }
  glDispatchCompute(static_cast<GLuint>(x), static_cast<GLuint>(y), 1);
}

double FinishAndNowMs()
{
  glFinish();
  return NowMs();
}

void CheckGL(const char* where)
{
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
  {
    std::ostringstream s;
    s << "OpenGL error 0x" << std::hex << error << " while " << where;
    throw std::runtime_error(s.str());
  }
}

}
