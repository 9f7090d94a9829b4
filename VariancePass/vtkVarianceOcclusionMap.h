// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionMap
 * @brief   Builds the filterable variance occlusion map of a scalar volume.
 *
 * The preprocessing of Penner and Mitchell, "Isosurface Ambient Occlusion and
 * Soft Shadows with Filterable Occlusion Maps" (2008), sections 3.4 and 4.1:
 * the input scalars, normalised to [0, 1] by their finite range, and their
 * moments (x, x^2; optionally x^3, x^4) blurred into a pyramid of levels,
 * each half the resolution of the one before and with a Gaussian footprint
 * twice as wide: GetLevelSigma(L) = 2^(StartLevel + L) * max(spacing), the
 * same along every axis. A renderer estimates from a level the fraction of
 * a point's neighbourhood above any isovalue, without rebuilding.
 *
 * The output is a vtkMultiBlockDataSet with one vtkImageData per level that
 * overlays the input: the point array "Moments" (float, or float16 bits in
 * unsigned short), and "ScalarShift", "ScalarScale" and "KernelSigma" in
 * its field data. It is rebuilt only when the input or a property of this
 * filter changes (GetNumberOfBuilds). NaN and -Inf count as the lowest
 * finite value, +Inf as the highest, with a warning; bad input fails with
 * an error and an empty output.
 *
 * Multi-threaded with vtkSMPTools (AVX2 loops where the CPU has them), with
 * progress events and AbortExecute. With a controller of several processes,
 * each builds over its piece and ghost layers the levels that fit in them,
 * and all share the coarser ones, as a serial build of the whole volume
 * would make them (GetFirstGlobalLevel). The kernels, the memory and the
 * distributed build are in docs/design.md.
 *
 * @sa vtkVarianceOcclusionVolumeMapper vtkVarianceOcclusionParameters
 * vtkMultiProcessController
 */

#ifndef vtkVarianceOcclusionMap_h
#define vtkVarianceOcclusionMap_h

#include "vtkFiltersVarianceOcclusionModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN

#include <memory> // For std::unique_ptr

VTK_ABI_NAMESPACE_BEGIN
class vtkImageData;
class vtkMultiProcessController;

class VTKFILTERSVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionMap
  : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkVarianceOcclusionMap* New();
  vtkTypeMacro(vtkVarianceOcclusionMap, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum StartLevels
  {
    FullResolution = 0,
    HalfResolution = 1,
    QuarterResolution = 2
  };

  enum StorageTypes
  {
    Float32 = 0,
    Float16 = 1
  };

  ///@{
  /**
   * Which component of multi-component scalars to build the map from. The
   * array is the active point scalars unless SetInputArrayToProcess(0, 0, 0,
   * vtkDataObject::FIELD_ASSOCIATION_POINTS, name) selects another.
   * Default is 0.
   */
  vtkSetClampMacro(InputComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(InputComponent, int);
  ///@}

  ///@{
  /**
   * Resolution of level 0 relative to the input: full, 1/2 or 1/4.
   * Default is HalfResolution, as in the paper.
   */
  vtkSetClampMacro(StartLevel, int, FullResolution, QuarterResolution);
  vtkGetMacro(StartLevel, int);
  void SetStartLevelToFullResolution() { this->SetStartLevel(FullResolution); }
  void SetStartLevelToHalfResolution() { this->SetStartLevel(HalfResolution); }
  void SetStartLevelToQuarterResolution() { this->SetStartLevel(QuarterResolution); }
  ///@}

  ///@{
  /**
   * Number of levels in the pyramid. Default is 4.
   */
  vtkSetClampMacro(NumberOfLevels, int, 1, 8);
  vtkGetMacro(NumberOfLevels, int);
  ///@}

  ///@{
  /**
   * Number of moments stored per voxel: 2 (E[x], E[x^2], the paper's map,
   * enough for Chebyshev's bound) or 4 (up to E[x^4], for the four-moment
   * estimators); 3 rounds up to 4. Default is 4, what the mapper's default
   * estimator reads; 2 halves the memory.
   */
  void SetNumberOfMoments(int count);
  vtkGetMacro(NumberOfMoments, int);
  ///@}

  ///@{
  /**
   * The range the scalars are normalised over, instead of their finite
   * range, when its first value is below its second: e.g. [0, 1] for a map
   * of opacities, whose zero must stay zero so that the space outside the
   * volume (zero moments) occludes nothing. Values outside it are not
   * clamped. Default is (0, -1): the scalars' finite range.
   */
  vtkSetVector2Macro(NormalizationRange, double);
  vtkGetVector2Macro(NormalizationRange, double);
  ///@}

  ///@{
  /**
   * Storage of the levels: Float32 or Float16 (half the memory, about 3
   * decimal digits). Default is Float32.
   */
  vtkSetClampMacro(StorageType, int, Float32, Float16);
  vtkGetMacro(StorageType, int);
  void SetStorageTypeToFloat32() { this->SetStorageType(Float32); }
  void SetStorageTypeToFloat16() { this->SetStorageType(Float16); }
  ///@}

  ///@{
  /**
   * The largest map, in bytes (levels plus working buffers), that a build may
   * allocate; a larger one fails with an error instead of exhausting memory.
   * The check runs before anything is allocated or read. 0 means the
   * machine's physical memory. Default is 0.
   */
  vtkSetClampMacro(MaximumMemorySize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumMemorySize, double);
  ///@}

  ///@{
  /**
   * The processes among which the volume is distributed. With more than one
   * process every process must update the map together (the build is
   * collective) and the map is one across them (see the class
   * documentation). nullptr, or one process, builds serially. The global
   * controller is never taken implicitly. Default is nullptr.
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * The point extent of the whole distributed volume. An empty extent (a
   * minimum above its maximum) takes the input pipeline's WHOLE_EXTENT, or
   * the input's extent when the input has no pipeline. Used only with a
   * controller of more than one process. Default is (0, -1, 0, -1, 0, -1).
   */
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  ///@}

  ///@{
  /**
   * The point extent this process owns, inside its input's extent: what is
   * outside is ghost layers. An empty extent takes the bounding box of the
   * points that the input's point ghost array ("vtkGhostType") does not mark
   * as duplicate, else of the cells its cell ghost array does not mark,
   * else the input's whole extent (no ghost layers: then every level is
   * global). Used only with a controller of more than one process. Default
   * is (0, -1, 0, -1, 0, -1).
   */
  vtkSetVector6Macro(PieceExtent, int);
  vtkGetVector6Macro(PieceExtent, int);
  ///@}

  ///@{
  /**
   * The first level built over the whole extent in a distributed build; -1
   * (automatic) takes AutomaticFirstGlobalLevel where that is 0 or more,
   * else chooses it by the reach rule of the class documentation, from the
   * ghost width. A level at or above 0 makes that level and the coarser ones
   * global, but never fewer than the rule does; 0 makes every level global
   * (exact everywhere, the most memory and communication); 8 (or any level
   * past the last) is the reach rule alone, whatever
   * AutomaticFirstGlobalLevel says. Default is -1.
   */
  vtkSetClampMacro(FirstGlobalLevel, int, -1, 8);
  vtkGetMacro(FirstGlobalLevel, int);
  ///@}

  ///@{
  /**
   * What FirstGlobalLevel -1 (automatic) stands for: -1 the reach rule
   * alone, a level at or above 0 that level (never fewer global levels than
   * the rule). Ignored when FirstGlobalLevel is set to 0 or more.
   * vtkVarianceOcclusionVolumeMapper sets it to 0 on its map while soft
   * shadows are on and the volume is distributed (soft shadows march past
   * the brick and its ghost layers, where only global levels hold the
   * serial map), and back to -1 otherwise. Default is -1.
   */
  vtkSetClampMacro(AutomaticFirstGlobalLevel, int, -1, 8);
  vtkGetMacro(AutomaticFirstGlobalLevel, int);
  ///@}

  /**
   * The first global level of the last build: GetNumberOfBuiltLevels() for a
   * serial build.
   */
  int GetBuiltFirstGlobalLevel() { return this->BuiltFirstGlobalLevel; }

  /**
   * The narrowest ghost width, in input voxels, that the last distributed
   * build found on any process (VTK_INT_MAX when no piece has an interior
   * face, 0 for a serial build).
   */
  int GetBuiltGhostWidth() { return this->BuiltGhostWidth; }

  ///@{
  /**
   * The whole and piece extents of the last distributed build (what the
   * defaults resolved to); empty for a serial build.
   */
  vtkGetVector6Macro(BuiltWholeExtent, int);
  vtkGetVector6Macro(BuiltPieceExtent, int);
  ///@}

  /**
   * Bytes this process sent in the collectives of the last build (what it
   * receives is the same): the range, the piece extents and the global
   * level's all-reduce, (levelVoxels x moments) doubles.
   */
  double GetCommunicationSize() { return this->CommunicationSize; }

  /**
   * The ghost width, in voxels of the finest spacing, that keeps the first
   * @a localLevels levels of a map of @a startLevel local on isotropic data:
   * 5 sigma of the last of them, 5 x 2^(startLevel + localLevels - 1).
   */
  static int GetGhostWidthForLocalLevels(int startLevel, int localLevels);

  /**
   * The levels of the last successful build (0 when it failed or none ran).
   */
  int GetNumberOfBuiltLevels();

  /**
   * Level @a level of the last build, or nullptr. Same as block @a level of
   * the output.
   */
  vtkImageData* GetLevel(int level);

  ///@{
  /**
   * The normalisation of the last build: normalised = (value - shift) * scale.
   * For a constant volume the scale is 1 and every voxel maps to 0.
   */
  double GetScalarShift() { return this->ScalarShift; }
  double GetScalarScale() { return this->ScalarScale; }
  double NormalizeValue(double value) { return (value - this->ScalarShift) * this->ScalarScale; }
  double DenormalizeValue(double normalized)
  {
    return normalized / this->ScalarScale + this->ScalarShift;
  }
  ///@}

  /**
   * Prepares the map of @a input for a builder elsewhere, such as
   * vtkVarianceOcclusionGPUMapBuilder, so that the normalisation, the level
   * sizes and the kernels are computed once, here: checks the input as a
   * build does, computes the normalisation (with the same non-finite rules)
   * and plans the levels, but builds nothing and does not count as a build.
   * Afterwards GetScalarShift, GetScalarScale, GetNumberOfPlannedLevels,
   * GetLevelDimensions, GetLevelSpacing, GetLevelSigma and GetLevelKernel
   * describe the map a build of @a input would make, and this object holds
   * no levels (GetNumberOfBuiltLevels is 0; it is marked modified, so that
   * the next Update builds them again). Returns the selected scalars
   * (read component GetInputComponent()), or nullptr after an error.
   */
  vtkDataArray* PlanBuild(vtkImageData* input);

  /**
   * Levels of the last build or PlanBuild.
   */
  int GetNumberOfPlannedLevels();

  ///@{
  /**
   * Dimensions and spacing of level @a level of the last build or PlanBuild;
   * false when there is no such level.
   */
  bool GetLevelDimensions(int level, int dims[3]);
  bool GetLevelSpacing(int level, double spacing[3]);
  ///@}

  /**
   * World-space standard deviation of the Gaussian footprint of a level:
   * 2^(StartLevel + level) times the largest input spacing.
   */
  double GetLevelSigma(int level);

  /**
   * The 1-D kernel that level @a level applies along @a axis at its own
   * resolution (odd length, symmetric, sums to 1), after its halving. Exposed
   * so that tests can build an independent reference.
   */
  int GetLevelKernel(int level, int axis, double* weights, int maximumLength);

  /**
   * Bytes held by the levels of the last build (not counting the reusable
   * working buffers, see GetWorkingMemorySize).
   */
  size_t GetMapMemorySize();

  /**
   * Bytes held by the working buffers that are kept between builds.
   */
  size_t GetWorkingMemorySize();

  /**
   * Non-finite voxels met by the last build.
   */
  vtkIdType GetNumberOfNonFiniteValues() { return this->NumberOfNonFiniteValues; }

  /**
   * How many times the map was built since this object was created.
   */
  int GetNumberOfBuilds() { return this->NumberOfBuilds; }

  /**
   * Free the working buffers (they are otherwise kept to make rebuilds fast).
   */
  void ReleaseWorkingMemory();

protected:
  vtkVarianceOcclusionMap();
  ~vtkVarianceOcclusionMap() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int InputComponent = 0;
  int StartLevel = HalfResolution;
  int NumberOfLevels = 4;
  int NumberOfMoments = 4;
  int StorageType = Float32;
  double MaximumMemorySize = 0.0;
  vtkMultiProcessController* Controller = nullptr;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int FirstGlobalLevel = -1;
  int AutomaticFirstGlobalLevel = -1;
  int BuiltFirstGlobalLevel = 0;
  int BuiltGhostWidth = 0;
  int BuiltWholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int BuiltPieceExtent[6] = { 0, -1, 0, -1, 0, -1 };
  double CommunicationSize = 0.0;
  double NormalizationRange[2] = { 0.0, -1.0 };

  double ScalarShift = 0.0;
  double ScalarScale = 1.0;
  vtkIdType NumberOfNonFiniteValues = 0;
  int NumberOfBuilds = 0;

private:
  /// The checks and the plan that a build and PlanBuild share.
  bool CheckAndPlan(vtkImageData* input, vtkDataArray* scalars, int association);
  /// The normalisation from a finite range and a count of non-finite values.
  bool SetNormalization(const double range[2], vtkIdType nonFinite);
  /// The owned point extent of a distributed build's input (PieceExtent's
  /// default rules).
  void FindPieceExtent(vtkImageData* input, int piece[6]);

  vtkVarianceOcclusionMap(const vtkVarianceOcclusionMap&) = delete;
  void operator=(const vtkVarianceOcclusionMap&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

VTK_ABI_NAMESPACE_END
#endif
