// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionAmbientVolume
 * @brief   The composite blend mode's ambient occlusion, precomputed per voxel.
 *
 * A composite sample that estimates its own occlusion pays for every cone
 * and level lookup, on every sample of every ray. This volume holds that
 * estimate once per voxel of the map's level 0 lattice, so that a sample
 * reads one texture instead and needs no normal for it. Each voxel is
 * evaluated as a sample there would be: the neighbourhood's outward
 * normal, away from the gradient of level 0's mean (central differences
 * one lattice voxel each way, as the shader's vo_neighbourhoodNormal), the
 * composite threshold (the frame's fixed one, or the voxel's own value),
 * the cones or the paper's levels along the normal, the estimators of
 * vtkVarianceOcclusionBounds.glsl and the cone geometry of
 * vtkVarianceOcclusionCones.glsl, both compiled here as C++, and, for an
 * opacity map, the tangent plane filled with the voxel's own scalar
 * opacity. A voxel where level 0 is flat (a plateau) has no tangent plane:
 * it takes the mean of the cones of both hemispheres about its index z
 * axis, the whole sphere around it.
 *
 * It is rebuilt only when what it reads changes: the map's build, the
 * rendered scalars, the occlusion parameters, the threshold, and, for an
 * opacity map, the opacity table (GetNumberOfBuilds lets tests check).
 * The light, the camera and the color transfer function never rebuild it.
 * It is built where the map was: on the CPU with vtkSMPTools from the CPU
 * levels, only the voxels a sample of nonzero opacity may read (the range
 * of values around them has opacity), in AVX-512 or AVX2 where the CPU
 * has them, then uploaded; or, for a map of
 * vtkVarianceOcclusionGPUMapBuilder, every voxel by a fragment-shader pass
 * (vtkVarianceOcclusionLatticePass) that runs the ray caster's own GLSL
 * steps on the level textures and the builder's scalars. Either way one
 * float channel, linear filtering, edges clamped.
 *
 * Derivation and measurements: docs/performance.md, docs/fidelity.md.
 *
 * @sa vtkVarianceOcclusionVolumeMapper vtkVarianceOcclusionMap
 */

#ifndef vtkVarianceOcclusionAmbientVolume_h
#define vtkVarianceOcclusionAmbientVolume_h

#include "vtkObject.h"
#include "vtkRenderingVarianceOcclusionModule.h" // For export macro
#include "vtkSmartPointer.h"                     // For the volume
#include "vtkVarianceOcclusionABINamespace.h"    // For VTK_ABI_NAMESPACE_BEGIN

#include <memory> // For std::unique_ptr
#include <vector> // For the opacity table and the signature

VTK_ABI_NAMESPACE_BEGIN
class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkVarianceOcclusionMap;
class vtkWindow;
struct vtkVarianceOcclusionFrameUniforms;

class VTKRENDERINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionAmbientVolume : public vtkObject
{
public:
  static vtkVarianceOcclusionAmbientVolume* New();
  vtkTypeMacro(vtkVarianceOcclusionAmbientVolume, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * What a build reads: the frame's parameters (its levels, threshold and
   * estimator as the shader gets them), the map with its CPU levels, the
   * image whose point scalars VTK renders (the normals' field, on the
   * map's index axes) and its component, and the scalar opacity table of
   * the frame's ColorRange (the color table's alpha, read for an opacity
   * map's tangent plane).
   */
  struct Inputs
  {
    const vtkVarianceOcclusionFrameUniforms* Frame = nullptr;
    vtkVarianceOcclusionMap* Map = nullptr;
    vtkImageData* Field = nullptr;
    vtkDataArray* Scalars = nullptr;
    int Component = 0;
    const std::vector<float>* OpacityTable = nullptr;
    /// The lattice voxels a drawn sample may read
    /// (vtkVarianceOcclusionVisibleLattice): the CPU build computes only
    /// those. nullptr computes every voxel.
    const std::vector<unsigned char>* Visible = nullptr;

    /// A map built on the GPU (vtkVarianceOcclusionGPUMapBuilder) is read
    /// there: its level textures, the builder's scalars texture with the
    /// normalisation of its texels, its build count, the mapper's color
    /// table, and level 0's lattice (in the input's unrotated frame). With
    /// a scalars texture the volume is built on the GPU, every voxel.
    std::vector<vtkTextureObject*> LevelTextures;
    vtkTextureObject* ScalarsTexture = nullptr;
    float ScalarsTexelShift = 0.0f;
    float ScalarsTexelScale = 1.0f;
    int GPUBuild = 0;
    vtkTextureObject* ColorTable = nullptr;
    int LatticeDimensions[3] = { 0, 0, 0 };
    double LatticeOrigin[3] = { 0.0, 0.0, 0.0 };
    double LatticeSpacing[3] = { 1.0, 1.0, 1.0 };
  };

  /**
   * Builds the volume when what it reads has changed since the last build:
   * on the CPU from the map's CPU levels and uploads it to @a window, or,
   * given a scalars texture, by a fragment-shader pass over its texture
   * (the ray caster's own GLSL steps). The context of @a window must be
   * current. False, with an error, when the map has no CPU levels,
   * a GL pass fails or the volume cannot be uploaded.
   */
  bool Update(const Inputs& inputs, vtkOpenGLRenderWindow* window);

  /**
   * The texture of the last build, on the map's level 0 lattice.
   */
  vtkTextureObject* GetTexture() { return this->Texture; }

  /**
   * The values of the last build, as an image on the map's level 0 lattice
   * (in the input's unrotated frame) with the float point array
   * "Occlusion"; a GPU build is read back. nullptr before a build.
   */
  vtkImageData* GetVolume();

  /**
   * Whether the last build ran on the GPU.
   */
  bool GetBuiltOnGPU();

  /**
   * Updates that computed voxels, since creation, and the voxels the last
   * Update computed (0 when nothing it reads had changed).
   */
  int GetNumberOfBuilds() { return this->NumberOfBuilds; }
  vtkIdType GetNumberOfVoxelsComputed() { return this->NumberOfVoxelsComputed; }

  ///@{
  /**
   * The instructions of the CPU build, for every volume in the process:
   * InstructionSetAutomatic takes the widest that GCC built for x86 and
   * the CPU has (AVX-512: x86-64-v4's F, VL, BW, DQ and CD; then AVX2), and
   * the baseline otherwise. Each gives the same floats (tests compare
   * them). One that is missing falls back to the next narrower one.
   * Default is InstructionSetAutomatic.
   */
  enum InstructionSets
  {
    InstructionSetAutomatic = 0,
    InstructionSetBaseline = 1,
    InstructionSetAVX2 = 2,
    InstructionSetAVX512 = 3
  };
  static void SetInstructionSet(int set);
  static int GetInstructionSet();
  ///@}

  /**
   * What the next CPU build runs: InstructionSetBaseline,
   * InstructionSetAVX2 or InstructionSetAVX512.
   */
  static int GetInstructionSetInUse();

  /**
   * "automatic", "baseline", "AVX2" or "AVX-512"; "unknown" otherwise.
   */
  static const char* InstructionSetToString(int set);

  /**
   * Releases the texture; the next Update uploads the volume again.
   */
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkVarianceOcclusionAmbientVolume();
  ~vtkVarianceOcclusionAmbientVolume() override;

  bool Build(const Inputs& inputs);
  bool BuildOnGPU(const Inputs& inputs, vtkOpenGLRenderWindow* window);
  bool CreateTexture(vtkOpenGLRenderWindow* window, const int dims[3], const void* data);
  bool Upload(vtkOpenGLRenderWindow* window);
  std::vector<double> Signature(const Inputs& inputs);

  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkImageData> Volume;
  int NumberOfBuilds = 0;
  vtkIdType NumberOfVoxelsComputed = 0;

private:
  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

  vtkVarianceOcclusionAmbientVolume(const vtkVarianceOcclusionAmbientVolume&) = delete;
  void operator=(const vtkVarianceOcclusionAmbientVolume&) = delete;
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionAmbientVolume.h
