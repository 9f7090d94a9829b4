// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The occlusion volume's CPU build: the reads of the map's levels, the
// estimates along the cones, and the loop over the lattice's voxels.
//
// vtkVarianceOcclusionAmbientVolume.cxx includes this file once per
// instruction set, each time in a namespace of its own within its
// anonymous one (the baseline; AVX2 and AVX-512 where GCC builds for x86),
// and picks one at run time. It therefore includes nothing, and finds
// Level, Frame, Parameters and glsl in that file. Every build gives the
// same floats: none contracts to fused multiply-adds, and vectors of any
// width round as scalars do.
//
// VO_KERNEL_TAP_PAIRS, 1 or 0, says whether the reads go two samples to a
// vector of eight floats (GCC's vector extension; for the AVX kernels).

/// The eight taps from @a base, as four pairs along x, weighted by @a f.
/// Both taps of a pair are read even at weight 0: the moments are finite.
/// Not inlined: its caller then keeps the taps' arithmetic in vectors.
VO_NOINLINE void Taps(const glm::vec4* base, size_t rowStride, size_t sliceStride,
  const glm::vec3& f, glm::vec4& moments)
{
  auto along = [](const glm::vec4& a, const glm::vec4& b, float w) { return a + w * (b - a); };
  const glm::vec4 x00 = along(base[0], base[1], f.x);
  const glm::vec4 x10 = along(base[rowStride], base[rowStride + 1], f.x);
  const glm::vec4 x01 = along(base[sliceStride], base[sliceStride + 1], f.x);
  const glm::vec4 x11 =
    along(base[sliceStride + rowStride], base[sliceStride + rowStride + 1], f.x);
  moments = along(along(x00, x10, f.y), along(x01, x11, f.y), f.z);
}

#if VO_KERNEL_TAP_PAIRS
/// Two samples' eight taps at once, one sample in each half of a vector of
/// eight floats: the same arithmetic as Taps, lane by lane.
typedef float TapPair __attribute__((vector_size(32)));
typedef float TapHalf __attribute__((vector_size(16)));
// Vectors pass by reference only, so that none wider than SSE's crosses a
// call whose convention depends on the target (GCC's -Wpsabi).
VO_NOINLINE void TapsOfTwo(const glm::vec4* const base[2], const size_t rowStride[2],
  const size_t sliceStride[2], const float weights[2][3], glm::vec4 moments[2])
{
  const auto pair = [&](size_t offset0, size_t offset1, TapPair& taps)
  {
    TapHalf first, second;
    std::memcpy(&first, base[0] + offset0, sizeof(first));
    std::memcpy(&second, base[1] + offset1, sizeof(second));
    taps = __builtin_shufflevector(first, second, 0, 1, 2, 3, 4, 5, 6, 7);
  };
  const auto weight = [&](int a, TapPair& w)
  {
    const float w0 = weights[0][a], w1 = weights[1][a];
    w = TapPair{ w0, w0, w0, w0, w1, w1, w1, w1 };
  };
  // a + w (b - a), into a.
  const auto along = [](TapPair& a, const TapPair& b, const TapPair& w) { a += w * (b - a); };
  TapPair fx, fy, fz;
  weight(0, fx);
  weight(1, fy);
  weight(2, fz);
  const size_t r0 = rowStride[0], r1 = rowStride[1], s0 = sliceStride[0], s1 = sliceStride[1];
  const size_t first[4][2] = { { 0, 0 }, { r0, r1 }, { s0, s1 }, { s0 + r0, s1 + r1 } };
  TapPair row[4];
  for (int p = 0; p < 4; ++p)
  {
    TapPair next;
    pair(first[p][0], first[p][1], row[p]);
    pair(first[p][0] + 1, first[p][1] + 1, next);
    along(row[p], next, fx);
  }
  along(row[0], row[1], fy);
  along(row[2], row[3], fy);
  along(row[0], row[2], fz);
  std::memcpy(&moments[0], &row[0], sizeof(moments[0]));
  std::memcpy(&moments[1], reinterpret_cast<const char*>(&row[0]) + 16, sizeof(moments[1]));
}
#endif

/// The base tap and weights of voxel coordinates c in a level of
/// dimensions @a upper. Beyond [-2, Dims] every tap is border, as at its
/// ends: the padding. There truncation is the floor. In this order NaN
/// goes to -2.
inline int LowerTap(float c, float upper, float& weight)
{
  const float clamped = std::max(-2.0f, std::min(c, upper));
  const int lower = static_cast<int>(clamped + 2.0f) - 2;
  weight = clamped - static_cast<float>(lower);
  return lower;
}

/// The moments of @a level at voxel coordinates c, in float as GL reads
/// them.
void SampleAt(const Level& level, const glm::vec3& c, glm::vec4& moments)
{
  int lower[3];
  glm::vec3 f;
  for (int a = 0; a < 3; ++a)
  {
    lower[a] = LowerTap(c[a], level.Upper[a], f[a]);
  }
  Taps(level.Moments.data() + level.Index(lower[0], lower[1], lower[2]), level.RowStride,
    level.SliceStride, f, moments);
}

