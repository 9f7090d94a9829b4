// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionAmbientVolume.h"

#include "vtkVarianceOcclusionFrameUniforms.h"
#include "vtkVarianceOcclusionLatticePass.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionOpenGL.h"
#include "vtkVarianceOcclusionParameters.h"
#if defined(__GNUC__)
#define VO_SHARED_ALWAYS_INLINE
#endif
#include "vtkVarianceOcclusionShaderFunctions.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedShortArray.h"
#include "vtkWeakPointer.h"

#include "vtkVarianceOcclusionAmbientVolumeFS.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <utility>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionAmbientVolume);

#if defined(__GNUC__)
#define VO_NOINLINE __attribute__((noinline))
#else
#define VO_NOINLINE
#endif

namespace
{
using Frame = vtkVarianceOcclusionFrameUniforms;
using Parameters = vtkVarianceOcclusionParameters;
namespace glsl = vtkVarianceOcclusionGLSL;

/// One level's moments as floats (four per voxel, zero past the stored
/// ones), placed on the input's index axes as GL's texture reads it:
/// linear between voxel centres, zero moments beyond the border. The
/// voxels are stored with Padding zero voxels around them, so that a read
/// anywhere needs no test of the border.
struct Level
{
  static constexpr int Padding = 2;
  std::vector<glm::vec4> Moments;
  int Dims[3] = { 0, 0, 0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double InverseSpacing[3] = { 1.0, 1.0, 1.0 };
  glm::vec3 Upper = glm::vec3(0.0f); // the dimensions, as floats
  size_t RowStride = 0, SliceStride = 0;

  bool Copy(vtkImageData* image)
  {
    vtkDataArray* moments = image ? image->GetPointData()->GetArray("Moments") : nullptr;
    if (!moments)
    {
      return false;
    }
    image->GetDimensions(this->Dims);
    image->GetOrigin(this->Origin);
    image->GetSpacing(this->Spacing);
    for (int a = 0; a < 3; ++a)
    {
      this->InverseSpacing[a] = 1.0 / this->Spacing[a];
      this->Upper[a] = static_cast<float>(this->Dims[a]);
    }
    const int stored = moments->GetNumberOfComponents();
    const int kept = std::min(stored, 4);
    auto* floats = vtkFloatArray::SafeDownCast(moments);
    auto* halves = vtkUnsignedShortArray::SafeDownCast(moments);
    if (!floats && !halves)
    {
      return false;
    }
    this->RowStride = static_cast<size_t>(this->Dims[0]) + 2 * Padding;
    this->SliceStride = this->RowStride * (static_cast<size_t>(this->Dims[1]) + 2 * Padding);
    this->Moments.assign(
      this->SliceStride * (static_cast<size_t>(this->Dims[2]) + 2 * Padding), glm::vec4(0.0f));
    const int nx = this->Dims[0], ny = this->Dims[1];
    vtkSMPTools::For(0, static_cast<vtkIdType>(ny) * this->Dims[2],
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType row = begin; row < end; ++row)
        {
          glm::vec4* out = this->Moments.data() +
            this->Index(0, static_cast<int>(row % ny), static_cast<int>(row / ny));
          for (int i = 0; i < nx; ++i)
          {
            const vtkIdType t = row * nx + i;
            for (int c = 0; c < kept; ++c)
            {
              out[i][c] = floats
                ? floats->GetValue(t * stored + c)
                : glm::unpackHalf1x16(static_cast<glm::uint16>(halves->GetValue(t * stored + c)));
            }
          }
        }
      });
    return true;
  }

  /// The storage index of voxel (i, j, k), each from -Padding.
  size_t Index(int i, int j, int k) const
  {
    return (static_cast<size_t>(k + Padding)) * this->SliceStride +
      static_cast<size_t>(j + Padding) * this->RowStride + static_cast<size_t>(i + Padding);
  }

  /// x (a point on the input's index axes) in this level's voxel
  /// coordinates.
  glm::vec3 VoxelCoordinates(const glm::dvec3& x) const
  {
    return glm::vec3((x[0] - this->Origin[0]) * this->InverseSpacing[0],
      (x[1] - this->Origin[1]) * this->InverseSpacing[1],
      (x[2] - this->Origin[2]) * this->InverseSpacing[2]);
  }

