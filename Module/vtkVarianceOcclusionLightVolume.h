// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionLightVolume
 * @brief   The composite blend mode's soft shadows, precomputed per voxel and light.
 *
 * A composite sample with soft shadows marches toward every light through
 * the map's pyramid, on every sample of every ray. This volume holds that
 * march once per voxel of a map level's lattice (the mapper's
 * CompositeLightVolumeLevel) and per light: four
 * lights to an RGBA half-float texture, built on the GPU by
 * vtkVarianceOcclusionLatticePass with the ray caster's own vo_softShadow,
 * from the voxel toward the light. A sample then reads one texture per
 * four lights, and weights each light's visibility by its own opacity and
 * the light's contribution as before.
 *
 * It is rebuilt when a light moves against the data (for a camera light or
 * a headlight, on each camera move; the rebuild counts in that frame), and
 * when the map, the threshold or a shadow or estimator parameter changes
 * (GetNumberOfBuilds lets tests check). The colors, the opacity that keeps
 * the threshold, and, for lights fixed in the scene, the camera never
 * rebuild it.
 *
 * Derivation and measurements: docs/dvr.md, docs/performance.md.
 *
 * @sa vtkVarianceOcclusionVolumeMapper vtkVarianceOcclusionAmbientVolume
 */

#ifndef vtkVarianceOcclusionLightVolume_h
#define vtkVarianceOcclusionLightVolume_h

#include "vtkObject.h"
#include "vtkRenderingVarianceOcclusionModule.h" // For export macro
#include "vtkSmartPointer.h"                     // For the textures
#include "vtkVarianceOcclusionABINamespace.h"    // For VTK_ABI_NAMESPACE_BEGIN
#include "vtkVarianceOcclusionLatticePass.h"     // For the sources

#include <vector> // For the textures and the signature

VTK_ABI_NAMESPACE_BEGIN
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;
struct vtkVarianceOcclusionFrameUniforms;

class VTKRENDERINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionLightVolume : public vtkObject
{
public:
  static vtkVarianceOcclusionLightVolume* New();
  vtkTypeMacro(vtkVarianceOcclusionLightVolume, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Builds the textures for the frame's lights when what they read has
   * changed, in @a window, whose context must be current. @a lattice gives
   * level 0's dimensions; @a map and @a build name the map's build (a
   * negative count for a GPU build). @a visible, when given, holds the
   * lattice voxels a drawn sample may read (vtkVarianceOcclusionVisible
   * Lattice; @a version counts its changes): the others get no march and
   * hold 0. False, with an error, when a pass fails.
   */
  bool Update(const vtkVarianceOcclusionFrameUniforms& frame,
    const vtkVarianceOcclusionLatticePass::Sources& sources, const int lattice[3], const void* map,
    int build, const std::vector<unsigned char>* visible, int version,
    vtkOpenGLRenderWindow* window);

  ///@{
  /**
   * The textures of the last build, four lights each, on the build's lattice.
   */
  int GetNumberOfTextures() { return static_cast<int>(this->Textures.size()); }
  vtkTextureObject* GetTexture(int i) { return this->Textures[i]; }
  ///@}

  /**
   * The soft shadow (0 lit, 1 fully shadowed) of light @a light at each
   * voxel of the last build, read back: an image on level 0's lattice with
   * the float point array "Shadow". nullptr without such a light.
   */
  vtkSmartPointer<vtkImageData> GetShadows(int light);

  /**
   * Builds since creation.
   */
  int GetNumberOfBuilds() { return this->NumberOfBuilds; }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkVarianceOcclusionLightVolume();
  ~vtkVarianceOcclusionLightVolume() override;

  std::vector<vtkSmartPointer<vtkTextureObject>> Textures;
  vtkSmartPointer<vtkTextureObject> Mask; // the visible voxels, 8 bits
  int MaskVersion = -2;
  std::vector<double> BuiltSignature;
  vtkVarianceOcclusionLatticePass Pass;
  vtkOpenGLRenderWindow* Window = nullptr;
  double LatticeOrigin[3] = { 0.0, 0.0, 0.0 };
  double LatticeSpacing[3] = { 1.0, 1.0, 1.0 };
  int NumberOfBuilds = 0;

private:
  vtkVarianceOcclusionLightVolume(const vtkVarianceOcclusionLightVolume&) = delete;
  void operator=(const vtkVarianceOcclusionLightVolume&) = delete;
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionLightVolume.h
