/**
 * @class   vtkVarianceOcclusionVolumeMapper
 * @brief   GPU ray caster with dynamic ambient occlusion and soft shadows.
 *
 * A drop-in replacement of vtkOpenGLGPUVolumeRayCastMapper that adds, in the
 * isosurface blend mode, the ambient occlusion and soft shadows of Penner
 * and Mitchell, "Isosurface Ambient Occlusion and Soft Shadows with
 * Filterable Occlusion Maps" (2008). Its blend mode defaults to composite,
 * as VTK's does; every other blend mode renders exactly as the superclass.
 *
 * In isosurface mode it follows VTK: the crossing of each isovalue of the
 * vtkVolumeProperty is found by VTK's own rule, given the scalar opacity at
 * its value and composited front to back (a crossing that saturates the ray
 * ends it), and shaded by VTK's own color and lighting functions, so that
 * light ambient colors, spot cones, attenuation, the renderer's two-sided
 * flag and gradient opacity act as they do in VTK. What the mapper adds:
 *  - NumberOfRefinementSteps bisections of each hit between the samples
 *    around it (0 keeps VTK's hit, the sample after the crossing, and with
 *    occlusion and shadows off then draws what VTK draws);
 *  - ambient occlusion o from the vtkVarianceOcclusionMap of the input: for
 *    the first NumberOfOcclusionLevels levels, at the hit moved along the
 *    normal by OcclusionOffsetScale times the level's sigma, an estimate of
 *    the fraction above a threshold (by default the value half a voxel under
 *    the surface), combined by the maximum or the average;
 *  - hard or soft shadows: a visibility V per light.
 * With A = 1 - OcclusionStrength * o, VTK's lighting is split into its
 * ambient, diffuse and specular terms and recombined as
 *   A ambient + V (A diffuse + specular),
 * with V the lights' visibilities weighted by what each contributes.
 *
 * The map is rebuilt only when the input data changes, from the array and
 * component VTK renders (SelectScalarArray, SetArrayAccessMode; the crossing
 * component of independent components). The image's direction matrix is
 * honoured by the gradient and the map's placement. Everything a uniform can
 * carry (occlusion and shadow parameters, isovalues, lights, camera, output
 * mode) changes without rebuilding the shader: those setters do not call
 * Modified(), and VTK's ray caster, which rebuilds its shader whenever the
 * volume property's MTime moves, renders a stand-in volume whose property
 * follows the user's except for the isovalue values. A change of the number
 * of isovalues, of the transfer functions' objects or of the shading flag
 * still rebuilds, as in VTK. GetNumberOfMapBuilds and GetNumberOfShaderBuilds
 * let tests check.
 *
 * Where the occlusion cannot apply (several inputs or a vtkMultiVolume, cell
 * scalars, a 2-D transfer function or a mask, a VTK whose shader template
 * lacks a tag the injection needs) it warns once and renders exactly as the
 * superclass. More than six lights, which overflow VTK's arrays, are cut to
 * the first six with a warning.
 *
 * @sa vtkVarianceOcclusionMap vtkVarianceOcclusionPass vtkOpenGLGPUVolumeRayCastMapper
 */

#ifndef vtkVarianceOcclusionVolumeMapper_h
#define vtkVarianceOcclusionVolumeMapper_h

#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkRenderingVarianceOcclusionModule.h" // For export macro

#include <memory> // For std::unique_ptr