  /// Trilinear, as GL's linear filter; the moments at x (on the index axes
  /// of the level's origin and spacing).
  glm::vec4 Sample(const glm::dvec3& x) const
  {
    glm::vec4 moments;
    this->SampleAt(this->VoxelCoordinates(x), moments);
    return moments;
  }

  /// The moments at voxel coordinates c, in float as GL reads them. Both
  /// taps of a pair are read even at weight 0: the moments are finite.
  /// Not inlined: its caller then keeps the taps' arithmetic in vectors.
  VO_NOINLINE void SampleAt(const glm::vec3& c, glm::vec4& moments) const
  {
    // Beyond [-2, Dims] every tap is border, as at its ends: the padding.
    // There truncation is the floor. In this order NaN goes to -2.
    glm::vec3 clamped;
    for (int a = 0; a < 3; ++a)
    {
      clamped[a] = std::max(-2.0f, std::min(c[a], this->Upper[a]));
    }
    const glm::ivec3 lower = glm::ivec3(clamped + 2.0f) - 2;
    const glm::vec3 f = clamped - glm::vec3(lower);
    // The eight taps from one base, as four pairs along x.
    const size_t rowStride = this->RowStride;
    const size_t sliceStride = this->SliceStride;
    const glm::vec4* base = this->Moments.data() + this->Index(lower.x, lower.y, lower.z);
    auto along = [](const glm::vec4& a, const glm::vec4& b, float f) { return a + f * (b - a); };
    const glm::vec4 x00 = along(base[0], base[1], f.x);
    const glm::vec4 x10 = along(base[rowStride], base[rowStride + 1], f.x);
    const glm::vec4 x01 = along(base[sliceStride], base[sliceStride + 1], f.x);
    const glm::vec4 x11 =
      along(base[sliceStride + rowStride], base[sliceStride + rowStride + 1], f.x);
    moments = along(along(x00, x10, f.y), along(x01, x11, f.y), f.z);
  }
};

/// The rendered scalars' component at continuous index coordinates,
/// trilinear with the edges clamped, as VTK's volume texture reads it.
/// Both taps of a pair are read even at weight 0, which relies on the
/// mapper's finite copy of the scalars (ReplaceNonFiniteScalars).
template <typename ArrayT>
struct Field
{
  decltype(vtk::DataArrayValueRange(std::declval<ArrayT*>())) Values;
  int Components;
  int Component;
  int Dims[3];

  double Sample(const glm::dvec3& c) const
  {
    size_t index[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      const double clamped = std::max(0.0, std::min(c[a], static_cast<double>(this->Dims[a] - 1)));
      const int lower =
        std::min(static_cast<int>(std::floor(clamped)), std::max(this->Dims[a] - 2, 0));
      index[a] = static_cast<size_t>(lower);
      f[a] = clamped - lower;
    }
    // The upper taps, one voxel on (none along an axis one voxel thick).
    const size_t step[3] = { this->Dims[0] > 1 ? 1u : 0u,
      this->Dims[1] > 1 ? static_cast<size_t>(this->Dims[0]) : 0u,
      this->Dims[2] > 1 ? static_cast<size_t>(this->Dims[0]) * this->Dims[1] : 0u };
    const size_t base =
      (index[2] * this->Dims[1] + index[1]) * static_cast<size_t>(this->Dims[0]) + index[0];
    auto value = [&](size_t t)
    { return static_cast<double>(this->Values[t * this->Components + this->Component]); };
    auto row = [&](size_t t) { return value(t) + f[0] * (value(t + step[0]) - value(t)); };
    auto slice = [&](size_t t)
    {
      const double lower = row(t);
      return lower + f[1] * (row(t + step[1]) - lower);
    };
    const double lower = slice(base);
    return lower + f[2] * (slice(base + step[2]) - lower);
  }
};

