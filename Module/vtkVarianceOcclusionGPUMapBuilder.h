// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionGPUMapBuilder
 * @brief   Builds the levels of a vtkVarianceOcclusionMap on the GPU, as 3-D textures.
 *
 * The same map as vtkVarianceOcclusionMap, built by fragment-shader passes
 * that render into each z-slice of float 3-D textures through a
 * vtkOpenGLFramebufferObject, so that the levels never travel from the CPU
 * to the GPU. The plan comes from a vtkVarianceOcclusionMap
 * (vtkVarianceOcclusionMap::PlanBuild): its properties, normalisation,
 * level sizes and kernels are computed once, by the CPU class, and the
 * levels equal the CPU map's "Moments" arrays up to float rounding.
 *
 * Each level is one halving pass (the [1 2 1]/4 prefilter of the three axes,
 * every second sample kept; none for level 0 at full resolution, two passes
 * to reach the quarter resolution) and three blur passes, x, y then z,
 * ping-ponging between float working textures that are kept between builds:
 * a rebuild of data of the same size allocates nothing. The scalars are
 * uploaded once, as one float channel: 8- and 16-bit integers as they are
 * (exact in float; the first pass normalises them), wider types normalised
 * on the CPU in double precision, since a float cannot hold an int32 or a
 * double before its shift (NaN and -Inf become 0, +Inf 1, as on the CPU).
 *
 * The level textures have the layout that vtkVarianceOcclusionVolumeMapper
 * uploads from a CPU map: RG (two moments) or RGBA (four), 32- or 16-bit
 * floats by the map's StorageType, linear filtering, clamped to a border of
 * zero moments.
 *
 * Reading VTK's own volume texture (vtkVolumeTexture, reachable through the
 * ray caster's AssembledInputs in VTK 9.1) is not done: VTK uploads it
 * during the ray caster's render, after the map is needed, scaled by its own
 * range, in blocks, and without the mapper's cuts.
 *
 * @sa vtkVarianceOcclusionMap vtkVarianceOcclusionVolumeMapper
 */

#ifndef vtkVarianceOcclusionGPUMapBuilder_h
#define vtkVarianceOcclusionGPUMapBuilder_h

#include "vtkDataArray.h" // For DownloadLevel
#include "vtkObject.h"
#include "vtkRenderingVarianceOcclusionModule.h" // For export macro
#include "vtkSmartPointer.h"                     // For DownloadLevel
#include "vtkVarianceOcclusionABINamespace.h"    // For VTK_ABI_NAMESPACE_BEGIN

#include <memory> // For std::unique_ptr
#include <string> // For the reason a build cannot run

VTK_ABI_NAMESPACE_BEGIN
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkVarianceOcclusionMap;
class vtkWindow;

class VTKRENDERINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionGPUMapBuilder : public vtkObject
{
public:
  static vtkVarianceOcclusionGPUMapBuilder* New();
  vtkTypeMacro(vtkVarianceOcclusionGPUMapBuilder, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Longest blur kernel a pass takes (a uniform array); longer kernels, of
   * very anisotropic data, make CanBuild fail.
   */
  static constexpr int MaximumTaps = 255;

  ///@{
  /**
   * The level textures' layout, the GPU build's and the mapper's upload of
   * a CPU map alike: two moments as RG or four as RGBA, float or half
   * float, linear filtering, and zero moments (empty space) beyond the
   * border instead of the edge repeated. SetLevelTextureLayout sets it on
   * a texture before it is created.
   */
  static unsigned int GetLevelInternalFormat(int components, bool half);
  static void SetLevelTextureLayout(vtkTextureObject* texture, int components, bool half);
  ///@}

  /**
   * Whether the plan that @a map holds of @a input (after PlanBuild) can be
   * built in @a window: 3-D texture and viewport limits (the input's
   * scalars texture and every level), kernel lengths, and the GPU memory
   * where the driver reports it (NVX_gpu_memory_info, ATI_meminfo; without
   * either, an allocation that fails is a GL error of Build). On failure
   * @a reason says why.
   */
  bool CanBuild(vtkOpenGLRenderWindow* window, vtkVarianceOcclusionMap* map, vtkImageData* input,
    std::string& reason);

  /**
   * Plans the map of @a input with @a map (PlanBuild: @a map's properties,
   * array selection and component) and builds its levels in @a window,
   * whose context must be current. False when the plan fails (@a map's
   * error says why), when CanBuild fails (no error: a caller may fall back
   * to the CPU) or when a GL pass fails (an error; the textures are then
   * released). GetFailureReason says which.
   */
  bool Build(vtkOpenGLRenderWindow* window, vtkVarianceOcclusionMap* map, vtkImageData* input);

  enum Failures
  {
    NoFailure = 0,
    PlanFailure = 1,
    LimitFailure = 2,
    GraphicsFailure = 3
  };

  ///@{
  /**
   * Why the last Build failed (NoFailure after a success), and in words.
   */
  int GetFailure() { return this->Failure; }
  const std::string& GetFailureReason() { return this->FailureReason; }
  ///@}

  ///@{
  /**
   * The levels of the last successful build (0 after a failure).
   */
  int GetNumberOfLevels();
  vtkTextureObject* GetLevelTexture(int level);
  bool GetFourMoments() { return this->FourMoments; }
  bool GetHalfFloats() { return this->HalfFloats; }
  ///@}

  ///@{
  /**
   * The scalars' texture of the last successful build (one float channel,
   * on the input's voxels; nullptr after a failure) and the factors that
   * normalise its texels as the map does: (texel - shift) * scale.
   */
  vtkTextureObject* GetScalarsTexture();
  float GetScalarsTexelShift();
  float GetScalarsTexelScale();
  ///@}

  /**
   * Reads level @a level back, as the CPU map's "Moments" array: a
   * vtkFloatArray, or float16 bits in a vtkUnsignedShortArray, of 2 or 4
   * components. For tests and benchmarks; nullptr without such a level.
   */
  vtkSmartPointer<vtkDataArray> DownloadLevel(int level);

  /**
   * Bytes of GPU memory held: levels, working textures and the scalars.
   */
  size_t GetTextureMemorySize();

  /**
   * Successful builds since creation.
   */
  int GetNumberOfBuilds() { return this->NumberOfBuilds; }

  /**
   * Releases every texture, the framebuffer and the shader.
   */
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkVarianceOcclusionGPUMapBuilder();
  ~vtkVarianceOcclusionGPUMapBuilder() override;

  bool FourMoments = false;
  bool HalfFloats = false;
  int NumberOfBuilds = 0;
  int Failure = NoFailure;
  std::string FailureReason;

private:
  vtkVarianceOcclusionGPUMapBuilder(const vtkVarianceOcclusionGPUMapBuilder&) = delete;
  void operator=(const vtkVarianceOcclusionGPUMapBuilder&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

VTK_ABI_NAMESPACE_END
#endif
