// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionVolumeMapper
 * @brief   GPU ray caster with dynamic ambient occlusion and soft shadows.
 *
 * A drop-in vtkOpenGLGPUVolumeRayCastMapper that adds the ambient occlusion
 * and soft shadows of Penner and Mitchell, "Isosurface Ambient Occlusion and
 * Soft Shadows with Filterable Occlusion Maps" (2008): in the isosurface
 * blend mode to each isovalue's surface (refined, shaded by VTK's own
 * lighting, composited front to back as VTK does), and in the composite
 * blend mode, the default as in VTK, to each sample. With occlusion and
 * shadows off, and in every other blend mode, it renders as the superclass.
 *
 *   vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
 *   mapper->SetBlendModeToIsoSurface();
 *   mapper->GetOcclusionParameters()->SetShadowModeToSoft();
 *
 * The occlusion comes from a vtkVarianceOcclusionMap of the array and
 * component VTK renders, built once per data set (on the GPU by default,
 * see MapBuildMode). With A = 1 - OcclusionStrength * occlusion and V a
 * light's visibility, VTK's terms become A ambient + V (A diffuse +
 * specular), before VTK's clamp. Isovalues, transfer functions, lights,
 * the camera and every parameter change without a new map or shader
 * (GetNumberOfMapBuilds, GetNumberOfShaderBuilds let tests check), and a
 * render writes nothing the user owns.
 *
 * Where the occlusion cannot apply (a vtkMultiVolume, cell scalars, a 2-D
 * transfer function or a mask, a VTK shader without a tag the injection
 * needs) it warns once and renders as the superclass; GetShaderDialect says
 * what it found in VTK's shader. docs/parameters.md lists the parameters,
 * docs/design.md the shading rule, the cuts and distributed rendering.
 *
 * @sa vtkVarianceOcclusionParameters vtkVarianceOcclusionMap
 * vtkVarianceOcclusionReferenceRenderer vtkOpenGLGPUVolumeRayCastMapper
 */

#ifndef vtkVarianceOcclusionVolumeMapper_h
#define vtkVarianceOcclusionVolumeMapper_h

#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkRenderingVarianceOcclusionModule.h" // For export macro
#include "vtkSmartPointer.h"                     // For the parameters
#include "vtkVarianceOcclusionABINamespace.h"    // For VTK_ABI_NAMESPACE_BEGIN
#include "vtkVarianceOcclusionParameters.h"      // For GetOcclusionParameters

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For the visible lattice

VTK_ABI_NAMESPACE_BEGIN
class vtkDataArray;
class vtkImageData;
class vtkMultiProcessController;
class vtkOpenGLRenderWindow;
class vtkVarianceOcclusionMap;
class vtkVolumeProperty;

class VTKRENDERINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkVarianceOcclusionVolumeMapper* New();
  vtkTypeMacro(vtkVarianceOcclusionVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OutputModes
  {
    OutputShaded = 0,
    OutputOcclusionOnly = 1,
    OutputShadowOnly = 2
  };

  ///@{
  /**
   * The occlusion and shadow parameters, held as vtkVolume holds its
   * vtkVolumeProperty: mapper->GetOcclusionParameters()->SetShadowModeToSoft().
   * Share one object with a vtkVarianceOcclusionReferenceRenderer to compute
   * the CPU reference of exactly what the mapper draws. Changing them never
   * rebuilds the shader. Default is a vtkVarianceOcclusionParameters of its own.
   */
  void SetOcclusionParameters(vtkVarianceOcclusionParameters* parameters);
  vtkVarianceOcclusionParameters* GetOcclusionParameters() { return this->Parameters; }
  ///@}

  ///@{
  /**
   * OutputShaded; OutputOcclusionOnly: grey = 1 - occlusion; or
   * OutputShadowOnly: grey = the lights' mean visibility. The last two are
   * for tests and for tuning the parameters. Default is OutputShaded.
   */
  void SetOutputMode(int mode);
  vtkGetMacro(OutputMode, int);
  void SetOutputModeToShaded() { this->SetOutputMode(OutputShaded); }
  void SetOutputModeToOcclusionOnly() { this->SetOutputMode(OutputOcclusionOnly); }
  void SetOutputModeToShadowOnly() { this->SetOutputMode(OutputShadowOnly); }
  const char* GetOutputModeAsString();
  ///@}

  ///@{
  /**
   * Composite blend mode: also draw the volume property's isovalues as
   * shaded, occluded isosurfaces among the composited samples (e.g. bone
   * as a surface inside translucent tissue). VTK's ray caster draws either
   * kind per volume; here a crossing between two samples is shaded as in
   * the isosurface mode, with the scalar opacity at its isovalue, and
   * composited before the sample after it; one that saturates the ray ends
   * it. A change rebuilds the shader. Default is off.
   */
  void SetCompositeIsosurfaces(bool enabled);
  vtkGetMacro(CompositeIsosurfaces, bool);
  void CompositeIsosurfacesOn() { this->SetCompositeIsosurfaces(true); }
  void CompositeIsosurfacesOff() { this->SetCompositeIsosurfaces(false); }
  ///@}

  ///@{
  /**
   * Composite blend mode: read each sample's ambient occlusion from a
   * volume precomputed at every voxel of the map's level 0 lattice
   * (vtkVarianceOcclusionAmbientVolume) instead of estimating it per
   * sample, which costs every cone and level lookup on every sample. The
   * volume is rebuilt only when the map, the rendered scalars, the
   * occlusion parameters, the composite threshold (through the scalar
   * opacity function) or, for an opacity map, the opacity table change;
   * never for the light, the camera or the colors. It is built where the
   * map was (MapBuildMode): on the CPU with vtkSMPTools, only the voxels a
   * sample of nonzero opacity may read, or on the GPU by the ray caster's
   * own GLSL steps. With view-dependent occlusion or a distributed brick
   * the estimate stays per sample (GetCompositeOcclusionPrecomputed says
   * which was drawn). A change rebuilds the shader. Default is on.
   */
  void SetPrecomputeCompositeOcclusion(bool precompute);
  vtkGetMacro(PrecomputeCompositeOcclusion, bool);
  void PrecomputeCompositeOcclusionOn() { this->SetPrecomputeCompositeOcclusion(true); }
  void PrecomputeCompositeOcclusionOff() { this->SetPrecomputeCompositeOcclusion(false); }
  ///@}

  ///@{
  /**
   * Composite blend mode with soft shadows: read each sample's soft shadow
   * toward each light from light volumes precomputed at every voxel of a
   * map level's lattice (CompositeLightVolumeLevel;
   * vtkVarianceOcclusionLightVolume, built on the
   * GPU by the ray caster's own march) instead of marching from every
   * sample. They are rebuilt when a light moves against the data: for a
   * camera light or a headlight on every camera move. The march then
   * starts at the voxel, not one voxel out along the sample's normal.
   * With CompositeThresholdSampleValue on a map built on the CPU, or a
   * distributed brick, the shadows stay per sample
   * (GetCompositeShadowsPrecomputed says which was drawn). A change
   * rebuilds the shader. Default is on.
   */
  void SetPrecomputeCompositeShadows(bool precompute);
  vtkGetMacro(PrecomputeCompositeShadows, bool);
  void PrecomputeCompositeShadowsOn() { this->SetPrecomputeCompositeShadows(true); }
  void PrecomputeCompositeShadowsOff() { this->SetPrecomputeCompositeShadows(false); }
  ///@}

  ///@{
  /**
   * The map level whose lattice the light volumes are built on: 0, level
   * 0's, or 1, twice as coarse along each axis, so a rebuild (on every
   * camera move for camera lights) marches an eighth as many voxels. Soft
   * shadows are smooth at the scale of level 0's sigma, which a level 1
   * lattice spacing still resolves (docs/dvr.md). A map with fewer levels
   * uses its coarsest. Default is 1.
   */
  void SetCompositeLightVolumeLevel(int level);
  vtkGetMacro(CompositeLightVolumeLevel, int);
  ///@}

  ///@{
  /**
   * The map level whose lattice the light volumes of dim lights are built
   * on, 0 to 2: those of less than half the brightest light's luminance
   * (intensity times the diffuse color's luminance), such as
   * vtkLightKit's fill, back and head lights. A light's shadow darkens the
   * lit color in proportion to its share of the light, so a dim light's
   * coarser lattice costs little fidelity, and its rebuild on a camera
   * move marches an eighth as many voxels per level (docs/dvr.md). A map
   * with fewer levels uses its coarsest. Default is 2.
   */
  void SetCompositeDimLightVolumeLevel(int level);
  vtkGetMacro(CompositeDimLightVolumeLevel, int);
  ///@}
  static constexpr int MaximumLightVolumeLevel = 2;

  /**
   * Whether the last frame read its soft shadows from light volumes, light
   * @a light's volume read back (an image on its level's lattice with the
   * point array "Shadow", 1 fully shadowed; nullptr without one) and the
   * light volumes' builds since creation.
   */
  bool GetCompositeShadowsPrecomputed();
  vtkImageData* GetCompositeShadowVolume(int light);
  int GetNumberOfCompositeShadowBuilds();

  /**
   * Whether the last frame read its composite occlusion from the
   * precomputed volume, the volume itself (an image on the map's level 0
   * lattice, in the input's unrotated frame, with the point array
   * "Occlusion"; nullptr before a build) and the builds since creation.
   */
  bool GetCompositeOcclusionPrecomputed();
  vtkImageData* GetCompositeOcclusionVolume();
  int GetNumberOfCompositeOcclusionBuilds();

  enum MapBuildModes
  {
    MapBuildAutomatic = 0,
    MapBuildCPU = 1,
    MapBuildGPU = 2
  };

  ///@{
  /**
   * Where the mapper builds its own occlusion map. MapBuildGPU renders the
   * levels straight into the textures the ray caster samples
   * (vtkVarianceOcclusionGPUMapBuilder): no CPU build and no upload, and
   * GetOcclusionMap() then holds the plan (normalisation, sigmas, kernels)
   * but no levels. MapBuildCPU builds the vtkVarianceOcclusionMap and
   * uploads its levels. MapBuildAutomatic takes the GPU where the levels fit
   * its 3-D texture limits (and its free memory, where the driver reports
   * it) and the OpenGL is not a software rasteriser (llvmpipe, where the CPU
   * builder is some 60 times faster), else the CPU. A map given by
   * SetOcclusionMap, or fed by a pipeline of its own, is always built on the
   * CPU: whoever gave it reads its levels, and its pipeline, not the mapper,
   * decides when it runs. A GPU build that fails (GL error, incomplete
   * framebuffer) warns once and falls back to the CPU until the mode
   * changes. Changing the mode rebuilds neither the shader nor, on the path
   * already taken, the map. Default is MapBuildAutomatic.
   */
  void SetMapBuildMode(int mode);
  vtkGetMacro(MapBuildMode, int);
  void SetMapBuildModeToAutomatic() { this->SetMapBuildMode(MapBuildAutomatic); }
  void SetMapBuildModeToCPU() { this->SetMapBuildMode(MapBuildCPU); }
  void SetMapBuildModeToGPU() { this->SetMapBuildMode(MapBuildGPU); }
  const char* GetMapBuildModeAsString();
  ///@}

  /**
   * Whether the map of the last frame was built (or kept) on the GPU.
   */
  bool GetMapBuiltOnGPU();

  ///@{
  /**
   * The map the occlusion is read from. By default the mapper builds its own
   * from its input (start level, levels and storage of a default
   * vtkVarianceOcclusionMap); set one to choose those, or to share a map. The
   * mapper updates it before rendering and, if it has no input connection,
   * connects it to the mapper's input. nullptr returns to the mapper's own
   * map.
   */
  void SetOcclusionMap(vtkVarianceOcclusionMap* map);
  vtkVarianceOcclusionMap* GetOcclusionMap();
  ///@}

  ///@{
  /**
   * Distributed rendering, one brick per process (pvbatch, pvserver): the
   * controller, the whole volume's point extent and this process's owned
   * piece, forwarded to the mapper's own vtkVarianceOcclusionMap, which
   * documents them. The input holds the piece and its ghost layers (20 or
   * more make levels 0 and 1 local, see
   * vtkVarianceOcclusionMap::GetGhostWidthForLocalLevels; at least 1 is
   * needed to find crossings at interior brick faces). Rays then sample only
   * the owned piece, on the whole volume's lattice of steps (jittering off),
   * and take their first sample's predecessor from the ghost layers; soft
   * shadows continue through the global levels past the brick; hard shadows
   * are exact for occluders in the brick and its ghost layers, and past them
   * a point is shadowed where the first global level's estimate of the
   * fraction above the isovalue reaches 1/2. Each process composites its
   * own brick (ParaView's ordered compositing). The map build is collective:
   * every process must render. Distributed maps are built on the CPU. Give
   * the bricks without ghost arrays (vtkGhostType): with them VTK's ray
   * caster skips the samples next to ghost cells, a seam where the bricks
   * meet (the mapper warns once).
   * With soft shadows on (ShadowSoft) and a controller of more than one
   * process, the mapper makes every level of its map global
   * (vtkVarianceOcclusionMap::SetAutomaticFirstGlobalLevel(0)) unless the
   * map's FirstGlobalLevel was set to 0 or more (8 keeps the reach rule):
   * soft shadows then match the serial picture, for an all-reduce of level
   * 0 (about 8 MB per build at 128^3). Default is nullptr and empty
   * extents: serial; the first global level is the map's reach rule for
   * occlusion and hard shadows, 0 for soft shadows.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  void SetWholeExtent(int extent[6]);
  void SetPieceExtent(int extent[6]);
  int* GetWholeExtent() VTK_SIZEHINT(6);
  int* GetPieceExtent() VTK_SIZEHINT(6);
  ///@}

  /**
   * The composite blend mode's opacity map (CompositeOpacityMap): the
   * pyramid of the scalar opacity of each voxel, built by the mapper on the
   * CPU from the scalars and the volume's scalar opacity function, with the
   * start level, levels, storage and memory limit of GetOcclusionMap(),
   * two moments, and the normalisation range [0, 1]. Rebuilt when the data,
   * the opacity function or the cuts change.
   */
  vtkVarianceOcclusionMap* GetOpacityMap();
  int GetNumberOfOpacityMapBuilds();

  /**
   * Map builds (on the CPU and on the GPU) and shader builds since creation.
   */
  int GetNumberOfMapBuilds();
  int GetNumberOfShaderBuilds();

  /**
   * True once a shader build found a tag of VTK's template missing: the
   * mapper then renders as its superclass.
   */
  bool GetOcclusionInjectionFailed();

  /**
   * True when the last shader build attenuates VTK's own lighting terms:
   * occlusion and shadows scale the ambient, diffuse and specular
   * coefficients inside VTK's computeLighting, in its one call per sample.
   * False before a build, and when VTK's lighting code is not as expected:
   * the mapper then splits VTK's lit color into the three terms with a
   * second lighting call (exact unless the lit color saturates).
   */
  bool GetLightingTermsScaled();

  /**
   * What the last shader build found in the shader VTK generated
   * (vtkVarianceOcclusionShaderDialect): a short description of its
   * dialect, e.g. "VTK 9.4+ lighting: headlight, coefficients
   * [lightingComponent] scaled, view position unused", and one line per
   * piece the injection did not find, which then falls back with a
   * warning. Empty before a build.
   */
  std::string GetShaderDialect();
  std::string GetShaderDialectProblems();

  void GPURender(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkVarianceOcclusionVolumeMapper();
  ~vtkVarianceOcclusionVolumeMapper() override;

  vtkSmartPointer<vtkVarianceOcclusionParameters> Parameters;
  int OutputMode = OutputShaded;
  int MapBuildMode = MapBuildAutomatic;
  bool CompositeIsosurfaces = false;
  bool PrecomputeCompositeOcclusion = true;
  bool PrecomputeCompositeShadows = true;
  int CompositeLightVolumeLevel = 1;
  int CompositeDimLightVolumeLevel = 2;

  ///@{
  /**
   * The steps of GPURender, in order.
   */
  bool CanInjectOcclusion(vtkVolume* volume);
  void UpdateCuts(vtkVolume* volume);
  bool UpdateOcclusionMap(vtkVolume* volume);
  bool UpdateOpacityMap(
    vtkVolume* volume, vtkImageData* input, vtkDataArray* scalars, int component);
  void ReplaceNonFiniteScalars();
  void WarnOfGhostArraysInBrick(vtkImageData* input);
  bool UploadLevels(vtkOpenGLRenderWindow* window);
  void UpdateLevelGeometry(vtkImageData* input);
  void UpdateColorTable(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);
  void FillFrameUniforms(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* input);
  void UpdateCompositeOcclusionVolume(
    vtkOpenGLRenderWindow* window, vtkVolume* volume, vtkImageData* input);
  void UpdateCompositeShadowVolume(
    vtkOpenGLRenderWindow* window, vtkVolume* volume, vtkImageData* input);
  /// Level 0's lattice, where the precomputed volumes lie, in the input's
  /// unrotated frame; false without a built level.
  bool GetLatticeGeometry(int dims[3], double origin[3], double spacing[3]);
  /// The point scalars VTK renders and their image (the superclass's copy
  /// of the input, or @a input); nullptr for cell scalars.
  vtkDataArray* GetRenderedField(vtkImageData* input, vtkImageData*& field);
  /// The lattice voxels a drawn composite sample may read, for the
  /// precomputed volumes; nullptr where the opacity is not the field's.
  const std::vector<unsigned char>* UpdateVisibleLattice(
    vtkVolume* volume, vtkImageData* field, vtkDataArray* scalars);
  void UpdateShaderStructure(vtkVolumeProperty* property, int components);
  void RenderThroughStandIn(vtkRenderer* renderer, vtkVolume* volume);
  ///@}

  /// UpdateOcclusionMap's GPU build of the mapper's own map, or the reuse of
  /// the last one: 1 built, 0 to build on the CPU instead, -1 failed (bad
  /// input, already reported).
  int BuildMapOnGPU(vtkVarianceOcclusionMap* map);
  /// The map's input when cuts apply: one component, what is cut away at
  /// its lowest value; remade only when the cuts or the data change.
  vtkImageData* GetVisibleInput(vtkImageData* input, vtkDataArray* scalars, int component);
  /// Whether this frame's levels are the opacity map's.
  bool UsesOpacityMap();
  /// The scalars VTK renders: the selected array.
  vtkDataArray* GetRenderedScalars(int& cellFlag);
  /// Whether some isovalue's opacity is above 0 but cannot saturate a ray.
  bool HasTranslucentIsovalue(vtkVolumeProperty* property, int component);
  /// The component VTK tests the isovalues on.
  static int GetCrossingComponent(vtkVolumeProperty* property, int components);

private:
  vtkVarianceOcclusionVolumeMapper(const vtkVarianceOcclusionVolumeMapper&) = delete;
  void operator=(const vtkVarianceOcclusionVolumeMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

VTK_ABI_NAMESPACE_END
#endif