/// The occlusion of one voxel, as vtkVarianceOcclusionAmbient.glsl
/// estimates it for a composite sample there.
struct Estimator
{
  const Frame& U;
  const std::vector<Level>& Levels;
  const std::vector<float>* OpacityTable;
  /// Per level, what does not depend on the voxel: the distance along a
  /// cone.
  float ConeDistance[Frame::MaximumLevels];
  /// The share of the tangent plane at each cone's level sample, in the
  /// order of Samples (cone by cone, level by level).
  float PlaneShare[vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones *
    Frame::MaximumLevels] = {};
  /// Per level, a cone's distance in that level's voxels along each axis.
  glm::vec3 ConeStep[Frame::MaximumLevels];
  /// Per ring cone, the cosine and sine of its azimuth.
  float AzimuthCosine[vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones] = {};
  float AzimuthSine[vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones] = {};

  Estimator(const Frame& u, const std::vector<Level>& levels, const std::vector<float>* table)
    : U(u)
    , Levels(levels)
    , OpacityTable(table)
  {
    const float ringCosine = glsl::vo_ringPolarCosine(u.NumberOfCones);
    for (int i = 0; i < u.OcclusionLevels; ++i)
    {
      const float sigma = u.LevelSigma[i];
      this->ConeDistance[i] = glsl::vo_coneDistance(u.NumberOfCones, sigma);
      // Every ring axis of a unit normal makes vo_ringPolarCosine's angle with it.
      const float central = glsl::vo_tangentPlaneShare(this->ConeDistance[i], sigma);
      const float ring = glsl::vo_tangentPlaneShare(this->ConeDistance[i] * ringCosine, sigma);
      for (int k = 0; k < u.NumberOfCones; ++k)
      {
        this->PlaneShare[k * u.OcclusionLevels + i] = k == 0 ? central : ring;
      }
      for (int a = 0; a < 3; ++a)
      {
        this->ConeStep[i][a] =
          static_cast<float>(this->ConeDistance[i] * levels[i].InverseSpacing[a]);
      }
    }
    for (int k = 1; k < u.NumberOfCones; ++k)
    {
      const float azimuth = glsl::vo_ringConeAzimuth(k, u.NumberOfCones);
      this->AzimuthCosine[k] = glm::cos(azimuth);
      this->AzimuthSine[k] = glm::sin(azimuth);
    }
  }

  /// The moments read along every cone, cone by cone, level by level.
  struct Samples
  {
    static constexpr int Size =
      vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones * Frame::MaximumLevels;
    glm::vec4 Moments[Size];
  };

  /// Estimate for each of the first @a n samples, in loops without branches
  /// (compiled without errno and trapping math, so that they vectorize).
  void Estimates(const Samples& m, int n, float t, float* fraction) const
  {
    if (this->U.OpacityMap)
    {
      for (int j = 0; j < n; ++j)
      {
        fraction[j] = glsl::vo_opacityMapFraction(
          m.Moments[j].x, this->U.MapNormalization[0], this->U.MapNormalization[1]);
      }
    }
    else if (this->U.Estimator == Parameters::EstimatorChebyshev)
    {
      const float minimumVariance = this->U.MinimumVariance;
      const float noise = this->U.VarianceNoise;
      for (int j = 0; j < n; ++j)
      {
        fraction[j] = glsl::vo_chebyshevBound(glm::vec2(m.Moments[j]), t, minimumVariance, noise);
      }
    }
    else
    {
      const float bias = this->U.MomentBias;
      const float blend = this->U.EstimatorBlend;
      for (int j = 0; j < n; ++j)
      {
        fraction[j] = glsl::vo_fourMomentEstimate(m.Moments[j], t, bias, blend);
      }
    }
  }

  /// vo_coneAxis(n, k), with the ring's azimuths found once.
  glm::vec3 ConeAxis(const glm::vec3& n, int k) const
  {
    return k == 0 ? n
                  : glsl::vo_ringConeAxis(
                      n, this->AzimuthCosine[k], this->AzimuthSine[k], this->U.NumberOfCones);
  }

  /// Estimates for one sample.
  float Estimate(const glm::vec4& m, float t) const
  {
    Samples one;
    one.Moments[0] = m;
    float fraction = 0.0f;
    this->Estimates(one, 1, t, &fraction);
    return fraction;
  }

