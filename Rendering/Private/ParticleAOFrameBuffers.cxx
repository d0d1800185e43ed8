#include "ParticleAOFrameBuffers.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtk_glew.h"

#include <algorithm>


namespace particleao
{

FrameBuffers::FrameBuffers() = default;
FrameBuffers::~FrameBuffers() = default;

namespace
{
void AllocateFloat(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int w, int h,
  unsigned int internalFormat, unsigned int format, int components, int vtkType)
{
  texture->SetContext(window);
  texture->SetInternalFormat(internalFormat);
  texture->SetFormat(format);
  texture->SetDataType(vtkType == VTK_FLOAT ? GL_FLOAT : GL_UNSIGNED_BYTE);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->Allocate2D(w, h, components, vtkType);
}
}

namespace
{
// What an off-screen pass changes in VTK's state, restored when it goes out of scope.
struct SavedState
{
  explicit SavedState(vtkOpenGLState* state)
    : Viewport(state)
    , Scissor(state)
    , ClearColour(state)
    , Blend(state, GL_BLEND)
    , DepthTest(state, GL_DEPTH_TEST)
    , ScissorTest(state, GL_SCISSOR_TEST)
    , DepthMask(state)
    , BlendFunc(state)
  {
  }
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglScissor Scissor;
  vtkOpenGLState::ScopedglClearColor ClearColour;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable ScissorTest;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
};
}

namespace
{
// A full-screen pass into one texture: `fbo` bound with `target` as its only colour attachment,
// the viewport its size, no scissor, no depth test (the caller's SavedState restores them).
void BeginQuadPass(
  vtkOpenGLState* state, vtkOpenGLFramebufferObject* fbo, vtkTextureObject* target)
{
  fbo->SaveCurrentBindingsAndBuffers();
  fbo->Bind();
  fbo->AddColorAttachment(0, target);
  fbo->ActivateDrawBuffers(1);
  fbo->StartNonOrtho(static_cast<int>(target->GetWidth()), static_cast<int>(target->GetHeight()));
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_DEPTH_TEST);
}

void EndQuadPass(vtkOpenGLFramebufferObject* fbo)
{
  fbo->UnBind();
  fbo->RestorePreviousBindingsAndBuffers();
}
}

void FrameBuffers::Resize(vtkOpenGLRenderWindow* window, int width, int height)
{
  if (width == this->Size[0] && height == this->Size[1] && this->AO->GetHandle())
  {
    return;
  }
  AllocateFloat(this->Colour, window, width, height, GL_RGBA8, GL_RGBA, 4, VTK_UNSIGNED_CHAR);
  // xyz the normal, w the point id + 1 (exact in float32 below 2^24: the surface cache's key).
  AllocateFloat(this->Normals, window, width, height, GL_RGBA32F, GL_RGBA, 4, VTK_FLOAT);
  AllocateFloat(this->AO, window, width, height, GL_RGBA32F, GL_RGBA, 4, VTK_FLOAT);
  AllocateFloat(
    this->Sparse, window, (width + 1) / 2, (height + 1) / 2, GL_RGBA32F, GL_RGBA, 4, VTK_FLOAT);
  this->SparseEstimate->SetContext(window);
  this->Depth->SetContext(window);
  this->Depth->AllocateDepth(width, height, vtkTextureObject::Float32);
  this->GBuffer->SetContext(window);
  this->Estimate->SetContext(window);
  this->Size[0] = width;
  this->Size[1] = height;
}

