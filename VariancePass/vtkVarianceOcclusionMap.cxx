// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionMap.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkVersionMacros.h"

#include <vtksys/SystemInformation.hxx>

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionMap);

namespace
{
/**
 * Whether the pipeline asked @a algorithm to stop. VTK 9.3 and later ask
 * through CheckAbort, which also marks the output aborted (the pipeline
 * then empties it and sets vtkAlgorithm::ABORTED); before 9.3, through
 * AbortExecute alone.
 */
bool vtkVarianceOcclusionCheckAbort(vtkAlgorithm* algorithm)
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  return algorithm->CheckAbort();
#else
  return algorithm->GetAbortExecute() != 0;
#endif
}
}

namespace
{
/// Dimensions after one halving: every second sample, the last kept.
int HalvedSize(int n)
{
  return (n - 1) / 2 + 1;
}

/// Sampled Gaussian on [-r, r], normalised, whose discrete variance (in
/// samples^2) equals the requested one. A variance of ~0 gives the identity.
std::vector<float> MakeKernel(double variance)
{
  if (variance < 1e-9)
  {
    return { 1.0f };
  }
  // Narrow kernels (sigma <= 1 sample, the isotropic case) span 2 sigma: 5
  // taps, which with the halvings' [1 2 1] give the closest step response to
  // a Gaussian's. Wider ones (the fine axes of anisotropic data) need 3 sigma:
  // cut at 2 sigma their step response is off by up to 0.018.
  // The caller keeps the variance finite and at most MaximumKernelVariance.
  const double width = std::sqrt(variance);
  int radius = std::max(1, static_cast<int>(std::ceil((width <= 1.0 ? 2.0 : 3.0) * width)));
  // A kernel of radius r cannot exceed the box's variance r(r+1)/3.
  while (double(radius) * (radius + 1) / 3.0 < 1.05 * variance)
  {
    ++radius;
  }
  auto discreteVariance = [radius](double sigma)
  {
    double sum = 0.0, second = 0.0;
    for (int i = -radius; i <= radius; ++i)
    {
      const double w = std::exp(-0.5 * i * i / (sigma * sigma));
      sum += w;
      second += w * i * i;
    }
    return second / sum;
  };
  double low = 1e-3, high = std::max(1e3, 2.0 * width);
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    const double middle = 0.5 * (low + high);
    (discreteVariance(middle) < variance ? low : high) = middle;
  }
  const double sigma = 0.5 * (low + high);
  std::vector<double> weights(2 * radius + 1);
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i)
  {
    weights[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
    sum += weights[i + radius];
  }
  std::vector<float> result(weights.size());
  for (size_t i = 0; i < weights.size(); ++i)
  {
    result[i] = static_cast<float>(weights[i] / sum);
  }
  return result;
}

/// Everything about one level that follows from the input's geometry.
struct LevelPlan
{
  int Dims[3];
  double Spacing[3];
  double Sigma;
  std::array<std::vector<float>, 3> Kernels;
  /// Axes whose footprint was limited to the level's extent.
  bool Limited[3] = { false, false, false };
};

/// A blur wider than the axis it runs along (anisotropic spacing: sigma
/// follows the largest spacing) is the same, on clamped edges, as one as
/// wide as the axis: its variance in samples^2 is held at the axis length
/// squared, which bounds every kernel's radius by 3 lengths of its axis.
double MaximumKernelVariance(int samples)
{
  const double length = std::max(1, samples);
  return length * length;
}

/// Plans the pyramid. The target footprint of level L is a Gaussian of
/// sigma = 2^(start + L) * max spacing; each level's blur supplies, per axis,
/// exactly the variance that the earlier halvings and blurs left missing.
std::vector<LevelPlan> PlanLevels(
  const int inputDims[3], const double spacing[3], int startLevel, int numberOfLevels)
{
  const double referenceSpacing = std::max({ spacing[0], spacing[1], spacing[2] });
  std::vector<LevelPlan> plans(numberOfLevels);
  int dims[3] = { inputDims[0], inputDims[1], inputDims[2] };
  double gridSpacing[3] = { spacing[0], spacing[1], spacing[2] };
  double accumulated[3] = { 0.0, 0.0, 0.0 };
  auto halve = [&]()
  {
    for (int a = 0; a < 3; ++a)
    {
      // The [1 2 1]/4 prefilter has a variance of half a sample^2.
      accumulated[a] += 0.5 * gridSpacing[a] * gridSpacing[a];
      dims[a] = HalvedSize(dims[a]);
      gridSpacing[a] *= 2.0;
    }
  };
  for (int s = 0; s < startLevel; ++s)
  {
    halve();
  }
  for (int level = 0; level < numberOfLevels; ++level)
  {
    if (level > 0)
    {
      halve();
    }
    LevelPlan& plan = plans[level];
    plan.Sigma = std::ldexp(referenceSpacing, startLevel + level);
    for (int a = 0; a < 3; ++a)
    {
      plan.Dims[a] = dims[a];
      plan.Spacing[a] = gridSpacing[a];
      const double missing = plan.Sigma * plan.Sigma - accumulated[a];
      double samples = missing / (gridSpacing[a] * gridSpacing[a]);
      // !(<=) also catches NaN.
      if (!(samples <= MaximumKernelVariance(dims[a])))
      {
        samples = MaximumKernelVariance(dims[a]);
        plan.Limited[a] = true;
      }
      plan.Kernels[a] = MakeKernel(samples);
      accumulated[a] = plan.Sigma * plan.Sigma;
    }
  }
  return plans;
}

struct Weighted
{
  int Index;
  float Weight;
};

/// The taps of the halving prefilter for output sample o: indices 2o-1, 2o,
/// 2o+1 clamped to [0, n-1], with repeated indices merged.
int HalvingTaps(int o, int n, Weighted taps[3])
{
  const int indices[3] = { std::max(0, 2 * o - 1), 2 * o, std::min(n - 1, 2 * o + 1) };
  const float weights[3] = { 0.25f, 0.5f, 0.25f };
  int count = 0;
  for (int t = 0; t < 3; ++t)
  {
    if (count > 0 && taps[count - 1].Index == indices[t])
    {
      taps[count - 1].Weight += weights[t];
    }
    else
    {
      taps[count++] = { indices[t], weights[t] };
    }
  }
  return count;
}

/// Planar moments of a weighted sum of up to three rows of one component of
/// the scalars, normalised on the fly: (data, first tuple of each row,
/// weights, rows, tuple stride, component, count, shift, scale, out).
using RowLoader = void (*)(
  const void*, const vtkIdType*, const float*, int, int, int, int, double, double, float*);

/// Finite range and non-finite count of one component over a tuple range:
/// (data, tuple stride, begin, end, range in/out, non-finite count in/out).
using RangeFunction = void (*)(const void*, int, vtkIdType, vtkIdType, double*, vtkIdType&);

/// One pass of the pyramid: InDims -> (optional halving) -> separable blur ->
/// OutDims, written as interleaved floats and/or float16 bits. The source is
/// either the scalars (through Loader, moments made on the fly) or a float
/// volume of Moments interleaved channels (an earlier level).
struct PassContext
{
  int InDims[3];
  int OutDims[3];
  bool Halve;
  int Moments;
  const float* Kernels[3];
  int Taps[3];

  const float* Level = nullptr;
  RowLoader Loader = nullptr;
  const void* Scalars = nullptr;
  int Components = 1;
  int Component = 0;
  double Shift = 0.0;
  double Scale = 1.0;

  float* OutFloat = nullptr;
  unsigned short* OutHalf = nullptr;