  float AlongPath(float fraction, const glm::vec4& m, float length) const
  {
    if (!this->U.OpacityMap)
    {
      return fraction;
    }
    const float meanSquare = glsl::vo_opacityMapMeanSquare(
      glm::vec2(m), this->U.MapNormalization[0], this->U.MapNormalization[1]);
    return glsl::vo_opacityPathOcclusion(fraction, meanSquare, length, this->U.OpacityUnitDistance);
  }

  /// The occlusion of the cones about the unit normal n from x; with @a
  /// plane, less the share of the tangent plane filled by @a fill. Every
  /// cone's levels are read first and estimated together: the estimates,
  /// most of a voxel's cost, then vectorize.
  float Cones(const glm::dvec3& x, const glm::vec3& n, float t, bool plane, float fill) const
  {
    const int count = this->U.NumberOfCones;
    const int levels = this->U.OcclusionLevels;
    const int samples = count * levels;
    glm::vec3 axes[vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones];
    for (int k = 0; k < count; ++k)
    {
      axes[k] = this->ConeAxis(n, k);
    }
    Samples m;
    for (int i = 0; i < levels; ++i)
    {
      const glm::vec3 centre = this->Levels[i].VoxelCoordinates(x);
      for (int k = 0; k < count; ++k)
      {
        this->Levels[i].SampleAt(centre + axes[k] * this->ConeStep[i], m.Moments[k * levels + i]);
      }
    }
    float fraction[Samples::Size];
    this->Estimates(m, samples, t, fraction);
    if (plane)
    {
      for (int j = 0; j < samples; ++j)
      {
        fraction[j] = glsl::vo_beyondPlaneShare(fraction[j], this->PlaneShare[j], fill);
      }
    }
    float occlusion = 0.0f;
    for (int k = 0; k < count; ++k)
    {
      float cone = 0.0f;
      for (int i = 0; i < levels; ++i)
      {
        const int j = k * levels + i;
        float f = fraction[j];
        const float s = this->ConeDistance[i];
        f = this->AlongPath(f, m.Moments[j], i == 0 ? s : 0.5f * s);
        cone = glsl::vo_accumulateCone(cone, f);
      }
      occlusion += glsl::vo_coneWeight(k, count) * cone;
    }
    return occlusion;
  }

  float AlongNormal(const glm::dvec3& x, const glm::vec3& n, float t) const
  {
    const bool maximum = this->U.CombineMode == Parameters::CombineMaximum;
    float combined = 0.0f;
    int used = 0;
    for (int i = 0; i < this->U.OcclusionLevels; ++i)
    {
      const float offset = this->U.OffsetScale * this->U.LevelSigma[i];
      const glm::vec4 m = this->Levels[i].Sample(x + glm::dvec3(n) * static_cast<double>(offset));
      const float o = this->AlongPath(this->Estimate(m, t), m, offset);
      combined = glsl::vo_combineLevels(combined, o, maximum);
      ++used;
    }
    return glsl::vo_combinedOcclusion(combined, used, maximum);
  }

  float Opacity(double value) const
  {
    const std::vector<float>& table = *this->OpacityTable;
    const int n = static_cast<int>(table.size());
    if (n == 0)
    {
      return 1.0f;
    }
    const double width =
      std::max(static_cast<double>(this->U.ColorRange[1]) - this->U.ColorRange[0], 1e-30);
    const double u = std::max(0.0, std::min(1.0, (value - this->U.ColorRange[0]) / width));
    const double c = std::max(0.0, std::min(u * n - 0.5, n - 1.0));
    const int i = std::min(static_cast<int>(c), n - 1);
    const int j = std::min(i + 1, n - 1);
    const double f = c - i;
    return static_cast<float>((1.0 - f) * table[i] + f * table[j]);
  }