void FrameBuffers::RenderGBuffer(vtkOpenGLRenderWindow* window, const std::function<void()>& draw)
{
  vtkOpenGLState* state = window->GetState();
  const SavedState saved(state);
  this->GBuffer->SaveCurrentBindingsAndBuffers();
  this->GBuffer->Bind();
  this->GBuffer->AddColorAttachment(0, this->Colour);
  this->GBuffer->AddColorAttachment(1, this->Normals);
  this->GBuffer->AddDepthAttachment(this->Depth);
  this->GBuffer->ActivateDrawBuffers(2);
  this->GBuffer->StartNonOrtho(this->Size[0], this->Size[1]);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  state->vtkglClearDepth(1.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw();
  this->GBuffer->UnBind();
  this->GBuffer->RestorePreviousBindingsAndBuffers();
}

void FrameBuffers::BindGBufferTextures(
  vtkShaderProgram* program, const char* depth, const char* normals)
{
  this->Depth->Activate();
  this->Normals->Activate();
  program->SetUniformi(depth, this->Depth->GetTextureUnit());
  program->SetUniformi(normals, this->Normals->GetTextureUnit());
}

void FrameBuffers::UnbindGBufferTextures()
{
  this->Normals->Deactivate();
  this->Depth->Deactivate();
}

void FrameBuffers::DrawEstimate(
  vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad, bool clear, bool accumulate)
{
  vtkOpenGLState* state = window->GetState();
  const SavedState saved(state);
  BeginQuadPass(state, this->Estimate, this->AO);
  if (clear)
  {
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  if (accumulate)
  {
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  }
  else
  {
    state->vtkglDisable(GL_BLEND);
  }
  quad->Render();
  EndQuadPass(this->Estimate);
}

void FrameBuffers::DrawSparseEstimate(vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad)
{
  vtkOpenGLState* state = window->GetState();
  const SavedState saved(state);
  BeginQuadPass(state, this->SparseEstimate, this->Sparse);
  state->vtkglDisable(GL_BLEND);
  state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  quad->Render();
  EndQuadPass(this->SparseEstimate);
}

void FrameBuffers::DrawPacked(vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad,
  unsigned int count, const std::function<void(unsigned int, unsigned int)>& before)
{
  vtkOpenGLState* state = window->GetState();
  const SavedState saved(state);
  BeginQuadPass(state, this->SparseEstimate, this->Sparse);
  state->vtkglDisable(GL_BLEND);
  glBindImageTexture(0, this->AO->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  const unsigned int width = this->Sparse->GetWidth();
  const unsigned int chunk = width * this->Sparse->GetHeight();
  for (unsigned int offset = 0; offset < count; offset += chunk)
  {
    const unsigned int rows = (std::min(chunk, count - offset) + width - 1) / width;
    state->vtkglViewport(0, 0, static_cast<int>(width), static_cast<int>(rows));
    before(offset, width);
    quad->Render();
  }
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  // The AO texture is read next by texel fetches (the composite, the impostors' shading).
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  EndQuadPass(this->SparseEstimate);
}

void FrameBuffers::BindSparseTexture(vtkShaderProgram* program, const char* name)
{
  this->Sparse->Activate();
  program->SetUniformi(name, this->Sparse->GetTextureUnit());
}

void FrameBuffers::UnbindSparseTexture()
{
  this->Sparse->Deactivate();
}

void FrameBuffers::Composite(
  vtkOpenGLRenderWindow* window, vtkOpenGLQuadHelper* quad, const int origin[2], bool aoOnly)
{
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglDepthFunc(GL_LEQUAL);
  vtkShaderProgram* program = quad->Program;
  vtkTextureObject* textures[3] = { this->Colour, this->Depth, this->AO };
  const char* names[3] = { "uColour", "uDepth", "uAO" };
  for (int i = 0; i < 3; ++i)
  {
    textures[i]->Activate();
    program->SetUniformi(names[i], textures[i]->GetTextureUnit());
  }
  program->SetUniform2i("uOrigin", origin);
  program->SetUniformi("uAOOnly", aoOnly ? 1 : 0);
  quad->Render();
  for (vtkTextureObject* t : textures)
  {
    t->Deactivate();
  }
}

void FrameBuffers::ActivateAOTexture()
{
  this->AO->Activate();
}

void FrameBuffers::DeactivateAOTexture()
{
  this->AO->Deactivate();
}

int FrameBuffers::AOTextureUnit()
{
  return this->AO->GetTextureUnit();
}

std::vector<float> FrameBuffers::ReadAOTexture(vtkOpenGLRenderWindow* window, int size[2])
{
  size[0] = this->Size[0];
  size[1] = this->Size[1];
  std::vector<float> out(std::size_t(4) * size[0] * size[1]);
  this->Estimate->SaveCurrentBindingsAndBuffers();
  this->Estimate->Bind();
  this->Estimate->AddColorAttachment(0, this->AO);
  this->Estimate->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, size[0], size[1], GL_RGBA, GL_FLOAT, out.data());
  this->Estimate->UnBind();
  this->Estimate->RestorePreviousBindingsAndBuffers();
  (void)window;
  return out;
}

std::size_t FrameBuffers::GPUBytes() const
{
  return std::size_t(40) * this->Size[0] * this->Size[1] +
    std::size_t(16) * ((this->Size[0] + 1) / 2) * ((this->Size[1] + 1) / 2);
}

void FrameBuffers::Release(vtkWindow* window)
{
  for (vtkTextureObject* t : { this->Colour.Get(), this->Normals.Get(),
         this->Depth.Get(), this->AO.Get(), this->Sparse.Get() })
  {
    t->ReleaseGraphicsResources(window);
  }
  this->GBuffer->ReleaseGraphicsResources(window);
  this->Estimate->ReleaseGraphicsResources(window);
  this->SparseEstimate->ReleaseGraphicsResources(window);
  this->Size[0] = this->Size[1] = 0;
}

}
