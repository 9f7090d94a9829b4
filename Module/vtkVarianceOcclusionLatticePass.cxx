// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionLatticePass.h"

#include "vtkVarianceOcclusionFrameUniforms.h"
#include "vtkVarianceOcclusionOpenGL.h"
#include "vtkVarianceOcclusionPass.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkVarianceOcclusionAmbient.h"
#include "vtkVarianceOcclusionBounds.h"
#include "vtkVarianceOcclusionCones.h"
#include "vtkVarianceOcclusionCuts.h"
#include "vtkVarianceOcclusionDistributed.h"
#include "vtkVarianceOcclusionFields.h"
#include "vtkVarianceOcclusionLatticeFields.h"
#include "vtkVarianceOcclusionShadows.h"

#include <algorithm>
#include <atomic>
#include <sstream>

VTK_ABI_NAMESPACE_BEGIN
using Frame = vtkVarianceOcclusionFrameUniforms;

namespace
{
std::atomic<int> MaximumVoxelsPerDraw(1 << 22); // 64 MiB of RGBA floats
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionLatticePass::vtkVarianceOcclusionLatticePass() = default;
vtkVarianceOcclusionLatticePass::~vtkVarianceOcclusionLatticePass() = default;

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionLatticePass::Render(vtkOpenGLRenderWindow* window,
  const std::string& fragmentShader, const std::string& definitions, const Frame& frame,
  const Sources& sources, vtkTextureObject* target,
  const std::function<void(vtkShaderProgram*)>& uniforms, std::string& error)
{
  const int levels = frame.NumberOfLevels;
  if (static_cast<int>(sources.LevelTextures.size()) < levels || !sources.ColorTable)
  {
    error = "the level textures or the color table are missing";
    return false;
  }
  std::ostringstream shared;
  shared << Frame::GetShaderDefinitions() << "#define VO_NUMBER_OF_LEVELS " << levels
         << "\n#define VO_INDEPENDENT_COMPONENTS 0\n#define VO_GRADIENT_OPACITY 0\n"
         << "#define VO_CROSSING_COMPONENT 0\n#define VO_MAP_COMPONENT 0\n#define VO_SHARED\n"
         << definitions << "\n"
         << vtkVarianceOcclusionLatticeFields << "\n"
         << vtkVarianceOcclusionBounds << "\n"
         << vtkVarianceOcclusionCones << "\n"
         << vtkVarianceOcclusionFields << "\n"
         << vtkVarianceOcclusionDistributed << "\n"
         << vtkVarianceOcclusionCuts << "\n"
         << vtkVarianceOcclusionAmbient << "\n"
         << vtkVarianceOcclusionShadows << "\n";
  std::string code = fragmentShader;
  vtkShaderProgram::Substitute(code, "//VO::SharedSteps", shared.str(), false);
  vtkVarianceOcclusionPass::ExpandLevels(code, levels);
  if (!this->Quad || code != this->QuadSource)
  {
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources(window);
    }
    this->Quad.reset(new vtkOpenGLQuadHelper(window, nullptr, code.c_str(), nullptr));
    this->QuadSource = code;
  }
  vtkShaderProgram* program = this->Quad->Program;
  if (!program || !window->GetShaderCache()->ReadyShaderProgram(program))
  {
    error = "the shader did not compile";
    this->Quad.reset();
    return false;
  }
  vtkTextureObject* scalars = sources.Scalars;
  if (!scalars)
  {
    if (!this->NoScalars)
    {
      this->NoScalars = vtkSmartPointer<vtkTextureObject>::New();
      this->NoScalars->SetContext(window);
      const float zero = 0.0f;
      this->NoScalars->Create3DFromRaw(1, 1, 1, 1, VTK_FLOAT, const_cast<float*>(&zero));
    }
    scalars = this->NoScalars;
  }