  /// @a gradient is along the unrotated frame's axes, the frame the cones'
  /// ring is laid out in.
  float Voxel(const glm::dvec3& x, double value, const glm::dvec3& gradient) const
  {
    const double thresholdValue =
      this->U.CompositeThresholdMode == Parameters::CompositeThresholdSampleValue
      ? value
      : static_cast<double>(this->U.CompositeThreshold);
    const float t = static_cast<float>(
      (thresholdValue - this->U.MapNormalization[0]) * this->U.MapNormalization[1]);
    const double length = glm::length(gradient);
    const bool cones = this->U.Sampling == Parameters::SamplingCones;
    if (!(length > 1e-12))
    {
      // No surface here: the whole sphere, as two hemispheres.
      const glm::vec3 up(0.0f, 0.0f, 1.0f);
      return cones
        ? 0.5f * (this->Cones(x, up, t, false, 1.0f) + this->Cones(x, -up, t, false, 1.0f))
        : 0.5f * (this->AlongNormal(x, up, t) + this->AlongNormal(x, -up, t));
    }
    const glm::vec3 n = glm::vec3(-gradient / length);
    if (!cones)
    {
      return this->AlongNormal(x, n, t);
    }
    const float fill = this->U.OpacityMap ? this->Opacity(value) : 1.0f;
    return this->Cones(x, n, t, true, fill);
  }
};

/// The occlusion of the lattice voxels wanted and not computed yet.
struct BuildWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const Estimator& estimator, vtkImageData* field, int component,
    const Level& lattice, const unsigned char* wanted, unsigned char* computed, float* out)
  {
    Field<ArrayT> f{ vtk::DataArrayValueRange(array), array->GetNumberOfComponents(), component,
      { 0, 0, 0 } };
    field->GetDimensions(f.Dims);
    double origin[3], spacing[3];
    field->GetOrigin(origin);
    field->GetSpacing(spacing);
    const int nx = lattice.Dims[0], ny = lattice.Dims[1], nz = lattice.Dims[2];
    vtkSMPTools::For(0, static_cast<vtkIdType>(ny) * nz,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType row = begin; row < end; ++row)
        {
          const int j = static_cast<int>(row % ny);
          const int k = static_cast<int>(row / ny);
          for (int i = 0; i < nx; ++i)
          {
            const size_t t = (static_cast<size_t>(k) * ny + j) * nx + i;
            if (computed[t] || !wanted[t])
            {
              continue;
            }
            const glm::dvec3 x(lattice.Origin[0] + i * lattice.Spacing[0],
              lattice.Origin[1] + j * lattice.Spacing[1],
              lattice.Origin[2] + k * lattice.Spacing[2]);
            glm::dvec3 c;
            for (int a = 0; a < 3; ++a)
            {
              c[a] = (x[a] - origin[a]) / spacing[a];
            }
            // The shader's vo_outwardNormal: one data voxel each way.
            glm::dvec3 gradient;
            for (int a = 0; a < 3; ++a)
            {
              glm::dvec3 step(0.0);
              step[a] = 1.0;
              gradient[a] =
                (f.Sample(c + step) - f.Sample(c - step)) / (2.0 * std::abs(spacing[a]));
            }
            out[t] = estimator.Voxel(x, f.Sample(c), gradient);
            computed[t] = 1;
          }
        }
      });
  }
};

}

//------------------------------------------------------------------------------
class vtkVarianceOcclusionAmbientVolume::vtkInternals
{
public:
  std::vector<Level> Levels;
  std::vector<double> LevelsSignature; // the map and build they were copied from
  std::vector<double> Signature;       // of what the computed voxels were computed with
  std::vector<unsigned char> Computed;
  std::vector<unsigned char> Wanted;
  bool Uploaded = false;
  // The GPU build: its program (for a number of levels), framebuffer, and
  // the window its texture lives in.
  bool OnGPU = false;
  double LatticeOrigin[3] = { 0.0, 0.0, 0.0 };
  double LatticeSpacing[3] = { 1.0, 1.0, 1.0 };
  vtkVarianceOcclusionLatticePass Pass;
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
};

//------------------------------------------------------------------------------
vtkVarianceOcclusionAmbientVolume::vtkVarianceOcclusionAmbientVolume()
  : Internals(new vtkInternals)
{
}
vtkVarianceOcclusionAmbientVolume::~vtkVarianceOcclusionAmbientVolume() = default;