  long long Pass = 0;
  std::atomic<bool>* Abort = nullptr;
  std::atomic<vtkIdType>* Done = nullptr;
  std::thread::id MainThread;
  const std::function<void()>* Report = nullptr;

  /// Counts a finished output slice; the calling thread (the only one allowed
  /// to fire VTK events) reports progress.
  void SliceDone() const
  {
    this->Done->fetch_add(1, std::memory_order_relaxed);
    if (std::this_thread::get_id() == this->MainThread)
    {
      (*this->Report)();
    }
  }
};

/// Per-thread rings of a pass, kept between builds so that rebuilds neither
/// allocate nor page-fault.
struct PassState
{
  std::vector<float> Buffer;
  std::vector<long long> SliceTags;
  std::vector<long long> RowTags;
  std::vector<long long> InputTags;
  long long Pass = -1;
};

namespace baseline
{
#include "vtkVarianceOcclusionMapKernels.inl"
}

// The same loops compiled for AVX2 and FMA, chosen at run time: the default
// x86-64 target would give SSE2 (4 floats) only.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VARIANCE_OCCLUSION_HAVE_AVX2 1
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif
namespace avx2
{
#include "vtkVarianceOcclusionMapKernels.inl"
}
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

struct KernelSet
{
  void (*Run)(const PassContext&, PassState&, vtkIdType, vtkIdType);
  RowLoader (*Loader)(int, int);
  RangeFunction (*Range)(int);
  const char* Name;
};

/// The fastest set of loops this CPU runs. VTK_VARIANCE_OCCLUSION_NO_SIMD=1
/// in the environment forces the baseline, so that tests can cover both.
const KernelSet& SelectKernels()
{
  static const KernelSet selected = []() -> KernelSet
  {
    const char* off = std::getenv("VTK_VARIANCE_OCCLUSION_NO_SIMD");
    const bool allowed = !(off && *off && std::string(off) != "0");
#ifdef VARIANCE_OCCLUSION_HAVE_AVX2
    if (allowed && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    {
      return { &avx2::RunPass, &avx2::GetRowLoader, &avx2::GetRangeFunction, "AVX2+FMA" };
    }
#endif
    (void)allowed;
    return { &baseline::RunPass, &baseline::GetRowLoader, &baseline::GetRangeFunction, "baseline" };
  }();
  return selected;
}

/// The finite range of one component of `voxels` values of `dataType` at
/// `data`, `stride` values apart, and how many of them are not finite: the
/// range loop of this CPU in parallel, its partial results merged.
void ScanRange(RangeFunction rangeOf, const void* data, int dataType, int stride, int component,
  vtkIdType voxels, double range[2], vtkIdType& nonFinite)
{
  struct Partial
  {
    double Range[2] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    vtkIdType NonFinite = 0;
  };
  vtkSMPThreadLocal<Partial> partials;
  const char* first = static_cast<const char*>(data) +
    static_cast<size_t>(component) * vtkDataArray::GetDataTypeSize(dataType);
  vtkSMPTools::For(0, voxels, std::max<vtkIdType>(65536, voxels / 64),
    [&](vtkIdType begin, vtkIdType end)
    {
      Partial& partial = partials.Local();
      rangeOf(first, stride, begin, end, partial.Range, partial.NonFinite);
    });
  range[0] = VTK_DOUBLE_MAX;
  range[1] = -VTK_DOUBLE_MAX;
  nonFinite = 0;
  for (const Partial& partial : partials)
  {
    range[0] = std::min(range[0], partial.Range[0]);
    range[1] = std::max(range[1], partial.Range[1]);
    nonFinite += partial.NonFinite;
  }
}

/// Large buffers are aligned to 2 MiB and marked for transparent huge pages
/// where Linux offers them: first-touch page faults, one per 4 KiB page
/// otherwise, cost more than building the map on some (virtual) machines.
void* AllocateLarge(size_t bytes)
{
#if defined(__linux__)
  const size_t huge = size_t(2) << 20;
  if (bytes >= 2 * huge)
  {
    const size_t rounded = (bytes + huge - 1) / huge * huge;
    void* memory = nullptr;
    if (posix_memalign(&memory, huge, rounded) != 0)
    {
      return nullptr;
    }
    madvise(memory, rounded, MADV_HUGEPAGE);
    return memory;
  }
#endif
  return std::malloc(std::max<size_t>(bytes, 1));
}

/// A float buffer from AllocateLarge that keeps its memory when it shrinks.
class LargeFloats
{
public:
  float* Resize(size_t count)
  {
    if (count > this->Capacity)
    {
      this->Memory.reset(static_cast<float*>(AllocateLarge(count * sizeof(float))));
      if (!this->Memory)
      {
        this->Capacity = 0;
        throw std::bad_alloc();
      }
      this->Capacity = count;
    }
    return this->Memory.get();
  }
  float* Data() const { return this->Memory.get(); }
  size_t Bytes() const { return this->Capacity * sizeof(float); }
  void Release()
  {
    this->Memory.reset();
    this->Capacity = 0;
  }

private:
  struct Free
  {
    void operator()(float* p) const { std::free(p); }
  };
  std::unique_ptr<float, Free> Memory;
  size_t Capacity = 0;
};

/// A new AOS array of `tuples` C-tuples on AllocateLarge memory.
template <typename ArrayT>
vtkSmartPointer<ArrayT> NewLargeArray(int components, vtkIdType tuples)
{
  using ValueT = typename ArrayT::ValueType;
  const size_t count = static_cast<size_t>(tuples) * components;
  auto* memory = static_cast<ValueT*>(AllocateLarge(count * sizeof(ValueT)));
  if (!memory)
  {
    throw std::bad_alloc();
  }
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetNumberOfComponents(components);
  array->SetArray(memory, static_cast<vtkIdType>(count), 0, ArrayT::VTK_DATA_ARRAY_FREE);
  return array;
}

/// The pyramid from the input to one level along one axis, as a matrix: a
/// level is linear in the moments and separable, so level G of a volume is
/// sum over voxels of T_x[i][x] T_y[j][y] T_z[k][z] m(x, y, z). Column x
/// (input sample x) holds Count[x] weights from output First[x].
struct AxisOperator
{
  int Outputs = 0;
  std::vector<int> First;
  std::vector<int> Count;
  std::vector<size_t> Offset;
  std::vector<double> Weights;
};

/// The same 1-D chain as the passes: StartLevel halvings and level 0's blur,
/// then a halving and a blur per level up to `last`; clamped borders.
AxisOperator MakeAxisOperator(
  int n, const std::vector<LevelPlan>& plans, int startLevel, int last, int axis)
{
  AxisOperator op;
  op.First.resize(n);
  op.Count.resize(n);
  op.Offset.resize(n);
  std::vector<double> v, o;
  for (int x = 0; x < n; ++x)
  {
    v.assign(n, 0.0);
    v[x] = 1.0;
    int length = n;
    auto halve = [&]()
    {
      const int m = HalvedSize(length);
      o.assign(m, 0.0);
      for (int i = 0; i < m; ++i)
      {
        Weighted taps[3];
        const int count = HalvingTaps(i, length, taps);
        for (int t = 0; t < count; ++t)
        {
          o[i] += taps[t].Weight * v[taps[t].Index];
        }
      }
      v.swap(o);
      length = m;
    };
    auto blur = [&](const std::vector<float>& k)
    {
      const int r = static_cast<int>(k.size() - 1) / 2;
      o.assign(length, 0.0);
      for (int i = 0; i < length; ++i)
      {
        for (int t = 0; t < static_cast<int>(k.size()); ++t)
        {
          o[i] += k[t] * v[std::min(length - 1, std::max(0, i + t - r))];
        }
      }
      v.swap(o);
    };
    for (int s = 0; s < startLevel; ++s)
    {
      halve();
    }
    blur(plans[0].Kernels[axis]);
    for (int level = 1; level <= last; ++level)
    {
      halve();
      blur(plans[level].Kernels[axis]);
    }
    op.Outputs = length;
    int first = 0, end = length;
    while (first < length && v[first] == 0.0)
    {
      ++first;
    }
    while (end > first && v[end - 1] == 0.0)
    {
      --end;
    }
    op.First[x] = first;
    op.Count[x] = end - first;
    op.Offset[x] = op.Weights.size();
    op.Weights.insert(op.Weights.end(), v.begin() + first, v.begin() + end);
  }
  return op;
}

/// One voxel's value normalised as the passes do (Normaliser for small
/// integers, WideNormaliser otherwise).
template <typename T>
using NormaliserOf = typename std::conditional<std::is_integral<T>::value && sizeof(T) <= 2,
  baseline::Normaliser<T>, baseline::WideNormaliser<T>>::type;

/// A process's share of a global level: the sum over its owned voxels of
/// the operators' weights times their moments, over the whole level grid
/// (`out`, [k][j][i][c] doubles, zeroed by the caller). `owned` is the
/// owned box in input indices, `mask` tells per row (y, z) which x are
/// owned, nullptr for all.
template <typename T>
void AccumulateGlobalLevel(const T* data, int stride, const int inDims[3], const int owned[6],
  const int wholeOffset[3], const AxisOperator* ops, int C, double shift, double scale,
  const std::function<const unsigned char*(int, int, std::vector<unsigned char>&)>& mask,
  double* out)
{
  const NormaliserOf<T> normalise(shift, scale);
  const int by = owned[3] - owned[2] + 1, bz = owned[5] - owned[4] + 1;
  const int nx = ops[0].Outputs, ny = ops[1].Outputs, nz = ops[2].Outputs;
  // x first: P1[z][y][i][c].
  std::vector<double> p1(static_cast<size_t>(bz) * by * nx * C, 0.0);
  vtkSMPTools::For(0, bz,
    [&](vtkIdType zBegin, vtkIdType zEnd)
    {
      std::vector<unsigned char> rowMask;
      for (vtkIdType zz = zBegin; zz < zEnd; ++zz)
      {
        const int z = owned[4] + static_cast<int>(zz);
        for (int yy = 0; yy < by; ++yy)
        {
          const int y = owned[2] + yy;
          const unsigned char* keep = mask(y, z, rowMask);
          double* row = p1.data() + ((static_cast<size_t>(zz) * by + yy) * nx) * C;
          const T* values = data + (static_cast<vtkIdType>(z) * inDims[1] + y) * inDims[0] * stride;
          for (int x = owned[0]; x <= owned[1]; ++x)
          {
            if (keep && !keep[x - owned[0]])
            {
              continue;
            }
            const double a = normalise(values[static_cast<vtkIdType>(x) * stride]);
            const float af = static_cast<float>(a);
            const double m[4] = { af, af * af, af * af * af, af * af * (af * af) };
            const int gx = x + wholeOffset[0];
            const double* w = ops[0].Weights.data() + ops[0].Offset[gx];
            double* target = row + static_cast<size_t>(ops[0].First[gx]) * C;
            for (int t = 0; t < ops[0].Count[gx]; ++t)
            {
              for (int c = 0; c < C; ++c)
              {
                target[t * C + c] += w[t] * m[c];
              }
            }
          }
        }
      }
    });
  // y next: P2[z][j][i][c].
  const size_t line = static_cast<size_t>(nx) * C;
  std::vector<double> p2(static_cast<size_t>(bz) * ny * line, 0.0);
  vtkSMPTools::For(0, bz,
    [&](vtkIdType zBegin, vtkIdType zEnd)
    {
      for (vtkIdType zz = zBegin; zz < zEnd; ++zz)
      {
        for (int yy = 0; yy < by; ++yy)
        {
          const int gy = owned[2] + yy + wholeOffset[1];
          const double* source = p1.data() + (static_cast<size_t>(zz) * by + yy) * line;
          const double* w = ops[1].Weights.data() + ops[1].Offset[gy];
          for (int t = 0; t < ops[1].Count[gy]; ++t)
          {
            double* target =
              p2.data() + (static_cast<size_t>(zz) * ny + ops[1].First[gy] + t) * line;
            for (size_t e = 0; e < line; ++e)
            {
              target[e] += w[t] * source[e];
            }
          }
        }
      }
    });
  // z last, into the whole level: parallel over its slices k.
  const size_t slice = static_cast<size_t>(ny) * line;
  vtkSMPTools::For(0, nz,
    [&](vtkIdType kBegin, vtkIdType kEnd)
    {
      for (int zz = 0; zz < bz; ++zz)
      {
        const int gz = owned[4] + zz + wholeOffset[2];
        const double* w = ops[2].Weights.data() + ops[2].Offset[gz];
        for (int t = 0; t < ops[2].Count[gz]; ++t)
        {
          const int k = ops[2].First[gz] + t;
          if (k < kBegin || k >= kEnd)
          {
            continue;
          }
          const double* source = p2.data() + static_cast<size_t>(zz) * slice;
          double* target = out + static_cast<size_t>(k) * slice;
          for (size_t e = 0; e < slice; ++e)
          {
            target[e] += w[t] * source[e];
          }
        }
      }
    });
}
} // namespace

