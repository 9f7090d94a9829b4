// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionLightVolume
 * @brief   The composite blend mode's soft shadows, precomputed per voxel and light.
 *
 * A composite sample with soft shadows marches toward every light through
 * the map's pyramid, on every sample of every ray. This volume holds that
 * march once per voxel of a map level's lattice and per light: four
 * lights to an RGBA half-float texture, built on the GPU by
 * vtkVarianceOcclusionLatticePass with the ray caster's own vo_softShadow,
 * from the voxel toward the light. Each group of lights has a lattice of
 * its own (the mapper puts dim lights on a coarser one). A sample then
 * reads one texture per four lights, and weights each light's visibility
 * by its own opacity and the light's contribution as before.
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
   * Lights marched on one lattice: a map level's, with level 0's origin
   * and the level's dimensions and spacing, and the voxels a drawn sample
   * may read there (vtkVarianceOcclusionVisibleLattice; nullptr: all, and
   * Version counts the mask's changes): the others get no march and hold 0.
   */
  struct Lattice
  {
    int Level = 0;
    int Dimensions[3] = { 0, 0, 0 };
    double Spacing[3] = { 1.0, 1.0, 1.0 };
    const std::vector<unsigned char>* Visible = nullptr;
    int Version = -1;
    std::vector<int> Lights; // indices into the frame's lights
  };

  /**
   * Builds the textures for the frame's lights, a lattice's four at a
   * time, when what they read has changed, in @a window, whose context
   * must be current. @a sources gives level 0's origin; @a map and
   * @a build name the map's build (a negative count for a GPU build).
   * False, with an error, when a pass fails or a light is in no lattice.
   */
  bool Update(const vtkVarianceOcclusionFrameUniforms& frame,
    const vtkVarianceOcclusionLatticePass::Sources& sources, const std::vector<Lattice>& lattices,
    const void* map, int build, vtkOpenGLRenderWindow* window);

  ///@{
  /**
   * The textures of the last build, four lights each, and the level whose
   * lattice (and matrix) each is on.
   */
  int GetNumberOfTextures() { return static_cast<int>(this->Textures.size()); }
  vtkTextureObject* GetTexture(int i) { return this->Textures[i].Texture; }
  int GetTextureLevel(int i) { return this->Textures[i].Level; }
  ///@}

  /**
   * Where light @a light lies in the last build: 4 times its texture plus
   * its channel; -1 for no such light.
   */
  int GetLightSlot(int light);

  /**
   * The soft shadow (0 lit, 1 fully shadowed) of light @a light at each
   * voxel of the last build, read back: an image on its lattice with the
   * float point array "Shadow". nullptr without such a light.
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

  /// A texture of up to four lights, on the lattice of a level.
  struct LightTexture
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    int Level = 0;
    double Spacing[3] = { 1.0, 1.0, 1.0 };
    int Lights[4] = { -1, -1, -1, -1 };
  };
  /// A lattice's mask of the visible voxels, 8 bits.
  struct LatticeMask
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    int Level = -1;
    int Version = -2;
  };
  std::vector<LightTexture> Textures;
  std::vector<LatticeMask> Masks;
  std::vector<double> BuiltSignature;
  vtkVarianceOcclusionLatticePass Pass;
  vtkOpenGLRenderWindow* Window = nullptr;
  double LatticeOrigin[3] = { 0.0, 0.0, 0.0 };
  int NumberOfBuilds = 0;

private:
  vtkVarianceOcclusionLightVolume(const vtkVarianceOcclusionLightVolume&) = delete;
  void operator=(const vtkVarianceOcclusionLightVolume&) = delete;
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionLightVolume.h