  // The frame as the ray caster gets it, with this pass's texture units.
  Frame units = frame;
  for (int level = 0; level < levels; ++level)
  {
    sources.LevelTextures[level]->Activate();
    units.LevelTextureUnit[level] = sources.LevelTextures[level]->GetTextureUnit();
  }
  sources.ColorTable->Activate();
  units.ColorTableUnit = sources.ColorTable->GetTextureUnit();
  vtkVarianceOcclusionPass::UploadFrameUniforms(program, units);
  scalars->Activate();
  program->SetUniformi("in_volume[0]", scalars->GetTextureUnit());
  const float scale = sources.ScalarsTexelScale;
  const float texelScale[4] = { scale, scale, scale, scale };
  const float bias = -sources.ScalarsTexelShift * scale;
  const float texelBias[4] = { bias, bias, bias, bias };
  program->SetUniform4fv("in_volume_scale", 1, &texelScale);
  program->SetUniform4fv("in_volume_bias", 1, &texelBias);
  // The texels normalised are the map's values: its range in data units.
  const float low = frame.MapNormalization[0];
  const float high = low + 1.0f / std::max(frame.MapNormalization[1], 1e-30f);
  const float ranges[4][2] = { { low, high }, { low, high }, { low, high }, { low, high } };
  program->SetUniform2fv("in_scalarsRange", 4, ranges);

  // The field's texture: dataset point p to (R^T (p - o) / s + 0.5) / n;
  // lattice voxel i to p = o + R (o_l + s_l i - o).
  const int* fieldDims = sources.FieldDimensions;
  const double* fieldOrigin = sources.FieldOrigin;
  const double* fieldSpacing = sources.FieldSpacing;
  float cellStep[3], cellSpacing[3];
  float toTexture[16] = {}, toDataset[16] = {};
  for (int row = 0; row < 3; ++row)
  {
    cellStep[row] = 1.0f / fieldDims[row];
    cellSpacing[row] = static_cast<float>(fieldSpacing[row]);
    const double textureScale = 1.0 / (fieldSpacing[row] * fieldDims[row]);
    double textureTranslation = 0.5 / fieldDims[row];
    double datasetTranslation = fieldOrigin[row];
    for (int column = 0; column < 3; ++column)
    {
      const double transposed = frame.IndexToDataset[3 * row + column]; // R^T (row, column)
      toTexture[4 * column + row] = static_cast<float>(transposed * textureScale);
      textureTranslation -= transposed * fieldOrigin[column] * textureScale;
      const double rotation = frame.IndexToDataset[3 * column + row]; // R (row, column)
      toDataset[4 * column + row] = static_cast<float>(rotation * sources.LatticeSpacing[column]);
      datasetTranslation += rotation * (sources.LatticeOrigin[column] - fieldOrigin[column]);
    }
    toTexture[12 + row] = static_cast<float>(textureTranslation);
    toDataset[12 + row] = static_cast<float>(datasetTranslation);
  }
  toTexture[15] = toDataset[15] = 1.0f;
  program->SetUniform3fv("in_cellStep", 1, &cellStep);
  program->SetUniform3fv("in_cellSpacing", 1, &cellSpacing);
  program->SetUniformMatrix4x4v("ip_inverseTextureDataAdjusted", 1, toTexture);
  program->SetUniformMatrix4x4v("vo_latticeToDataset", 1, toDataset);
  uniforms(program);