namespace
{
/// The collectives of a distributed build, entered by every process even
/// when its own part failed: whatever stage a process skips by returning
/// early is entered with a failure flag from the destructor, so that no
/// process waits forever.
struct DistributedStages
{
  vtkMultiProcessController* Controller = nullptr;
  // Reduced by minimum: ok, range min, -range max, ghost width, non-empty,
  // the whole extent and its negation (equal everywhere when consistent).
  double Values[17];
  int Piece[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<int> Pieces;
  bool FirstDone = false;
  bool SecondPending = false;
  size_t SecondSize = 0;
  double Bytes = 0.0;

  DistributedStages()
  {
    std::fill_n(this->Values, 17, VTK_DOUBLE_MAX);
    this->Values[0] = 0.0;
  }
  void First(bool ok)
  {
    this->FirstDone = true;
    this->Values[0] = ok ? 1.0 : 0.0;
    double reduced[17];
    this->Controller->AllReduce(this->Values, reduced, 17, vtkCommunicator::MIN_OP);
    std::copy_n(reduced, 17, this->Values);
    this->Pieces.resize(6 * static_cast<size_t>(this->Controller->GetNumberOfProcesses()));
    this->Controller->AllGather(this->Piece, this->Pieces.data(), 6);
    this->Bytes += 17 * sizeof(double) + 6 * sizeof(int);
  }
  /// Sums `sum` (whose last element is the failure count) over processes.
  bool Second(std::vector<double>& sum, bool ok)
  {
    this->SecondPending = false;
    sum.back() = ok ? 0.0 : 1.0;
    std::vector<double> reduced(sum.size());
    this->Controller->AllReduce(
      sum.data(), reduced.data(), static_cast<vtkIdType>(sum.size()), vtkCommunicator::SUM_OP);
    sum.swap(reduced);
    this->Bytes += static_cast<double>(sum.size()) * sizeof(double);
    return sum.back() == 0.0;
  }
  ~DistributedStages()
  {
    if (!this->Controller)
    {
      return;
    }
    if (!this->FirstDone)
    {
      this->First(false);
    }
    else if (this->SecondPending)
    {
      std::vector<double> sum(this->SecondSize + 1, 0.0);
      this->Second(sum, false);
    }
  }
};

/// Points of `piece` (of process `rank`) not in a lower rank's piece.
vtkIdType OwnedCount(const std::vector<int>& pieces, int rank)
{
  const int* p = &pieces[6 * static_cast<size_t>(rank)];
  if (p[0] > p[1] || p[2] > p[3] || p[4] > p[5])
  {
    return 0;
  }
  vtkIdType count = 0;
  std::vector<std::pair<int, int>> cut;
  for (int z = p[4]; z <= p[5]; ++z)
  {
    for (int y = p[2]; y <= p[3]; ++y)
    {
      cut.clear();
      for (int q = 0; q < rank; ++q)
      {
        const int* o = &pieces[6 * static_cast<size_t>(q)];
        if (y >= o[2] && y <= o[3] && z >= o[4] && z <= o[5] && o[0] <= o[1])
        {
          const int a = std::max(o[0], p[0]), b = std::min(o[1], p[1]);
          if (a <= b)
          {
            cut.emplace_back(a, b);
          }
        }
      }
      std::sort(cut.begin(), cut.end());
      vtkIdType removed = 0;
      int reach = p[0] - 1;
      for (const auto& interval : cut)
      {
        const int a = std::max(interval.first, reach + 1);
        if (interval.second >= a)
        {
          removed += interval.second - a + 1;
          reach = interval.second;
        }
      }
      count += (p[1] - p[0] + 1) - removed;
    }
  }
  return count;
}
} // namespace

class vtkVarianceOcclusionMap::vtkInternals
{
public:
  std::vector<LevelPlan> Plans;
  LargeFloats QuarterBase;    // the input halved once, for QuarterResolution
  LargeFloats FloatLevels[2]; // float copies of levels for Float16 storage
  LargeFloats ScalarCopy;     // the component of a non-AOS array, as doubles
  vtkSMPThreadLocal<PassState> States;
  std::vector<vtkSmartPointer<vtkImageData>> Levels;
  int BuiltLevels = 0;
  long long Passes = 0;
};

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap::vtkVarianceOcclusionMap()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  // The active point scalars, unless SetInputArrayToProcess selects another.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap::~vtkVarianceOcclusionMap()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkVarianceOcclusionMap, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
int vtkVarianceOcclusionMap::GetGhostWidthForLocalLevels(int startLevel, int localLevels)
{
  if (localLevels <= 0)
  {
    return 0;
  }
  return 5 * (1 << std::max(0, std::min(16, startLevel + localLevels - 1)));
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionMap::FindPieceExtent(vtkImageData* input, int piece[6])
{
  int extent[6];
  input->GetExtent(extent);
  if (this->PieceExtent[0] <= this->PieceExtent[1] &&
    this->PieceExtent[2] <= this->PieceExtent[3] && this->PieceExtent[4] <= this->PieceExtent[5])
  {
    std::copy_n(this->PieceExtent, 6, piece);
    return;
  }
  std::copy_n(extent, 6, piece);
  // The bounding box of what the ghost arrays do not mark as duplicate.
  int dims[3];
  input->GetDimensions(dims);
  const bool points =
    input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()) != nullptr;
  vtkDataSetAttributes* attributes = points
    ? static_cast<vtkDataSetAttributes*>(input->GetPointData())
    : static_cast<vtkDataSetAttributes*>(input->GetCellData());
  vtkUnsignedCharArray* ghosts = vtkArrayDownCast<vtkUnsignedCharArray>(
    attributes->GetArray(vtkDataSetAttributes::GhostArrayName()));
  if (!ghosts)
  {
    return;
  }
  const int n[3] = { points ? dims[0] : std::max(1, dims[0] - 1),
    points ? dims[1] : std::max(1, dims[1] - 1), points ? dims[2] : std::max(1, dims[2] - 1) };
  const unsigned char flag = points
    ? static_cast<unsigned char>(vtkDataSetAttributes::DUPLICATEPOINT)
    : static_cast<unsigned char>(vtkDataSetAttributes::DUPLICATECELL);
  if (ghosts->GetNumberOfTuples() != static_cast<vtkIdType>(n[0]) * n[1] * n[2])
  {
    return;
  }
  int low[3] = { VTK_INT_MAX, VTK_INT_MAX, VTK_INT_MAX }, high[3] = { -1, -1, -1 };
  const unsigned char* g = ghosts->GetPointer(0);
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        if (!(*g++ & flag))
        {
          const int at[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            low[a] = std::min(low[a], at[a]);
            high[a] = std::max(high[a], at[a]);
          }
        }
      }
    }
  }
  if (high[0] < 0)
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    piece[2 * a] = extent[2 * a] + low[a];
    // Owned cells own the points at both their ends.
    piece[2 * a + 1] = std::min(extent[2 * a + 1], extent[2 * a] + high[a] + (points ? 0 : 1));
  }
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionMap::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  // Optional, so that a missing input reaches RequestData and gets this
  // filter's own error message instead of the executive's.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionMap::SetNumberOfMoments(int count)
{
  const int rounded = count <= 2 ? 2 : 4;
  if (rounded != this->NumberOfMoments)
  {
    this->NumberOfMoments = rounded;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionMap::GetNumberOfBuiltLevels()
{
  return this->Internals->BuiltLevels;
}

//------------------------------------------------------------------------------
vtkImageData* vtkVarianceOcclusionMap::GetLevel(int level)
{
  if (level < 0 || level >= this->Internals->BuiltLevels)
  {
    return nullptr;
  }
  return this->Internals->Levels[level];
}

//------------------------------------------------------------------------------
double vtkVarianceOcclusionMap::GetLevelSigma(int level)
{
  if (level < 0 || level >= static_cast<int>(this->Internals->Plans.size()))
  {
    return 0.0;
  }
  return this->Internals->Plans[level].Sigma;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionMap::GetLevelKernel(int level, int axis, double* weights, int maximumLength)
{
  if (level < 0 || level >= static_cast<int>(this->Internals->Plans.size()) || axis < 0 || axis > 2)
  {
    return 0;
  }
  const std::vector<float>& kernel = this->Internals->Plans[level].Kernels[axis];
  const int length = static_cast<int>(kernel.size());
  for (int i = 0; i < std::min(length, maximumLength); ++i)
  {
    weights[i] = kernel[i];
  }
  return length;
}

//------------------------------------------------------------------------------
size_t vtkVarianceOcclusionMap::GetMapMemorySize()
{
  size_t bytes = 0;
  for (int level = 0; level < this->Internals->BuiltLevels; ++level)
  {
    vtkDataArray* moments = this->Internals->Levels[level]->GetPointData()->GetArray("Moments");
    bytes += static_cast<size_t>(moments->GetNumberOfValues()) * moments->GetDataTypeSize();
  }
  return bytes;
}

//------------------------------------------------------------------------------
size_t vtkVarianceOcclusionMap::GetWorkingMemorySize()
{
  vtkInternals& internals = *this->Internals;
  size_t bytes = internals.QuarterBase.Bytes() + internals.FloatLevels[0].Bytes() +
    internals.FloatLevels[1].Bytes() + internals.ScalarCopy.Bytes();
  for (const PassState& state : internals.States)
  {
    bytes += state.Buffer.capacity() * sizeof(float);
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionMap::ReleaseWorkingMemory()
{
  vtkInternals& internals = *this->Internals;
  internals.QuarterBase.Release();
  internals.FloatLevels[0].Release();
  internals.FloatLevels[1].Release();
  internals.ScalarCopy.Release();
  for (PassState& state : internals.States)
  {
    state = PassState();
  }
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionMap::SetNormalization(const double range[2], vtkIdType nonFinite)
{
  if (!(range[0] <= range[1]))
  {
    vtkErrorMacro("The scalars have no finite value to build the map from.");
    return false;
  }
  const bool fixed = this->NormalizationRange[0] < this->NormalizationRange[1];
  const double* over = fixed ? this->NormalizationRange : range;
  this->ScalarShift = over[0];
  this->ScalarScale = over[1] > over[0] ? 1.0 / (over[1] - over[0]) : 1.0;
  this->NumberOfNonFiniteValues = nonFinite;
  if (nonFinite > 0)
  {
    vtkWarningMacro(<< nonFinite
                    << " non-finite voxel(s): NaN and -Inf are treated as the lowest finite "
                       "value, +Inf as the highest.");
  }
  return true;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkVarianceOcclusionMap::PlanBuild(vtkImageData* input)
{
  vtkInternals& internals = *this->Internals;
  internals.BuiltLevels = 0;
  internals.Plans.clear();
  if (!input)
  {
    vtkErrorMacro("No input image: give a vtkImageData to plan the map of.");
    return nullptr;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, input, association);
  if (!this->CheckAndPlan(input, scalars, association))
  {
    internals.Plans.clear();
    return nullptr;
  }
  const vtkIdType voxels = input->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() != voxels)
  {
    vtkErrorMacro("The scalars have " << scalars->GetNumberOfTuples()
                                      << " tuples but the image has " << voxels << " points.");
    internals.Plans.clear();
    return nullptr;
  }
  // The same range loops as a build, over the raw values or, for any other
  // memory layout, over a copy of the component.
  const KernelSet& kernels = SelectKernels();
  const void* data = nullptr;
  int dataType = scalars->GetDataType();
  int stride = scalars->GetNumberOfComponents(), component = this->InputComponent;
  std::vector<double> copy;
  if (scalars->HasStandardMemoryLayout())
  {
    data = scalars->GetVoidPointer(0);
  }
  else
  {
    copy.resize(static_cast<size_t>(voxels));
    for (vtkIdType t = 0; t < voxels; ++t)
    {
      copy[t] = scalars->GetComponent(t, this->InputComponent);
    }
    data = copy.data();
    dataType = VTK_DOUBLE;
    stride = 1;
    component = 0;
  }
  const RangeFunction rangeOf = kernels.Range(dataType);
  if (!rangeOf)
  {
    vtkErrorMacro("Scalars of type " << scalars->GetDataTypeAsString() << " are not supported.");
    internals.Plans.clear();
    return nullptr;
  }
  double range[2];
  vtkIdType nonFinite;
  ScanRange(rangeOf, data, dataType, stride, component, voxels, range, nonFinite);
  if (!this->SetNormalization(range, nonFinite))
  {
    internals.Plans.clear();
    return nullptr;
  }
  // The levels are gone: the next Update must build them again.
  this->Modified();
  return scalars;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionMap::GetNumberOfPlannedLevels()
{
  return static_cast<int>(this->Internals->Plans.size());
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionMap::GetLevelDimensions(int level, int dims[3])
{
  if (level < 0 || level >= static_cast<int>(this->Internals->Plans.size()))
  {
    return false;
  }
  std::copy_n(this->Internals->Plans[level].Dims, 3, dims);
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionMap::GetLevelSpacing(int level, double spacing[3])
{
  if (level < 0 || level >= static_cast<int>(this->Internals->Plans.size()))
  {
    return false;
  }
  std::copy_n(this->Internals->Plans[level].Spacing, 3, spacing);
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionMap::CheckAndPlan(
  vtkImageData* input, vtkDataArray* scalars, int association)
{
  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType voxels = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0 || voxels <= 0)
  {
    vtkErrorMacro("The input image is empty (dimensions " << dims[0] << " x " << dims[1] << " x "
                                                          << dims[2] << ").");
    return false;
  }
  if (!scalars)
  {
    vtkErrorMacro("The input image has no point scalars to build the map from (or not the "
                  "array SetInputArrayToProcess selects).");
    return false;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorMacro("The selected array \"" << (scalars->GetName() ? scalars->GetName() : "")
                                          << "\" is not point data; the map needs point data.");
    return false;
  }
  const int components = scalars->GetNumberOfComponents();
  if (this->InputComponent >= components)
  {
    vtkErrorMacro("InputComponent " << this->InputComponent << " is out of range: the scalars \""
                                    << (scalars->GetName() ? scalars->GetName() : "") << "\" have "
                                    << components << " component(s).");
    return false;
  }
  double spacing[3];
  input->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    // Squares of the spacing, and of sigmas up to 2^10 of it, must stay
    // normal doubles: 1e-100 to 1e100 keeps them so.
    if (!(std::isfinite(spacing[a]) && spacing[a] >= 1e-100 && spacing[a] <= 1e100))
    {
      vtkErrorMacro("The input spacing must be positive, finite and between 1e-100 and 1e100; "
                    "axis "
        << a << " is " << spacing[a] << ".");
      return false;
    }
  }

  // Plan first: the memory check must come before any allocation, and before
  // the scalars are looked at (an image may declare more points than exist).
  this->Internals->Plans = PlanLevels(dims, spacing, this->StartLevel, this->NumberOfLevels);
  for (int level = 0; level < this->NumberOfLevels; ++level)
  {
    for (int a = 0; a < 3; ++a)
    {
      if (this->Internals->Plans[level].Limited[a])
      {
        vtkWarningMacro("The spacing is very anisotropic ("
          << spacing[0] << ", " << spacing[1] << ", " << spacing[2] << "): level " << level
          << "'s footprint along axis " << a << " is limited to the volume's extent.");
        level = this->NumberOfLevels;
        break;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInternals& internals = *this->Internals;
  internals.BuiltLevels = 0;
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  output->Initialize();

  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  this->BuiltFirstGlobalLevel = this->NumberOfLevels;
  this->BuiltGhostWidth = 0;
  this->CommunicationSize = 0.0;
  for (int i = 0; i < 6; ++i)
  {
    this->BuiltWholeExtent[i] = this->BuiltPieceExtent[i] = i % 2 ? -1 : 0;
  }
  // A distributed build: its collectives are entered by every process,
  // whatever happens to its own part (DistributedStages).
  DistributedStages stages;
  int whole[6] = { 0, -1, 0, -1, 0, -1 };
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
  {
    stages.Controller = this->Controller;
    stages.Values[4] = input && input->GetNumberOfPoints() > 0 ? 1.0 : 0.0;
    std::copy_n(this->WholeExtent, 6, whole);
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    if (!(whole[0] <= whole[1] && whole[2] <= whole[3] && whole[4] <= whole[5]) && inInfo &&
      inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    }
    if (!(whole[0] <= whole[1] && whole[2] <= whole[3] && whole[4] <= whole[5]) && input)
    {
      input->GetExtent(whole);
    }
    for (int i = 0; i < 6; ++i)
    {
      stages.Values[5 + i] = whole[i];
      stages.Values[11 + i] = -whole[i];
    }
  }
  const bool distributed = stages.Controller != nullptr;
  if (!input)
  {
    vtkErrorMacro("No input image: connect a vtkImageData to build the map from.");
    return 0;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
  if (distributed && stages.Values[4] == 0.0)
  {
    // No data here: take part in the collectives, which report it.
    return 0;
  }
  if (!this->CheckAndPlan(input, scalars, association))
  {
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  int inputExtent[6];
  input->GetExtent(inputExtent);
  int piece[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<LevelPlan> wholePlans;
  if (distributed)
  {
    this->FindPieceExtent(input, piece);
    int ghost = VTK_INT_MAX;
    for (int a = 0; a < 3; ++a)
    {
      if (piece[2 * a] < inputExtent[2 * a] || piece[2 * a + 1] > inputExtent[2 * a + 1] ||
        piece[2 * a] > piece[2 * a + 1] || piece[2 * a] < whole[2 * a] ||
        piece[2 * a + 1] > whole[2 * a + 1] || inputExtent[2 * a] < whole[2 * a] ||
        inputExtent[2 * a + 1] > whole[2 * a + 1])
      {
        vtkErrorMacro("The piece extent (" << piece[0] << ", " << piece[1] << ", " << piece[2]
                                           << ", " << piece[3] << ", " << piece[4] << ", "
                                           << piece[5]
                                           << ") must be non-empty and lie inside the input's "
                                              "extent, which must lie inside the whole extent.");
        return 0;
      }
      if (piece[2 * a] > whole[2 * a])
      {
        ghost = std::min(ghost, piece[2 * a] - inputExtent[2 * a]);
      }
      if (piece[2 * a + 1] < whole[2 * a + 1])
      {
        ghost = std::min(ghost, inputExtent[2 * a + 1] - piece[2 * a + 1]);
      }
    }
    std::copy_n(piece, 6, stages.Piece);
    stages.Values[3] = ghost;
    const int wholeDims[3] = { whole[1] - whole[0] + 1, whole[3] - whole[2] + 1,
      whole[5] - whole[4] + 1 };
    double spacing[3];
    input->GetSpacing(spacing);
    wholePlans = PlanLevels(wholeDims, spacing, this->StartLevel, this->NumberOfLevels);
  }
  const vtkIdType voxels = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  const int components = scalars->GetNumberOfComponents();
  const int C = this->NumberOfMoments;
  const bool half = this->StorageType == Float16;
  auto voxelsOf = [](const int d[3]) { return static_cast<double>(d[0]) * d[1] * d[2]; };
  double stored = 0.0, floatCopies = 0.0, slice = 0.0;
  int maximumTaps = 1;
  for (int level = 0; level < this->NumberOfLevels; ++level)
  {
    const LevelPlan& plan = internals.Plans[level];
    stored += voxelsOf(plan.Dims) * C * (half ? 2.0 : 4.0);
    if (half && level < std::min(2, this->NumberOfLevels - 1))
    {
      floatCopies += voxelsOf(plan.Dims) * C * 4.0; // two ping-pong copies
    }
    slice = std::max(slice, static_cast<double>(plan.Dims[0]) * plan.Dims[1] * C * 4.0);
    maximumTaps = std::max(maximumTaps, static_cast<int>(plan.Kernels[2].size()));
  }
  const int halvedDims[3] = { HalvedSize(dims[0]), HalvedSize(dims[1]), HalvedSize(dims[2]) };
  const double quarter =
    this->StartLevel == QuarterResolution ? voxelsOf(halvedDims) * C * 4.0 : 0.0;
  const bool standard = scalars->HasStandardMemoryLayout();
  const double copy = standard ? 0.0 : static_cast<double>(voxels) * sizeof(double);
  // Per thread: a ring of blurred slices plus a few rows.
  const double rings = vtkSMPTools::GetEstimatedNumberOfThreads() * (maximumTaps + 1.0) * slice;
  const double needed = stored + floatCopies + quarter + copy + rings;
  double limit = this->MaximumMemorySize;
  if (limit <= 0.0)
  {
    vtksys::SystemInformation system;
    system.RunMemoryCheck();
    limit = static_cast<double>(system.GetTotalPhysicalMemory()) * 1024.0 * 1024.0;
    if (limit <= 0.0)
    {
      limit = VTK_DOUBLE_MAX; // unknown: only the allocation itself can fail
    }
  }
  if (needed > limit ||
    voxelsOf(internals.Plans[0].Dims) * C > static_cast<double>(VTK_INT_MAX) * 64.0)
  {
    vtkErrorMacro("The map of a " << dims[0] << " x " << dims[1] << " x " << dims[2]
                                  << " volume needs " << needed / (1024.0 * 1024.0)
                                  << " MiB, more than the " << limit / (1024.0 * 1024.0)
                                  << " MiB allowed (MaximumMemorySize).");
    return 0;
  }
  if (scalars->GetNumberOfTuples() != voxels)
  {
    vtkErrorMacro("The scalars have " << scalars->GetNumberOfTuples()
                                      << " tuples but the image has " << voxels << " points.");
    return 0;
  }

  const KernelSet& kernels = SelectKernels();
  bool aborted = false;
  std::atomic<bool> abortFlag(false);
  std::atomic<vtkIdType> done(0);
  // Progress: each pass weighs by the voxels it writes; the range pass a bit.
  double total = 0.0;
  for (const LevelPlan& plan : internals.Plans)
  {
    total += voxelsOf(plan.Dims);
  }
  total += quarter / (4.0 * C) + 0.1 * voxelsOf(internals.Plans[0].Dims);
  double passStart = 0.0, passWeight = 0.0, lastReported = 0.0;
  vtkIdType passSlices = 1;
  const std::function<void()> report = [&]()
  {
    const double fraction =
      std::min(0.999, passStart + passWeight * done.load(std::memory_order_relaxed) / passSlices);
    if (fraction >= lastReported + 0.02)
    {
      lastReported = fraction;
      this->UpdateProgress(fraction);
      if (vtkVarianceOcclusionCheckAbort(this))
      {
        abortFlag = true;
      }
    }
  };
  auto endPass = [&]()
  {
    aborted = abortFlag.load();
    if (!aborted)
    {
      lastReported = -1.0; // always report the end of a pass
      done = passSlices;
      report();
      passStart += passWeight;
      aborted = abortFlag.load();
    }
    return !aborted;
  };

  int firstGlobal = this->NumberOfLevels;
  try
  {
    // The normalisation: the finite range of the component (and the count
    // of non-finite values), in parallel over the raw values.
    const void* data = nullptr;
    int dataType = scalars->GetDataType();
    int stride = components, component = this->InputComponent;
    if (standard)
    {
      data = scalars->GetVoidPointer(0);
    }
    else
    {
      // Any other layout: copy the component once, then treat it as AOS.
      double* values =
        reinterpret_cast<double*>(internals.ScalarCopy.Resize(static_cast<size_t>(voxels) * 2));
      for (vtkIdType t = 0; t < voxels; ++t)
      {
        values[t] = scalars->GetComponent(t, this->InputComponent);
      }
      data = values;
      dataType = VTK_DOUBLE;
      stride = 1;
      component = 0;
    }
    const RangeFunction rangeOf = kernels.Range(dataType);
    const RowLoader loader = kernels.Loader(dataType, C);
    if (!rangeOf || !loader)
    {
      vtkErrorMacro("Scalars of type " << scalars->GetDataTypeAsString() << " are not supported.");
      return 0;
    }
    double range[2];
    vtkIdType nonFinite;
    ScanRange(rangeOf, data, dataType, stride, component, voxels, range, nonFinite);
    if (distributed)
    {
      // One normalisation for every piece, and the layout of the pieces.
      stages.Values[1] = range[0];
      stages.Values[2] = -range[1];
      stages.First(true);
      const double* v = stages.Values;
      if (v[0] == 0.0)
      {
        if (v[4] == 0.0)
        {
          vtkErrorMacro("The distributed volume is held by some processes only (a reader such as "
                        "vtkMetaImageReader, or ParaView's .mha reader, puts it all on process "
                        "0): distribute it first, e.g. with ParaView's ResampleToImage or "
                        "RedistributeDataSet filter, or save it as .vti/.pvti, which readers "
                        "split among the processes.");
        }
        else
        {
          vtkErrorMacro("The distributed map was not built: another process failed.");
        }
        return 0;
      }
      for (int i = 0; i < 6; ++i)
      {
        if (v[5 + i] != whole[i] || -v[11 + i] != whole[i])
        {
          vtkErrorMacro("The processes disagree on the whole extent; set the same WholeExtent "
                        "everywhere.");
          return 0; // every process sees the disagreement: none enters a second stage
        }
      }
      vtkIdType covered = 0;
      for (int r = 0; r < this->Controller->GetNumberOfProcesses(); ++r)
      {
        covered += OwnedCount(stages.Pieces, r);
      }
      const vtkIdType wholeVoxels = static_cast<vtkIdType>(whole[1] - whole[0] + 1) *
        (whole[3] - whole[2] + 1) * (whole[5] - whole[4] + 1);
      if (covered != wholeVoxels)
      {
        vtkErrorMacro("The pieces cover " << covered << " of the whole extent's " << wholeVoxels
                                          << " points; every point must be in some piece.");
        return 0;
      }
      range[0] = v[1];
      range[1] = -v[2];
      // The reach rule: level L stays local while 5 sigma_L fits in the
      // narrowest ghost width along every axis.
      const int ghost = static_cast<int>(std::min<double>(VTK_INT_MAX, v[3]));
      this->BuiltGhostWidth = ghost;
      double spacing[3];
      input->GetSpacing(spacing);
      firstGlobal = 0;
      while (firstGlobal < this->NumberOfLevels)
      {
        const double sigma = wholePlans[firstGlobal].Sigma;
        const double reach = 5.0 * sigma / std::min({ spacing[0], spacing[1], spacing[2] });
        if (!(reach <= ghost))
        {
          break;
        }
        ++firstGlobal;
      }
      const int asked =
        this->FirstGlobalLevel >= 0 ? this->FirstGlobalLevel : this->AutomaticFirstGlobalLevel;
      if (asked >= 0)
      {
        firstGlobal = std::min(firstGlobal, asked);
      }
      firstGlobal = std::min(firstGlobal, this->NumberOfLevels);
      for (int level = firstGlobal; level < this->NumberOfLevels; ++level)
      {
        internals.Plans[level] = wholePlans[level];
      }
      if (firstGlobal < this->NumberOfLevels)
      {
        const int* d = wholePlans[firstGlobal].Dims;
        stages.SecondSize = static_cast<size_t>(d[0]) * d[1] * d[2] * C;
        stages.SecondPending = true;
      }
    }
    if (!this->SetNormalization(range, nonFinite))
    {
      return 0;
    }
    passWeight = 0.1 * voxelsOf(internals.Plans[0].Dims) / total;
    if (!endPass())
    {
      return 1;
    }

    // One pass over a z-range of output slices; the grain leaves a few
    // chunks per thread for balance, each large against its halo.
    const std::thread::id mainThread = std::this_thread::get_id();
    auto runPass = [&](PassContext& ctx)
    {
      ctx.Moments = C;
      ctx.Pass = ++internals.Passes;
      ctx.Abort = &abortFlag;
      ctx.Done = &done;
      ctx.MainThread = mainThread;
      ctx.Report = &report;
      done = 0;
      passSlices = ctx.OutDims[2];
      passWeight = voxelsOf(ctx.OutDims) / total;
      const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
      const vtkIdType grain = std::max<vtkIdType>(4, passSlices / (4 * threads));
      vtkSMPTools::For(0, passSlices, grain,
        [&](vtkIdType begin, vtkIdType end)
        { kernels.Run(ctx, internals.States.Local(), begin, end); });
      return endPass();
    };
    auto fromScalars = [&](PassContext& ctx)
    {
      ctx.Loader = loader;
      ctx.Scalars = data;
      ctx.Components = stride;
      ctx.Component = component;
      ctx.Shift = this->ScalarShift;
      ctx.Scale = this->ScalarScale;
    };
    const float identity = 1.0f;

    const float* quarterBase = nullptr;
    if (this->StartLevel == QuarterResolution)
    {
      // The first halving alone, unblurred: level 0 halves it again.
      PassContext ctx;
      std::copy(dims, dims + 3, ctx.InDims);
      std::copy(halvedDims, halvedDims + 3, ctx.OutDims);
      ctx.Halve = true;
      for (int a = 0; a < 3; ++a)
      {
        ctx.Kernels[a] = &identity;
        ctx.Taps[a] = 1;
      }
      fromScalars(ctx);
      ctx.OutFloat = internals.QuarterBase.Resize(static_cast<size_t>(voxelsOf(halvedDims)) * C);
      quarterBase = ctx.OutFloat;
      if (!runPass(ctx))
      {
        return 1;
      }
    }

    internals.Levels.resize(this->NumberOfLevels);
    int extent[6];
    input->GetExtent(extent);
    double indexOrigin[3] = { static_cast<double>(extent[0]), static_cast<double>(extent[2]),
      static_cast<double>(extent[4]) };
    double worldOrigin[3];
    input->TransformContinuousIndexToPhysicalPoint(indexOrigin, worldOrigin);

    const float* previous = quarterBase;
    const int* previousDims = halvedDims;
    for (int level = 0; level < this->NumberOfLevels; ++level)
    {
      const LevelPlan& plan = internals.Plans[level];
      const vtkIdType count = static_cast<vtkIdType>(voxelsOf(plan.Dims));

      // Reuse the level's image and array when the layout is the same.
      vtkSmartPointer<vtkImageData>& image = internals.Levels[level];
      if (!image)
      {
        image = vtkSmartPointer<vtkImageData>::New();
      }
      vtkDataArray* moments = image->GetPointData()->GetArray("Moments");
      const int wantedType = half ? VTK_UNSIGNED_SHORT : VTK_FLOAT;
      if (!moments || moments->GetDataType() != wantedType ||
        moments->GetNumberOfComponents() != C || moments->GetNumberOfTuples() != count)
      {
        vtkSmartPointer<vtkDataArray> created;
        if (half)
        {
          created = NewLargeArray<vtkUnsignedShortArray>(C, count);
        }
        else
        {
          created = NewLargeArray<vtkFloatArray>(C, count);
        }
        created->SetName("Moments");
        image->GetPointData()->Initialize();
        image->GetPointData()->SetScalars(created);
        moments = created;
      }

      if (distributed && level == firstGlobal)
      {
        // The first global level: this process's owned voxels' share over
        // the whole grid, summed over processes.
        const int wholeDims[3] = { whole[1] - whole[0] + 1, whole[3] - whole[2] + 1,
          whole[5] - whole[4] + 1 };
        AxisOperator ops[3];
        for (int a = 0; a < 3; ++a)
        {
          ops[a] = MakeAxisOperator(wholeDims[a], wholePlans, this->StartLevel, level, a);
        }
        std::vector<double> sum(stages.SecondSize + 1, 0.0);
        const int owned[6] = { piece[0] - inputExtent[0], piece[1] - inputExtent[0],
          piece[2] - inputExtent[2], piece[3] - inputExtent[2], piece[4] - inputExtent[4],
          piece[5] - inputExtent[4] };
        const int wholeOffset[3] = { inputExtent[0] - whole[0], inputExtent[2] - whole[2],
          inputExtent[4] - whole[4] };
        const int rank = this->Controller->GetLocalProcessId();
        const std::vector<int>& pieces = stages.Pieces;
        // The points of a lower rank's piece are that rank's.
        const std::function<const unsigned char*(int, int, std::vector<unsigned char>&)> mask =
          [&](int y, int z, std::vector<unsigned char>& row) -> const unsigned char*
        {
          const int gy = y + inputExtent[2], gz = z + inputExtent[4];
          bool any = false;
          for (int q = 0; q < rank; ++q)
          {
            const int* o = &pieces[6 * static_cast<size_t>(q)];
            if (gy < o[2] || gy > o[3] || gz < o[4] || gz > o[5] || o[1] < piece[0] ||
              o[0] > piece[1])
            {
              continue;
            }
            if (!any)
            {
              row.assign(static_cast<size_t>(piece[1] - piece[0] + 1), 1);
              any = true;
            }
            for (int x = std::max(o[0], piece[0]); x <= std::min(o[1], piece[1]); ++x)
            {
              row[x - piece[0]] = 0;
            }
          }
          return any ? row.data() : nullptr;
        };
        switch (dataType)
        {
          vtkTemplateMacro(
            AccumulateGlobalLevel(static_cast<const VTK_TT*>(data) + component, stride, dims, owned,
              wholeOffset, ops, C, this->ScalarShift, this->ScalarScale, mask, sum.data()));
        }
        if (!stages.Second(sum, true))
        {
          vtkErrorMacro("The distributed map was not built: another process failed.");
          output->Initialize();
          return 0;
        }
        float* values = half
          ? internals.FloatLevels[level % 2].Resize(static_cast<size_t>(count) * C)
          : static_cast<float*>(moments->GetVoidPointer(0));
        for (size_t e = 0; e < stages.SecondSize; ++e)
        {
          values[e] = static_cast<float>(sum[e]);
        }
        if (half)
        {
          unsigned short* bits = static_cast<unsigned short*>(moments->GetVoidPointer(0));
          for (size_t e = 0; e < stages.SecondSize; ++e)
          {
            bits[e] = glm::packHalf1x16(values[e]);
          }
        }
        previous = values;
        previousDims = plan.Dims;
        moments->Modified();
      }
      else
      {
        PassContext ctx;
        std::copy(plan.Dims, plan.Dims + 3, ctx.OutDims);
        for (int a = 0; a < 3; ++a)
        {
          ctx.Kernels[a] = plan.Kernels[a].data();
          ctx.Taps[a] = static_cast<int>(plan.Kernels[a].size());
        }
        if (previous)
        {
          ctx.Level = previous;
          std::copy(previousDims, previousDims + 3, ctx.InDims);
          ctx.Halve = true;
        }
        else
        {
          fromScalars(ctx);
          std::copy(dims, dims + 3, ctx.InDims);
          ctx.Halve = this->StartLevel == HalfResolution;
        }
        if (half)
        {
          ctx.OutHalf = static_cast<unsigned short*>(moments->GetVoidPointer(0));
          if (level + 1 < this->NumberOfLevels)
          {
            // The next level halves the float values, not their rounding.
            ctx.OutFloat = internals.FloatLevels[level % 2].Resize(static_cast<size_t>(count) * C);
          }
        }
        else
        {
          ctx.OutFloat = static_cast<float*>(moments->GetVoidPointer(0));
        }
        if (!runPass(ctx))
        {
          output->Initialize();
          return 1;
        }
        previous = ctx.OutFloat;
        previousDims = plan.Dims;
        moments->Modified();
      }

      image->SetDimensions(plan.Dims);
      image->SetSpacing(plan.Spacing);
      if (distributed && level >= firstGlobal)
      {
        // A global level overlays the whole extent.
        const double wholeOrigin[3] = { static_cast<double>(whole[0]),
          static_cast<double>(whole[2]), static_cast<double>(whole[4]) };
        double origin[3];
        input->TransformContinuousIndexToPhysicalPoint(wholeOrigin, origin);
        image->SetOrigin(origin);
      }
      else
      {
        image->SetOrigin(worldOrigin);
      }
      image->SetDirectionMatrix(input->GetDirectionMatrix());
      vtkFieldData* fields = image->GetFieldData();
      fields->Initialize();
      auto addValue = [fields](const char* name, int n, const double* values)
      {
        vtkNew<vtkDoubleArray> array;
        array->SetName(name);
        array->SetNumberOfComponents(n);
        array->InsertNextTuple(values);
        fields->AddArray(array);
      };
      addValue("ScalarShift", 1, &this->ScalarShift);
      addValue("ScalarScale", 1, &this->ScalarScale);
      addValue("KernelSigma", 1, &plan.Sigma);
      image->Modified();
      output->SetBlock(level, image);
    }
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Out of memory while building the map of a " << dims[0] << " x " << dims[1]
                                                               << " x " << dims[2] << " volume.");
    this->ReleaseWorkingMemory();
    output->Initialize();
    return 0;
  }
  internals.BuiltLevels = this->NumberOfLevels;
  this->BuiltFirstGlobalLevel = firstGlobal;
  this->CommunicationSize = stages.Bytes;
  if (distributed)
  {
    std::copy_n(whole, 6, this->BuiltWholeExtent);
    std::copy_n(piece, 6, this->BuiltPieceExtent);
  }
  ++this->NumberOfBuilds;
  return 1;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InputComponent: " << this->InputComponent << "\n";
  os << indent << "StartLevel: "
     << (this->StartLevel == FullResolution
            ? "FullResolution"
            : (this->StartLevel == HalfResolution ? "HalfResolution" : "QuarterResolution"))
     << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "NumberOfMoments: " << this->NumberOfMoments << "\n";
  os << indent << "StorageType: " << (this->StorageType == Float16 ? "Float16" : "Float32") << "\n";
  os << indent << "MaximumMemorySize: " << this->MaximumMemorySize << "\n";
  os << indent << "NormalizationRange: " << this->NormalizationRange[0] << " "
     << this->NormalizationRange[1] << "\n";
  os << indent << "ScalarShift: " << this->ScalarShift << "\n";
  os << indent << "ScalarScale: " << this->ScalarScale << "\n";
  os << indent << "NumberOfNonFiniteValues: " << this->NumberOfNonFiniteValues << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
  os << indent << "PieceExtent: " << this->PieceExtent[0] << " " << this->PieceExtent[1] << " "
     << this->PieceExtent[2] << " " << this->PieceExtent[3] << " " << this->PieceExtent[4] << " "
     << this->PieceExtent[5] << "\n";
  os << indent << "FirstGlobalLevel: " << this->FirstGlobalLevel << "\n";
  os << indent << "AutomaticFirstGlobalLevel: " << this->AutomaticFirstGlobalLevel << "\n";
  os << indent << "BuiltFirstGlobalLevel: " << this->BuiltFirstGlobalLevel << "\n";
  os << indent << "BuiltGhostWidth: " << this->BuiltGhostWidth << "\n";
  os << indent << "CommunicationSize: " << this->CommunicationSize << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
  os << indent << "NumberOfBuiltLevels: " << this->Internals->BuiltLevels << "\n";
  os << indent << "Loops: " << SelectKernels().Name << "\n";
  os << indent << "WorkingMemorySize: " << this->GetWorkingMemorySize() << "\n";
  for (int level = 0; level < this->Internals->BuiltLevels; ++level)
  {
    const LevelPlan& plan = this->Internals->Plans[level];
    os << indent << "Level " << level << ": " << plan.Dims[0] << " x " << plan.Dims[1] << " x "
       << plan.Dims[2] << ", sigma " << plan.Sigma << "\n";
  }
}
VTK_ABI_NAMESPACE_END