class vtkDataArray;
class vtkImageData;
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

  enum CombineModes
  {
    CombineMaximum = 0,
    CombineAverage = 1
  };

  enum ThresholdModes
  {
    ThresholdHalfVoxelBelow = 0,
    ThresholdIsovalue = 1,
    ThresholdFixedValue = 2
  };

  enum OutputModes
  {
    OutputShaded = 0,
    OutputOcclusionOnly = 1,
    OutputShadowOnly = 2
  };

  enum OcclusionBounds
  {
    BoundChebyshev = 0,
    BoundHamburger = 1
  };

  enum ShadowModes
  {
    ShadowNone = 0,
    ShadowHard = 1,
    ShadowSoft = 2
  };

  ///@{
  /**
   * Darken the surface by ambient occlusion. Default is on.
   */
  void SetAmbientOcclusion(bool enabled);
  vtkGetMacro(AmbientOcclusion, bool);
  vtkBooleanMacro(AmbientOcclusion, bool);
  ///@}

  ///@{
  /**
   * How much of the ambient and diffuse light the occlusion removes, from 0
   * (none) to 1 (all of it where fully occluded). Default is 1.
   */
  void SetOcclusionStrength(double strength);
  vtkGetMacro(OcclusionStrength, double);
  ///@}

  ///@{
  /**
   * How many map levels the occlusion samples, from the finest. At most the
   * map's number of levels. Default is 4.
   */
  void SetNumberOfOcclusionLevels(int levels);
  vtkGetMacro(NumberOfOcclusionLevels, int);
  ///@}

  ///@{
  /**
   * Distance of each level's sample from the surface along the normal, in
   * units of that level's sigma. Default is 2.
   */
  void SetOcclusionOffsetScale(double scale);
  vtkGetMacro(OcclusionOffsetScale, double);
  ///@}

  ///@{
  /**
   * How the levels' occlusions combine: CombineMaximum (the paper's
   * choice) or CombineAverage. Default is CombineMaximum.
   */
  void SetOcclusionCombineMode(int mode);
  vtkGetMacro(OcclusionCombineMode, int);
  void SetOcclusionCombineModeToMaximum() { this->SetOcclusionCombineMode(CombineMaximum); }
  void SetOcclusionCombineModeToAverage() { this->SetOcclusionCombineMode(CombineAverage); }
  ///@}

  ///@{
  /**
   * The value a voxel must exceed to occlude: ThresholdHalfVoxelBelow (the
   * paper's: the value sampled half a voxel under the surface, along the
   * gradient), ThresholdIsovalue (the isovalue itself) or
   * ThresholdFixedValue (OcclusionThresholdValue, in data units). On real
   * scans the first two differ as much as the estimators do.
   * Default is ThresholdHalfVoxelBelow.
   */
  void SetOcclusionThresholdMode(int mode);
  vtkGetMacro(OcclusionThresholdMode, int);
  void SetOcclusionThresholdModeToHalfVoxelBelow()
  {
    this->SetOcclusionThresholdMode(ThresholdHalfVoxelBelow);
  }
  void SetOcclusionThresholdModeToIsovalue() { this->SetOcclusionThresholdMode(ThresholdIsovalue); }
  void SetOcclusionThresholdModeToFixedValue()
  {
    this->SetOcclusionThresholdMode(ThresholdFixedValue);
  }
  ///@}

  ///@{
  /**
   * The threshold, in data units, of ThresholdFixedValue. Default is 0.
   */
  void SetOcclusionThresholdValue(double value);
  vtkGetMacro(OcclusionThresholdValue, double);
  ///@}

  ///@{
  /**
   * How the occluding fraction is estimated from a level's moments:
   * BoundChebyshev, the paper's one-sided bound on E[x] and E[x^2]; or
   * BoundHamburger, the sharp upper bound on four moments (as in moment
   * shadow mapping), which is exact for up to three materials and never
   * looser than Chebyshev's. It needs a map of four moments: the mapper's
   * own map switches to four; a map set with SetOcclusionMap must have them.
   * Used by ambient occlusion and soft shadows. Default is BoundChebyshev.
   */
  void SetOcclusionBound(int bound);
  vtkGetMacro(OcclusionBound, int);
  void SetOcclusionBoundToChebyshev() { this->SetOcclusionBound(BoundChebyshev); }
  void SetOcclusionBoundToHamburger() { this->SetOcclusionBound(BoundHamburger); }
  ///@}

  ///@{
  /**
   * Sample along the normal averaged with the view vector, the paper's
   * view-dependent occlusion. Default is off.
   */
  void SetViewDependentOcclusion(bool enabled);
  vtkGetMacro(ViewDependentOcclusion, bool);
  vtkBooleanMacro(ViewDependentOcclusion, bool);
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
  ///@}

  ///@{
  /**
   * Shadows toward each light: ShadowNone; ShadowHard, a ray through the
   * scalar field that any isosurface crossing blocks (the paper's "HS");
   * or ShadowSoft, one ray that evaluates Chebyshev's bound on the map at a
   * level rising with the distance travelled, which imitates an area light
   * (section 4.3). A light's visibility scales its own diffuse and specular
   * terms. Default is ShadowNone.
   */
  void SetShadowMode(int mode);
  vtkGetMacro(ShadowMode, int);
  void SetShadowModeToNone() { this->SetShadowMode(ShadowNone); }
  void SetShadowModeToHard() { this->SetShadowMode(ShadowHard); }
  void SetShadowModeToSoft() { this->SetShadowMode(ShadowSoft); }
  ///@}

  ///@{
  /**
   * How much light a full shadow removes, from 0 to 1. Default is 1.
   */
  void SetShadowStrength(double strength);
  vtkGetMacro(ShadowStrength, double);
  ///@}

  ///@{
  /**
   * Size of the light for soft shadows, as the ratio of the penumbra's
   * width to the distance from the occluder: the map level used at distance
   * d has a sigma of about ShadowLightSize * d. 0 gives the sharpest shadow
   * the finest level allows. Default is 0.1.
   */
  void SetShadowLightSize(double size);
  vtkGetMacro(ShadowLightSize, double);
  ///@}

  ///@{
  /**
   * Step of the shadow rays, in world units. 0 picks half the smallest
   * voxel spacing for hard shadows and the finest level's sigma for soft
   * ones. Default is 0.
   */
  void SetShadowStepLength(double length);
  vtkGetMacro(ShadowStepLength, double);
  ///@}

  ///@{
  /**
   * Longest shadow ray, in world units; 0 marches until the ray leaves the
   * volume (or reaches a positional light). Default is 0.
   */
  void SetShadowMaximumDistance(double distance);
  vtkGetMacro(ShadowMaximumDistance, double);
  ///@}

  ///@{
  /**
   * Whether material that cropping or clipping planes remove still occludes
   * and casts shadows. Off: the mapper's own map is built from what is left
   * visible (rebuilt when the cropping or the planes move), and hard shadow
   * rays pass through removed space, so a cut face is lit as a free one.
   * On: the whole input occludes, for users who cut only to look inside. A
   * map given with SetOcclusionMap and fed by its own pipeline keeps its
   * input either way. Default is off.
   */
  void SetCutAwayMaterialOccludes(bool occludes);
  vtkGetMacro(CutAwayMaterialOccludes, bool);
  vtkBooleanMacro(CutAwayMaterialOccludes, bool);
  ///@}

  ///@{
  /**
   * Bisection steps that refine each isosurface hit between the samples
   * before and after the crossing. 0 keeps VTK's own hit, the sample after
   * the crossing: with occlusion and shadows off the mapper then draws what
   * VTK draws. Default is 8.
   */
  void SetNumberOfRefinementSteps(int steps);
  vtkGetMacro(NumberOfRefinementSteps, int);
  ///@}

  ///@{
  /**
   * The map the occlusion is read from. By default the mapper builds its own
   * from its input (start level, levels and storage of a default
   * vtkVarianceOcclusionMap); set one to choose those, or to share a map. The
   * mapper updates it before rendering and, if it has no input connection,
   * connects it to the mapper's input.
   */
  void SetOcclusionMap(vtkVarianceOcclusionMap* map);
  vtkVarianceOcclusionMap* GetOcclusionMap();
  ///@}

  /**
   * Map builds and shader builds since creation.
   */
  int GetNumberOfMapBuilds();
  int GetNumberOfShaderBuilds();

  /**
   * True once a shader build found a tag of VTK's template missing: the
   * mapper then renders as its superclass.
   */
  bool GetOcclusionInjectionFailed();

  void GPURender(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkVarianceOcclusionVolumeMapper();
  ~vtkVarianceOcclusionVolumeMapper() override;

  bool AmbientOcclusion = true;
  double OcclusionStrength = 1.0;
  int NumberOfOcclusionLevels = 4;
  double OcclusionOffsetScale = 2.0;
  int OcclusionCombineMode = CombineMaximum;
  int OcclusionThresholdMode = ThresholdHalfVoxelBelow;
  double OcclusionThresholdValue = 0.0;
  bool ViewDependentOcclusion = false;
  int OcclusionBound = BoundChebyshev;
  int OutputMode = OutputShaded;
  int NumberOfRefinementSteps = 8;
  int ShadowMode = ShadowNone;
  double ShadowStrength = 1.0;
  double ShadowLightSize = 0.1;
  double ShadowStepLength = 0.0;
  double ShadowMaximumDistance = 0.0;
  bool CutAwayMaterialOccludes = false;

  ///@{
  /**
   * The steps of GPURender, in order.
   */
  bool CanInjectOcclusion(vtkVolume* volume);
  void UpdateCuts(vtkVolume* volume);
  bool UpdateOcclusionMap(vtkVolume* volume);
  void ReplaceNonFiniteScalars();
  bool UploadLevels(vtkOpenGLRenderWindow* window);
  void UpdateLevelGeometry(vtkImageData* input);
  void UpdateColorTable(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);
  void FillFrameUniforms(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* input);
  void UpdateShaderStructure(vtkVolumeProperty* property, int components);
  void RenderThroughStandIn(vtkRenderer* renderer, vtkVolume* volume);
  ///@}

  /// The map's input when cuts apply: one component, what is cut away at
  /// its lowest value; remade only when the cuts or the data change.
  vtkImageData* GetVisibleInput(vtkImageData* input, vtkDataArray* scalars, int component);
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

#endif
