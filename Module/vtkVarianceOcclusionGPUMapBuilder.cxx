// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionGPUMapBuilder.h"

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionOpenGL.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedShortArray.h"
#include "vtkWeakPointer.h"

#include "vtkVarianceOcclusionMapPassFS.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionGPUMapBuilder);

//------------------------------------------------------------------------------
unsigned int vtkVarianceOcclusionGPUMapBuilder::GetLevelInternalFormat(int components, bool half)
{
  return components == 4 ? (half ? GL_RGBA16F : GL_RGBA32F) : (half ? GL_RG16F : GL_RG32F);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionGPUMapBuilder::SetLevelTextureLayout(
  vtkTextureObject* texture, int components, bool half)
{
  texture->SetInternalFormat(GetLevelInternalFormat(components, half));
  texture->SetFormat(components == 4 ? GL_RGBA : GL_RG);
  texture->SetDataType(half ? GL_HALF_FLOAT : GL_FLOAT);
  texture->SetWrapS(vtkTextureObject::ClampToBorder);
  texture->SetWrapT(vtkTextureObject::ClampToBorder);
  texture->SetWrapR(vtkTextureObject::ClampToBorder);
  texture->SetBorderColor(0.0f, 0.0f, 0.0f, 0.0f);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
}

namespace
{
/// Dimensions after one halving, as in vtkVarianceOcclusionMap.
int HalvedSize(int n)
{
  return (n - 1) / 2 + 1;
}

double VoxelsOf(const int dims[3])
{
  return static_cast<double>(dims[0]) * dims[1] * dims[2];
}

/// A float texture of the working set, kept between builds.
struct WorkingTexture
{
  vtkSmartPointer<vtkTextureObject> Texture;
  int Dims[3];
  int Components;
};

/// The CPU map's float normaliser of 8- and 16-bit integers: its scale is
/// rounded down until the largest value gives at most 1.
float RoundedScale(double scale)
{
  float rounded = static_cast<float>(scale);
  const float span = scale > 0.0 ? static_cast<float>(1.0 / scale) : 0.0f;
  while (span * rounded > 1.0f)
  {
    rounded = std::nextafter(rounded, 0.0f);
  }
  return rounded;
}

/// The CPU map's double normaliser of wider types, NaN and -Inf giving 0 and
/// +Inf 1. The tests come first: an ordered comparison with NaN would raise
/// the invalid-operation exception that VTK's test drivers trap.
float NormalizeWide(double value, double shift, double scale)
{
  if (!std::isfinite(value))
  {
    return std::isinf(value) && value > 0.0 ? 1.0f : 0.0f;
  }
  return static_cast<float>(std::min(1.0, std::max(0.0, (value - shift) * scale)));
}

/// Component @a component of raw AOS scalars into floats: 8- and 16-bit
/// integers as they are (exact in float), wider types normalised.
template <typename T>
bool ConvertScalars(
  const T* data, int stride, int component, vtkIdType count, double shift, double scale, float* out)
{
  constexpr bool small = std::is_integral<T>::value && sizeof(T) <= 2;
  vtkSMPTools::For(0, count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const T value = data[i * stride + component];
        out[i] = small ? static_cast<float>(value)
                       : NormalizeWide(static_cast<double>(value), shift, scale);
      }
    });
  return small;
}
} // namespace

class vtkVarianceOcclusionGPUMapBuilder::vtkInternals
{
public:
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Scalars;
  int ScalarDims[3] = { 0, 0, 0 };
  float TexelShift = 0.0f; // normalised = (texel - shift) * scale
  float TexelScale = 1.0f;
  std::vector<float> ScalarValues;
  std::vector<vtkSmartPointer<vtkTextureObject>> Levels;
  std::vector<WorkingTexture> Working;
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  int BuiltLevels = 0;