//------------------------------------------------------------------------------
std::vector<double> vtkVarianceOcclusionAmbientVolume::Signature(const Inputs& inputs)
{
  const Frame& u = *inputs.Frame;
  vtkVarianceOcclusionMap* map = inputs.Map;
  // Pointers and times count as numbers: a new object or a modified one
  // rebuilds.
  std::vector<double> s = { static_cast<double>(reinterpret_cast<std::uintptr_t>(map)),
    static_cast<double>(map->GetNumberOfBuilds()),
    static_cast<double>(reinterpret_cast<std::uintptr_t>(inputs.Field)),
    static_cast<double>(reinterpret_cast<std::uintptr_t>(inputs.Scalars)),
    static_cast<double>(inputs.Scalars->GetMTime()), static_cast<double>(inputs.Component),
    static_cast<double>(u.OcclusionLevels), static_cast<double>(u.OffsetScale),
    static_cast<double>(u.CombineMode), static_cast<double>(u.Estimator),
    static_cast<double>(u.EstimatorBlend), static_cast<double>(u.Sampling),
    static_cast<double>(u.NumberOfCones), static_cast<double>(u.MomentBias),
    static_cast<double>(u.MinimumVariance), static_cast<double>(u.VarianceNoise),
    static_cast<double>(u.MapNormalization[0]), static_cast<double>(u.MapNormalization[1]),
    static_cast<double>(u.OpacityMap), static_cast<double>(u.CompositeThresholdMode) };
  // The threshold, the unit distance and the opacity table matter only
  // where they are read.
  if (u.OpacityMap)
  {
    s.push_back(u.OpacityUnitDistance);
    if (u.Sampling == Parameters::SamplingCones && inputs.OpacityTable)
    {
      s.push_back(u.ColorRange[0]);
      s.push_back(u.ColorRange[1]);
      s.insert(s.end(), inputs.OpacityTable->begin(), inputs.OpacityTable->end());
    }
  }
  else if (u.CompositeThresholdMode != Parameters::CompositeThresholdSampleValue)
  {
    s.push_back(u.CompositeThreshold);
  }
  for (int i = 0; i < u.OcclusionLevels; ++i)
  {
    s.push_back(u.LevelSigma[i]);
  }
  return s;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionAmbientVolume::Build(const Inputs& inputs)
{
  vtkInternals& in = *this->Internals;
  const Frame& u = *inputs.Frame;
  std::vector<double> signature = this->Signature(inputs);
  if (!this->Volume || signature != in.Signature)
  {
    in.Signature.clear();
    // The levels' float copies are kept while the map's build is: a drag
    // that moves the threshold copies nothing.
    const std::vector<double> levelsSignature = { signature[0], signature[1],
      static_cast<double>(std::max(u.OcclusionLevels, 1)) };
    if (levelsSignature != in.LevelsSignature)
    {
      in.LevelsSignature.clear();
      in.Levels.assign(std::max(u.OcclusionLevels, 1), Level());
      for (int i = 0; i < static_cast<int>(in.Levels.size()); ++i)
      {
        if (!in.Levels[i].Copy(inputs.Map->GetLevel(i)))
        {
          vtkErrorMacro("The occlusion map has no level " << i << " on the CPU to precompute the "
                                                          << "composite occlusion from.");
          in.Levels.clear();
          this->Volume = nullptr;
          return false;
        }
      }
      in.LevelsSignature = levelsSignature;
    }
    const Level& lattice = in.Levels[0];
    const vtkIdType count =
      static_cast<vtkIdType>(lattice.Dims[0]) * lattice.Dims[1] * lattice.Dims[2];
    vtkNew<vtkFloatArray> values;
    values->SetName("Occlusion");
    values->SetNumberOfTuples(count);
    values->FillValue(0.0f);
    this->Volume = vtkSmartPointer<vtkImageData>::New();
    this->Volume->SetDimensions(lattice.Dims);
    this->Volume->SetOrigin(lattice.Origin);
    this->Volume->SetSpacing(lattice.Spacing);
    this->Volume->GetPointData()->SetScalars(values);
    in.Computed.assign(count, 0);
    in.Signature = std::move(signature);
  }
  const Level& lattice = in.Levels[0];
  const size_t count = in.Computed.size();

  // The voxels a drawn sample may read; all of them without a mask.
  const bool masked = inputs.Visible && inputs.Visible->size() == count;
  in.Wanted.assign(count, 1);
  if (masked)
  {
    in.Wanted = *inputs.Visible;
  }
  vtkIdType missing = 0;
  for (size_t t = 0; t < count; ++t)
  {
    missing += in.Wanted[t] && !in.Computed[t] ? 1 : 0;
  }
  this->NumberOfVoxelsComputed = missing;
  if (missing == 0)
  {
    return true;
  }
  float* out =
    vtkFloatArray::SafeDownCast(this->Volume->GetPointData()->GetScalars())->GetPointer(0);
  static const std::vector<float> noTable;
  const Estimator estimator(u, in.Levels, inputs.OpacityTable ? inputs.OpacityTable : &noTable);
  BuildWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(inputs.Scalars, worker, estimator, inputs.Field,
        inputs.Component, lattice, in.Wanted.data(), in.Computed.data(), out))
  {
    worker(inputs.Scalars, estimator, inputs.Field, inputs.Component, lattice, in.Wanted.data(),
      in.Computed.data(), out);
  }
  this->Volume->Modified();
  in.Uploaded = false;
  ++this->NumberOfBuilds;
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionAmbientVolume::CreateTexture(
  vtkOpenGLRenderWindow* window, const int dims[3], const void* data)
{
  const int maximumSize = vtkTextureObject::GetMaximumTextureSize3D(window);
  if (maximumSize > 0 && std::max({ dims[0], dims[1], dims[2] }) > maximumSize)
  {
    vtkErrorMacro("The composite occlusion volume is "
      << dims[0] << " x " << dims[1] << " x " << dims[2]
      << ", larger than this GL's 3-D texture limit of " << maximumSize << ".");
    return false;
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  vtkTextureObject* texture = this->Texture;
  texture->SetContext(window);
  vtkVarianceOcclusionLatticePass::SetVolumeTextureLayout(texture, GL_R32F, GL_RED);
  if (!texture->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, const_cast<void*>(data)))
  {
    vtkErrorMacro("Could not create the composite occlusion volume's texture.");
    return false;
  }
  this->Internals->Window = window;
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionAmbientVolume::Upload(vtkOpenGLRenderWindow* window)
{
  int dims[3];
  this->Volume->GetDimensions(dims);
  return this->CreateTexture(
    window, dims, this->Volume->GetPointData()->GetScalars()->GetVoidPointer(0));
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionAmbientVolume::BuildOnGPU(
  const Inputs& inputs, vtkOpenGLRenderWindow* window)
{
  vtkInternals& in = *this->Internals;
  const Frame& u = *inputs.Frame;
  const int* dims = inputs.LatticeDimensions;
  std::vector<double> signature = this->Signature(inputs);
  signature.push_back(-1.0 - inputs.GPUBuild);
  signature.insert(signature.end(), dims, dims + 3);
  const bool onWindow =
    this->Texture && this->Texture->GetContext() == window && this->Texture->GetHandle() != 0;
  this->NumberOfVoxelsComputed = 0;
  if (in.OnGPU && onWindow && signature == in.Signature)
  {
    return true;
  }
  in.Signature.clear();
  in.OnGPU = false;
  this->Volume = nullptr;
  if (!this->CreateTexture(window, dims, nullptr))
  {
    return false;
  }
  vtkVarianceOcclusionLatticePass::Sources sources;
  sources.LevelTextures = inputs.LevelTextures;
  sources.ColorTable = inputs.ColorTable;
  sources.Scalars = inputs.ScalarsTexture;
  sources.ScalarsTexelShift = inputs.ScalarsTexelShift;
  sources.ScalarsTexelScale = inputs.ScalarsTexelScale;
  inputs.Field->GetDimensions(sources.FieldDimensions);
  inputs.Field->GetOrigin(sources.FieldOrigin);
  inputs.Field->GetSpacing(sources.FieldSpacing);
  std::copy_n(inputs.LatticeOrigin, 3, sources.LatticeOrigin);
  std::copy_n(inputs.LatticeSpacing, 3, sources.LatticeSpacing);
  std::string error;
  if (!in.Pass.Render(
        window, vtkVarianceOcclusionAmbientVolumeFS, "", u, sources, this->Texture,
        [](vtkShaderProgram*) {}, error))
  {
    vtkErrorMacro("The composite occlusion volume's GPU build failed: " << error << ".");
    return false;
  }
  in.Signature = std::move(signature);
  in.OnGPU = true;
  in.Uploaded = true;
  this->NumberOfVoxelsComputed = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  ++this->NumberOfBuilds;
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionAmbientVolume::GetBuiltOnGPU()
{
  return this->Internals->OnGPU;
}

//------------------------------------------------------------------------------
vtkImageData* vtkVarianceOcclusionAmbientVolume::GetVolume()
{
  vtkInternals& in = *this->Internals;
  if (!this->Volume && in.OnGPU && this->Texture && this->Texture->GetHandle() != 0 && in.Window)
  {
    in.Window->MakeCurrent();
    const int dims[3] = { static_cast<int>(this->Texture->GetWidth()),
      static_cast<int>(this->Texture->GetHeight()), static_cast<int>(this->Texture->GetDepth()) };
    vtkNew<vtkFloatArray> values;
    values->SetName("Occlusion");
    values->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
    this->Texture->Bind();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RED, GL_FLOAT, values->GetVoidPointer(0));
    this->Texture->Deactivate();
    this->Volume = vtkSmartPointer<vtkImageData>::New();
    this->Volume->SetDimensions(dims);
    this->Volume->GetPointData()->SetScalars(values);
  }
  if (this->Volume && in.OnGPU)
  {
    this->Volume->SetOrigin(in.LatticeOrigin);
    this->Volume->SetSpacing(in.LatticeSpacing);
  }
  return this->Volume;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionAmbientVolume::Update(const Inputs& inputs, vtkOpenGLRenderWindow* window)
{
  if (!inputs.Frame || !inputs.Map || !inputs.Field || !inputs.Scalars)
  {
    vtkErrorMacro("The composite occlusion volume needs a frame, a map and the rendered scalars.");
    return false;
  }
  vtkInternals& in = *this->Internals;
  if (inputs.ScalarsTexture)
  {
    if (static_cast<int>(inputs.LevelTextures.size()) < inputs.Frame->NumberOfLevels ||
      !inputs.ColorTable)
    {
      vtkErrorMacro("The composite occlusion volume's GPU build needs the level textures and "
                    "the color table.");
      return false;
    }
    std::copy_n(inputs.LatticeOrigin, 3, in.LatticeOrigin);
    std::copy_n(inputs.LatticeSpacing, 3, in.LatticeSpacing);
    return this->BuildOnGPU(inputs, window);
  }
  if (in.OnGPU)
  {
    in.OnGPU = false;
    in.Signature.clear();
    this->Volume = nullptr;
  }
  if (!this->Build(inputs))
  {
    return false;
  }
  const bool onWindow =
    this->Texture && this->Texture->GetContext() == window && this->Texture->GetHandle() != 0;
  if (!in.Uploaded || !onWindow)
  {
    in.Uploaded = this->Upload(window);
  }
  return in.Uploaded;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionAmbientVolume::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  vtkInternals& in = *this->Internals;
  in.Uploaded = false;
  in.Pass.ReleaseGraphicsResources(window);
  if (in.OnGPU)
  {
    // Its values lived in the texture alone.
    in.OnGPU = false;
    in.Signature.clear();
    this->Volume = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionAmbientVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  int dims[3] = { 0, 0, 0 };
  if (this->Volume)
  {
    this->Volume->GetDimensions(dims);
  }
  os << indent << "Dimensions: " << dims[0] << " x " << dims[1] << " x " << dims[2] << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
  os << indent << "NumberOfVoxelsComputed: " << this->NumberOfVoxelsComputed << "\n";
  os << indent << "Uploaded: " << (this->Internals->Uploaded ? "yes" : "no") << "\n";
}
VTK_ABI_NAMESPACE_END