  vtkOpenGLClearErrorMacro();
  if (!this->Framebuffer)
  {
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
  }
  // A software rasteriser such as llvmpipe shares a draw's tiles of 64 x 64
  // pixels among its threads: one slice of a light volume's lattice is a
  // single tile, so slice by slice the pass ran on one core. It therefore
  // draws many slices at once, stacked along y in a 2-D atlas, and copies
  // each into its layer of the target.
  const int width = static_cast<int>(target->GetWidth());
  const int height = static_cast<int>(target->GetHeight());
  const int depth = static_cast<int>(target->GetDepth());
  const int components = target->GetComponents();
  const unsigned int internalFormat = target->GetInternalFormat(VTK_FLOAT, components, false);
  const unsigned int format = target->GetFormat(VTK_FLOAT, components, false);
  const int maximumSize = std::max(vtkTextureObject::GetMaximumTextureSize(window), 1);
  const int slicesPerDraw = std::max(1,
    std::min({ depth, maximumSize / std::max(height, 1),
      MaximumVoxelsPerDraw / std::max(width * height, 1) }));
  const int atlasHeight = height * slicesPerDraw;
  vtkTextureObject* atlas = this->Atlas;
  if (!atlas || atlas->GetContext() != window || atlas->GetHandle() == 0 ||
    static_cast<int>(atlas->GetWidth()) != width ||
    static_cast<int>(atlas->GetHeight()) != atlasHeight || atlas->GetComponents() != components ||
    atlas->GetInternalFormat(VTK_FLOAT, components, false) != internalFormat)
  {
    this->Atlas = vtkSmartPointer<vtkTextureObject>::New();
    atlas = this->Atlas;
    atlas->SetContext(window);
    atlas->SetInternalFormat(internalFormat);
    atlas->SetFormat(format);
    atlas->SetDataType(GL_FLOAT);
    atlas->SetMinificationFilter(vtkTextureObject::Nearest);
    atlas->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (!atlas->Allocate2D(width, atlasHeight, components, VTK_FLOAT))
    {
      error = "the slices' atlas could not be allocated";
      this->Atlas = nullptr;
      return false;
    }
  }
  program->SetUniformi("vo_sliceHeight", height);
  bool complete = true;
  {
    vtkVarianceOcclusionOpenGL::ScopedSlicePassState passState(window->GetState());
    this->Framebuffer->Bind();
    this->Framebuffer->AddColorAttachment(0, atlas);
    this->Framebuffer->ActivateDrawBuffers(1);
    this->Framebuffer->ActivateReadBuffer(0);
    const char* description = nullptr;
    if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, description))
    {
      error = std::string("the framebuffer is incomplete (") +
        (description ? description : "unknown") + ")";
      complete = false;
    }
    for (int first = 0; first < depth && complete; first += slicesPerDraw)
    {
      const int slices = std::min(slicesPerDraw, depth - first);
      window->GetState()->vtkglViewport(0, 0, width, height * slices);
      program->SetUniformi("vo_slice", first);
      this->Quad->Render();
      target->Activate();
      for (int k = 0; k < slices; ++k)
      {
        glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, first + k, 0, k * height, width, height);
      }
      target->Deactivate();
    }
    this->Framebuffer->RemoveColorAttachment(0);
    this->Framebuffer->UnBind();
  }
  scalars->Deactivate();
  sources.ColorTable->Deactivate();
  for (int level = 0; level < levels; ++level)
  {
    sources.LevelTextures[level]->Deactivate();
  }
  const GLenum glError = glGetError();
  if (complete && glError != GL_NO_ERROR)
  {
    error = "OpenGL error " + std::to_string(glError);
    complete = false;
  }
  vtkOpenGLClearErrorMacro();
  return complete;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionLatticePass::SetVolumeTextureLayout(
  vtkTextureObject* texture, unsigned int internalFormat, unsigned int format)
{
  texture->SetInternalFormat(internalFormat);
  texture->SetFormat(format);
  texture->SetDataType(GL_FLOAT);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionLatticePass::SetMaximumVoxelsPerDraw(int voxels)
{
  MaximumVoxelsPerDraw = std::max(voxels, 1);
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionLatticePass::GetMaximumVoxelsPerDraw()
{
  return MaximumVoxelsPerDraw;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionLatticePass::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    this->Quad.reset();
  }
  this->QuadSource.clear();
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Framebuffer = nullptr;
  }
  if (this->NoScalars)
  {
    this->NoScalars->ReleaseGraphicsResources(window);
    this->NoScalars = nullptr;
  }
  if (this->Atlas)
  {
    this->Atlas->ReleaseGraphicsResources(window);
    this->Atlas = nullptr;
  }
}
VTK_ABI_NAMESPACE_END