  /// A working texture of these dimensions other than @a avoid (the pass's
  /// source), allocated on first use.
  vtkTextureObject* Acquire(vtkOpenGLRenderWindow* window, const int dims[3], int components,
    const vtkTextureObject* avoid);
  /// One pass into every z-slice of @a target (and @a copy, when given),
  /// @a target rounded to float16 values when @a roundToHalf.
  bool RunPass(vtkOpenGLRenderWindow* window, vtkTextureObject* source, bool sourceIsScalars,
    float shift, float scale, bool halving, int axis, const std::vector<float>& kernel,
    vtkTextureObject* target, vtkTextureObject* copy, bool roundToHalf, std::string& error);
  void Release(vtkWindow* window);
};

//------------------------------------------------------------------------------
vtkTextureObject* vtkVarianceOcclusionGPUMapBuilder::vtkInternals::Acquire(
  vtkOpenGLRenderWindow* window, const int dims[3], int components, const vtkTextureObject* avoid)
{
  for (WorkingTexture& working : this->Working)
  {
    if (working.Texture != avoid && std::equal(dims, dims + 3, working.Dims) &&
      working.Components == components && working.Texture->GetHandle() != 0)
    {
      return working.Texture;
    }
  }
  WorkingTexture created;
  created.Texture = vtkSmartPointer<vtkTextureObject>::New();
  created.Texture->SetContext(window);
  created.Texture->SetInternalFormat(components == 4 ? GL_RGBA32F : GL_RG32F);
  created.Texture->SetFormat(components == 4 ? GL_RGBA : GL_RG);
  created.Texture->SetDataType(GL_FLOAT);
  if (!created.Texture->Create3DFromRaw(dims[0], dims[1], dims[2], components, VTK_FLOAT, nullptr))
  {
    return nullptr;
  }
  std::copy_n(dims, 3, created.Dims);
  created.Components = components;
  this->Working.push_back(created);
  return created.Texture;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionGPUMapBuilder::vtkInternals::RunPass(vtkOpenGLRenderWindow* window,
  vtkTextureObject* source, bool sourceIsScalars, float shift, float scale, bool halving, int axis,
  const std::vector<float>& kernel, vtkTextureObject* target, vtkTextureObject* copy,
  bool roundToHalf, std::string& error)
{
  if (!this->Quad)
  {
    std::string code = vtkVarianceOcclusionMapPassFS;
    const std::string tag = "VO_MAXIMUM_TAPS";
    code.replace(code.find(tag), tag.size(), std::to_string(MaximumTaps));
    this->Quad.reset(new vtkOpenGLQuadHelper(window, nullptr, code.c_str(), nullptr));
  }
  vtkShaderProgram* program = this->Quad->Program;
  if (!program || !window->GetShaderCache()->ReadyShaderProgram(program))
  {
    error = "the map's shader did not compile";
    return false;
  }
  source->Activate();
  program->SetUniformi("source", source->GetTextureUnit());
  program->SetUniformi("sourceIsScalars", sourceIsScalars ? 1 : 0);
  program->SetUniformf("scalarShift", shift);
  program->SetUniformf("scalarScale", scale);
  program->SetUniformi("halving", halving ? 1 : 0);
  program->SetUniformi("axis", axis);
  program->SetUniformi("taps", static_cast<int>(kernel.size()));
  program->SetUniform1fv("weights", static_cast<int>(kernel.size()), kernel.data());
  program->SetUniformi("roundToHalf", roundToHalf ? 1 : 0);

  vtkOpenGLFramebufferObject* framebuffer = this->Framebuffer;
  vtkOpenGLState* state = window->GetState();
  const int width = static_cast<int>(target->GetWidth());
  const int height = static_cast<int>(target->GetHeight());
  const int depth = static_cast<int>(target->GetDepth());
  state->vtkglViewport(0, 0, width, height);
  bool complete = true;
  for (int z = 0; z < depth && complete; ++z)
  {
    // The slice is attached directly: VTK 9.1's AddColorAttachment(index,
    // texture, zslice) left every slice of a 3-D texture unwritten here
    // (Mesa llvmpipe), with a complete framebuffer and no GL error.
    glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, target->GetHandle(), 0, z);
    if (copy)
    {
      glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, copy->GetHandle(), 0, z);
    }
    framebuffer->ActivateDrawBuffers(copy ? 2 : 1);
    if (z == 0)
    {
      const char* description = nullptr;
      if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, description))
      {
        error = std::string("the framebuffer is incomplete (") +
          (description ? description : "unknown") + ")";
        complete = false;
        break;
      }
    }
    program->SetUniformi("slice", z);
    this->Quad->Render();
  }
  glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0, 0, 0);
  if (copy)
  {
    glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, 0, 0, 0);
  }
  source->Deactivate();
  return complete;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionGPUMapBuilder::vtkInternals::Release(vtkWindow* window)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    this->Quad.reset();
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Framebuffer = nullptr;
  }
  for (auto& texture : this->Levels)
  {
    texture->ReleaseGraphicsResources(window);
  }
  this->Levels.clear();
  for (WorkingTexture& working : this->Working)
  {
    working.Texture->ReleaseGraphicsResources(window);
  }
  this->Working.clear();
  if (this->Scalars)
  {
    this->Scalars->ReleaseGraphicsResources(window);
    this->Scalars = nullptr;
  }
  std::fill_n(this->ScalarDims, 3, 0);
  this->BuiltLevels = 0;
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionGPUMapBuilder::vtkVarianceOcclusionGPUMapBuilder()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionGPUMapBuilder::~vtkVarianceOcclusionGPUMapBuilder()
{
  if (this->Internals->Window)
  {
    this->ReleaseGraphicsResources(this->Internals->Window);
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionGPUMapBuilder::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Release(window);
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionGPUMapBuilder::GetNumberOfLevels()
{
  return this->Internals->BuiltLevels;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkVarianceOcclusionGPUMapBuilder::GetLevelTexture(int level)
{
  if (level < 0 || level >= this->Internals->BuiltLevels)
  {
    return nullptr;
  }
  return this->Internals->Levels[level];
}

//------------------------------------------------------------------------------
size_t vtkVarianceOcclusionGPUMapBuilder::GetTextureMemorySize()
{
  vtkInternals& in = *this->Internals;
  const int levelBytes = (this->FourMoments ? 4 : 2) * (this->HalfFloats ? 2 : 4);
  double bytes = VoxelsOf(in.ScalarDims) * sizeof(float);
  for (const auto& texture : in.Levels)
  {
    bytes += static_cast<double>(texture->GetWidth()) * texture->GetHeight() * texture->GetDepth() *
      levelBytes;
  }
  for (const WorkingTexture& working : in.Working)
  {
    bytes += VoxelsOf(working.Dims) * working.Components * sizeof(float);
  }
  return static_cast<size_t>(bytes);
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionGPUMapBuilder::CanBuild(vtkOpenGLRenderWindow* window,
  vtkVarianceOcclusionMap* map, vtkImageData* input, std::string& reason)
{
  std::ostringstream why;
  const int levels = map ? map->GetNumberOfPlannedLevels() : 0;
  if (!window || levels == 0 || !input)
  {
    reason = "no render window, no input or no planned map";
    return false;
  }
  const int maximumSize = vtkTextureObject::GetMaximumTextureSize3D(window);
  GLint viewport[2] = { 0, 0 };
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  const int components = map->GetNumberOfMoments();
  const bool half = map->GetStorageType() == vtkVarianceOcclusionMap::Float16;
  // The scalars' texture, at the input's size, is the largest; the first
  // halving of a quarter-resolution map adds a working texture of half that.
  int inputDims[3];
  input->GetDimensions(inputDims);
  const int halvedDims[3] = { HalvedSize(inputDims[0]), HalvedSize(inputDims[1]),
    HalvedSize(inputDims[2]) };
  double needed = VoxelsOf(inputDims) * sizeof(float);
  if (map->GetStartLevel() == vtkVarianceOcclusionMap::QuarterResolution)
  {
    needed += VoxelsOf(halvedDims) * components * sizeof(float);
  }
  for (int level = -1; level < levels; ++level)
  {
    int d[3];
    if (level < 0)
    {
      std::copy_n(inputDims, 3, d);
    }
    else
    {
      map->GetLevelDimensions(level, d);
    }
    const int largest = std::max({ d[0], d[1], d[2] });
    if ((maximumSize > 0 && largest > maximumSize) || d[0] > viewport[0] || d[1] > viewport[1])
    {
      if (level < 0)
      {
        why << "the input";
      }
      else
      {
        why << "level " << level;
      }
      why << " is " << d[0] << " x " << d[1] << " x " << d[2]
          << ", beyond this GL's 3-D texture limit of " << maximumSize << " or its viewport of "
          << viewport[0] << " x " << viewport[1];
      reason = why.str();
      return false;
    }
    if (level < 0)
    {
      continue; // the scalars: one channel, counted above, and no kernels
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      const int taps = map->GetLevelKernel(level, axis, nullptr, 0);
      if (taps > MaximumTaps)
      {
        why << "level " << level << "'s kernel along axis " << axis << " has " << taps
            << " taps, more than the " << MaximumTaps << " a pass takes";
        reason = why.str();
        return false;
      }
    }
    // The level, and two working textures of its size.
    needed += VoxelsOf(d) * components * ((half ? 2.0 : 4.0) + 2.0 * 4.0);
  }
  needed -= static_cast<double>(this->GetTextureMemorySize()); // reused on a rebuild
  const double availableKiB = vtkVarianceOcclusionOpenGL::FreeMemoryKiB();
  if (availableKiB >= 0.0 && needed > availableKiB * 1024.0)
  {
    why << "the map needs about " << needed / (1024.0 * 1024.0) << " MiB more GPU memory, "
        << availableKiB / 1024.0 << " MiB are free";
    reason = why.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionGPUMapBuilder::Build(
  vtkOpenGLRenderWindow* window, vtkVarianceOcclusionMap* map, vtkImageData* input)
{
  vtkInternals& in = *this->Internals;
  in.BuiltLevels = 0;
  this->Failure = PlanFailure;
  this->FailureReason = "the map could not be planned";
  if (!window || !map)
  {
    vtkErrorMacro("Build needs a render window and a vtkVarianceOcclusionMap.");
    return false;
  }
  if (in.Window && in.Window != window)
  {
    in.Release(in.Window);
  }
  in.Window = window;
  vtkDataArray* scalars = map->PlanBuild(input);
  if (!scalars)
  {
    return false; // PlanBuild said why
  }
  if (!this->CanBuild(window, map, input, this->FailureReason))
  {
    this->Failure = LimitFailure;
    return false;
  }
  this->Failure = GraphicsFailure;
  vtkOpenGLClearErrorMacro();

  // The scalars, one float channel.
  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType voxels = static_cast<vtkIdType>(VoxelsOf(dims));
  const double shift = map->GetScalarShift(), scale = map->GetScalarScale();
  in.ScalarValues.resize(static_cast<size_t>(voxels));
  bool rawValues = false;
  bool converted = false;
  if (scalars->HasStandardMemoryLayout())
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(
        rawValues = ConvertScalars(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
          scalars->GetNumberOfComponents(), map->GetInputComponent(), voxels, shift, scale,
          in.ScalarValues.data());
        converted = true);
    }
  }
  if (!converted)
  {
    // Any other layout: through doubles, as the CPU map copies it.
    const int component = map->GetInputComponent();
    float* out = in.ScalarValues.data();
    vtkSMPTools::For(0, voxels,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          out[i] = NormalizeWide(scalars->GetComponent(i, component), shift, scale);
        }
      });
  }
  const float shaderShift = rawValues ? static_cast<float>(shift) : 0.0f;
  const float shaderScale = rawValues ? RoundedScale(scale) : 1.0f;
  in.TexelShift = shaderShift;
  in.TexelScale = shaderScale;
  if (!in.Scalars || !std::equal(dims, dims + 3, in.ScalarDims) || in.Scalars->GetHandle() == 0)
  {
    in.Scalars = vtkSmartPointer<vtkTextureObject>::New();
    in.Scalars->SetContext(window);
    in.Scalars->SetInternalFormat(GL_R32F);
    in.Scalars->SetFormat(GL_RED);
    in.Scalars->SetDataType(GL_FLOAT);
    // The passes fetch texels. The composite occlusion volume's build
    // samples it at voxel centres (level 0's lattice and one voxel each
    // way), with the edges clamped as in VTK's volume texture, and nearest:
    // with linear filtering, llvmpipe gave plateau voxels next to the faces
    // a gradient (0.30 off the analytic half-space of
    // TestVarianceOcclusionMapperCompositeVolume).
    in.Scalars->SetWrapS(vtkTextureObject::ClampToEdge);
    in.Scalars->SetWrapT(vtkTextureObject::ClampToEdge);
    in.Scalars->SetWrapR(vtkTextureObject::ClampToEdge);
    if (!in.Scalars->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, nullptr))
    {
      vtkErrorMacro("Could not allocate the scalars' texture.");
      this->FailureReason = "could not allocate the scalars' texture";
      in.Release(window);
      return false;
    }
    std::copy_n(dims, 3, in.ScalarDims);
  }
  in.Scalars->Bind();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage3D(
    GL_TEXTURE_3D, 0, 0, 0, 0, dims[0], dims[1], dims[2], GL_RED, GL_FLOAT, in.ScalarValues.data());
  in.Scalars->Deactivate();

  if (!in.Framebuffer)
  {
    in.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.Framebuffer->SetContext(window);
  }
  const int C = map->GetNumberOfMoments();
  const bool half = map->GetStorageType() == vtkVarianceOcclusionMap::Float16;
  const int levels = map->GetNumberOfPlannedLevels();
  auto passState =
    std::make_unique<vtkVarianceOcclusionOpenGL::ScopedSlicePassState>(window->GetState());
  in.Framebuffer->Bind();

  std::string error;
  bool ok = true;
  in.Levels.resize(levels);
  vtkTextureObject* source = in.Scalars;
  bool fromScalars = true;
  int sourceDims[3] = { dims[0], dims[1], dims[2] };
  const std::vector<float> none;
  for (int level = 0; level < levels && ok; ++level)
  {
    int levelDims[3];
    map->GetLevelDimensions(level, levelDims);
    const int halvings = level == 0 ? map->GetStartLevel() : 1;
    for (int h = 0; h < halvings && ok; ++h)
    {
      const int halved[3] = { HalvedSize(sourceDims[0]), HalvedSize(sourceDims[1]),
        HalvedSize(sourceDims[2]) };
      vtkTextureObject* target = in.Acquire(window, halved, C, source);
      ok = target &&
        in.RunPass(window, source, fromScalars, shaderShift, shaderScale, true, 0, none, target,
          nullptr, false, error);
      source = target;
      fromScalars = false;
      std::copy_n(halved, 3, sourceDims);
    }
    if (ok && !std::equal(sourceDims, sourceDims + 3, levelDims))
    {
      error = "the halvings disagree with the map's plan";
      ok = false;
    }
    for (int axis = 0; axis < 3 && ok; ++axis)
    {
      double weights[MaximumTaps];
      const int taps = map->GetLevelKernel(level, axis, weights, MaximumTaps);
      const std::vector<float> kernel(weights, weights + taps);
      vtkTextureObject* target = nullptr;
      vtkTextureObject* copy = nullptr;
      if (axis < 2)
      {
        target = in.Acquire(window, levelDims, C, source);
      }
      else
      {
        auto& texture = in.Levels[level];
        const unsigned int format = GetLevelInternalFormat(C, half);
        if (!texture || texture->GetHandle() == 0 ||
          static_cast<int>(texture->GetWidth()) != levelDims[0] ||
          static_cast<int>(texture->GetHeight()) != levelDims[1] ||
          static_cast<int>(texture->GetDepth()) != levelDims[2] ||
          texture->GetInternalFormat(VTK_FLOAT, C, false) != format)
        {
          texture = vtkSmartPointer<vtkTextureObject>::New();
          texture->SetContext(window);
          SetLevelTextureLayout(texture, C, half);
          if (!texture->Create3DFromRaw(levelDims[0], levelDims[1], levelDims[2], C,
                half ? VTK_UNSIGNED_SHORT : VTK_FLOAT, nullptr))
          {
            error = "could not allocate level " + std::to_string(level);
            ok = false;
            break;
          }
        }
        target = texture;
        // The next level halves the float values, not their rounding.
        if (half && level + 1 < levels)
        {
          copy = in.Acquire(window, levelDims, C, source);
          ok = copy != nullptr;
        }
      }
      ok = ok && target &&
        in.RunPass(window, source, fromScalars, shaderShift, shaderScale, false, axis, kernel,
          target, copy, half && axis == 2, error);
      source = copy ? copy : target;
      fromScalars = false;
    }
  }
  in.Framebuffer->UnBind();
  passState.reset();
  const GLenum glError = glGetError();
  if (ok && glError != GL_NO_ERROR)
  {
    error = "OpenGL error " + std::to_string(glError) +
      (glError == GL_OUT_OF_MEMORY ? " (out of GPU memory)" : "");
    ok = false;
  }
  vtkOpenGLClearErrorMacro();
  if (!ok)
  {
    vtkErrorMacro("Building the occlusion map on the GPU failed: " << error << ".");
    this->FailureReason = error;
    in.Release(window);
    return false;
  }
  this->Failure = NoFailure;
  this->FailureReason.clear();
  this->FourMoments = C == 4;
  this->HalfFloats = half;
  in.BuiltLevels = levels;
  ++this->NumberOfBuilds;
  return true;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkVarianceOcclusionGPUMapBuilder::GetScalarsTexture()
{
  return this->Internals->BuiltLevels > 0 ? this->Internals->Scalars.Get() : nullptr;
}

//------------------------------------------------------------------------------
float vtkVarianceOcclusionGPUMapBuilder::GetScalarsTexelShift()
{
  return this->Internals->TexelShift;
}

//------------------------------------------------------------------------------
float vtkVarianceOcclusionGPUMapBuilder::GetScalarsTexelScale()
{
  return this->Internals->TexelScale;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> vtkVarianceOcclusionGPUMapBuilder::DownloadLevel(int level)
{
  vtkTextureObject* texture = this->GetLevelTexture(level);
  if (!texture || !this->Internals->Window)
  {
    return nullptr;
  }
  this->Internals->Window->MakeCurrent();
  const int C = this->FourMoments ? 4 : 2;
  const vtkIdType tuples =
    static_cast<vtkIdType>(texture->GetWidth()) * texture->GetHeight() * texture->GetDepth();
  vtkSmartPointer<vtkDataArray> moments;
  if (this->HalfFloats)
  {
    moments = vtkSmartPointer<vtkUnsignedShortArray>::New();
  }
  else
  {
    moments = vtkSmartPointer<vtkFloatArray>::New();
  }
  moments->SetName("Moments");
  moments->SetNumberOfComponents(C);
  moments->SetNumberOfTuples(tuples);
  texture->Bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_3D, 0, C == 4 ? GL_RGBA : GL_RG,
    this->HalfFloats ? GL_HALF_FLOAT : GL_FLOAT, moments->GetVoidPointer(0));
  texture->Deactivate();
  return moments;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionGPUMapBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLevels: " << this->Internals->BuiltLevels << "\n";
  os << indent << "FourMoments: " << this->FourMoments << "\n";
  os << indent << "HalfFloats: " << this->HalfFloats << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
  os << indent << "TextureMemorySize: " << this->GetTextureMemorySize() << "\n";
}
VTK_ABI_NAMESPACE_END