/// Trilinear, as GL's linear filter; the moments of @a level at x (on the
/// index axes of the level's origin and spacing).
glm::vec4 Sample(const Level& level, const glm::dvec3& x)
{
  glm::vec4 moments;
  SampleAt(level, level.VoxelCoordinates(x), moments);
  return moments;
}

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

  /// The value at c, as Sample gives it. Where c is a voxel inside the
  /// field (the level-0 lattice lies on every second voxel), Sample's
  /// weights of 0 would change nothing: the voxel is read directly.
  double Value(const glm::dvec3& c) const
  {
    size_t index[3];
    for (int a = 0; a < 3; ++a)
    {
      const double lower = std::floor(c[a]);
      if (lower != c[a] || lower < 0.0 || lower > this->Dims[a] - 1.0)
      {
        return this->Sample(c);
      }
      index[a] = static_cast<size_t>(lower);
    }
    const size_t t =
      (index[2] * this->Dims[1] + index[1]) * static_cast<size_t>(this->Dims[0]) + index[0];
    return static_cast<double>(this->Values[t * this->Components + this->Component]);
  }
};

/// The gradient of level 0's mean at its voxel (i, j, k), along the
/// unrotated frame's axes, as vo_neighbourhoodNormal finds it: central
/// differences one voxel each way, zero past the border (the padding), and
/// zero where the neighbourhood is flat.
inline glm::dvec3 NeighbourhoodGradient(const Level& level, int i, int j, int k)
{
  const glm::vec4* m = level.Moments.data() + level.Index(i, j, k);
  const size_t step[3] = { 1u, level.RowStride, level.SliceStride };
  glm::vec3 difference;
  for (int a = 0; a < 3; ++a)
  {
    difference[a] = m[step[a]].x - (m - step[a])->x;
  }
  if (!(glm::length(difference) > glsl::vo_flatNeighbourhood()))
  {
    return glm::dvec3(0.0);
  }
  glm::dvec3 gradient;
  for (int a = 0; a < 3; ++a)
  {
    gradient[a] = difference[a] / (2.0 * level.Spacing[a]);
  }
  return gradient;
}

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
  /// Per sample, in the order of Samples, its level's storage: the read of
  /// every sample of a voxel then runs as one loop over arrays.
  static constexpr int MaximumSamples =
    vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones * Frame::MaximumLevels;
  const glm::vec4* SampleMoments[MaximumSamples] = {};
  float SampleUpper[3][MaximumSamples] = {};
  int SampleRowStride[MaximumSamples] = {};
  int SampleSliceStride[MaximumSamples] = {};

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
        const int j = k * u.OcclusionLevels + i;
        this->PlaneShare[j] = k == 0 ? central : ring;
        this->SampleMoments[j] = levels[i].Moments.data();
        for (int a = 0; a < 3; ++a)
        {
          this->SampleUpper[a][j] = levels[i].Upper[a];
        }
        this->SampleRowStride[j] = static_cast<int>(levels[i].RowStride);
        this->SampleSliceStride[j] = static_cast<int>(levels[i].SliceStride);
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
    // One array per moment: the estimates' loops then read whole vectors.
    float X[Size], Y[Size], Z[Size], W[Size];

    glm::vec4 Moments(int j) const { return glm::vec4(X[j], Y[j], Z[j], W[j]); }
    void Set(int j, const glm::vec4& m)
    {
      this->X[j] = m.x;
      this->Y[j] = m.y;
      this->Z[j] = m.z;
      this->W[j] = m.w;
    }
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
          m.X[j], this->U.MapNormalization[0], this->U.MapNormalization[1]);
      }
    }
    else if (this->U.Estimator == Parameters::EstimatorChebyshev)
    {
      const float minimumVariance = this->U.MinimumVariance;
      const float noise = this->U.VarianceNoise;
      for (int j = 0; j < n; ++j)
      {
        fraction[j] = glsl::vo_chebyshevBound(glm::vec2(m.X[j], m.Y[j]), t, minimumVariance, noise);
      }
    }
    else
    {
      const float bias = this->U.MomentBias;
      const float blend = this->U.EstimatorBlend;
      for (int j = 0; j < n; ++j)
      {
        fraction[j] = glsl::vo_fourMomentEstimate(m.Moments(j), t, bias, blend);
      }
    }
  }

  /// The moments of the first @a n samples at their voxel coordinates, as
  /// SampleAt reads them: first every sample's base and weights, in a loop
  /// that vectorizes, then each one's eight taps.
  void Read(const float (&position)[3][Samples::Size], int n, Samples& m) const
  {
    constexpr int padding = Level::Padding;
    int offset[Samples::Size];
    float weight[3][Samples::Size];
    for (int j = 0; j < n; ++j)
    {
      int lower[3];
      for (int a = 0; a < 3; ++a)
      {
        lower[a] = LowerTap(position[a][j], this->SampleUpper[a][j], weight[a][j]);
      }
      offset[j] = (lower[2] + padding) * this->SampleSliceStride[j] +
        (lower[1] + padding) * this->SampleRowStride[j] + lower[0] + padding;
    }
    glm::vec4 read[Samples::Size];
    int j = 0;
#if VO_KERNEL_TAP_PAIRS
    for (; j + 1 < n; j += 2)
    {
      const glm::vec4* const base[2] = { this->SampleMoments[j] + offset[j],
        this->SampleMoments[j + 1] + offset[j + 1] };
      const size_t rowStride[2] = { static_cast<size_t>(this->SampleRowStride[j]),
        static_cast<size_t>(this->SampleRowStride[j + 1]) };
      const size_t sliceStride[2] = { static_cast<size_t>(this->SampleSliceStride[j]),
        static_cast<size_t>(this->SampleSliceStride[j + 1]) };
      const float weights[2][3] = { { weight[0][j], weight[1][j], weight[2][j] },
        { weight[0][j + 1], weight[1][j + 1], weight[2][j + 1] } };
      TapsOfTwo(base, rowStride, sliceStride, weights, read + j);
    }
#endif
    for (; j < n; ++j)
    {
      const glm::vec4* base = this->SampleMoments[j] + offset[j];
      const size_t rowStride = static_cast<size_t>(this->SampleRowStride[j]);
      const size_t sliceStride = static_cast<size_t>(this->SampleSliceStride[j]);
      Taps(
        base, rowStride, sliceStride, glm::vec3(weight[0][j], weight[1][j], weight[2][j]), read[j]);
    }
    // Into one array per moment only now: read back at once, a sample's
    // moments would wait on the stores that wrote them.
    for (j = 0; j < n; ++j)
    {
      m.Set(j, read[j]);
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
    one.Set(0, m);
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
  /// cone's levels are read first (half of a voxel's cost) and estimated
  /// together, so that the estimates vectorize.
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
    float position[3][Samples::Size];
    for (int i = 0; i < levels; ++i)
    {
      const glm::vec3 centre = this->Levels[i].VoxelCoordinates(x);
      for (int k = 0; k < count; ++k)
      {
        const glm::vec3 c = centre + axes[k] * this->ConeStep[i];
        for (int a = 0; a < 3; ++a)
        {
          position[a][k * levels + i] = c[a];
        }
      }
    }
    Samples m;
    this->Read(position, samples, m);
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
        f = this->AlongPath(f, m.Moments(j), i == 0 ? s : 0.5f * s);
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
      const glm::vec4 m = Sample(this->Levels[i], x + glm::dvec3(n) * static_cast<double>(offset));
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
  VO_NOINLINE float Voxel(const glm::dvec3& x, double value, const glm::dvec3& gradient) const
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
    // A lattice voxel's index coordinates, from the lattice's first voxel
    // and its step in input voxels: both exact where the lattice lies on
    // every second input voxel, as the map's levels do.
    glm::dvec3 first, stride;
    for (int a = 0; a < 3; ++a)
    {
      first[a] = (lattice.Origin[a] - origin[a]) / spacing[a];
      stride[a] = lattice.Spacing[a] / spacing[a];
    }
    const int nx = lattice.Dims[0], ny = lattice.Dims[1], nz = lattice.Dims[2];
    // Blocks of voxels, so that the cones' reads of nearby voxels share the
    // cache: a block's reach into level 0 is a few hundred kilobytes.
    const int block[3] = { 32, 8, 8 };
    const int blocks[3] = { (nx + block[0] - 1) / block[0], (ny + block[1] - 1) / block[1],
      (nz + block[2] - 1) / block[2] };
    vtkSMPTools::For(0, static_cast<vtkIdType>(blocks[0]) * blocks[1] * blocks[2],
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType b = begin; b < end; ++b)
        {
          const int from[3] = { static_cast<int>(b % blocks[0]) * block[0],
            static_cast<int>((b / blocks[0]) % blocks[1]) * block[1],
            static_cast<int>(b / (static_cast<vtkIdType>(blocks[0]) * blocks[1])) * block[2] };
          const int to[3] = { std::min(from[0] + block[0], nx), std::min(from[1] + block[1], ny),
            std::min(from[2] + block[2], nz) };
          for (int k = from[2]; k < to[2]; ++k)
          {
            for (int j = from[1]; j < to[1]; ++j)
            {
              for (int i = from[0]; i < to[0]; ++i)
              {
                const size_t t = (static_cast<size_t>(k) * ny + j) * nx + i;
                if (computed[t] || !wanted[t])
                {
                  continue;
                }
                const glm::dvec3 x(lattice.Origin[0] + i * lattice.Spacing[0],
                  lattice.Origin[1] + j * lattice.Spacing[1],
                  lattice.Origin[2] + k * lattice.Spacing[2]);
                const glm::dvec3 c = first + glm::dvec3(i, j, k) * stride;
                out[t] = estimator.Voxel(x, f.Value(c), NeighbourhoodGradient(lattice, i, j, k));
                computed[t] = 1;
              }
            }
          }
        }
      });
  }
};
