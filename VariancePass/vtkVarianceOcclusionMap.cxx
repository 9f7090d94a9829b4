#include "vtkVarianceOcclusionMap.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedShortArray.h"

#include <vtksys/SystemInformation.hxx>

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <new>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkVarianceOcclusionMap);

namespace
{
constexpr int MaximumMoments = 4;

/// Dimensions after one halving: every second sample, the last kept.
int HalvedSize(int n)
{
  return (n - 1) / 2 + 1;
}

/// A C-channel float volume stored channel after channel (planar), so that
/// every filter pass runs over contiguous rows.
struct PlanarVolume
{
  int Dims[3] = { 0, 0, 0 };
  int Channels = 0;
  std::vector<float> Data;

  vtkIdType SliceSize() const { return static_cast<vtkIdType>(this->Dims[0]) * this->Dims[1]; }
  vtkIdType VoxelCount() const { return this->SliceSize() * this->Dims[2]; }
  float* Channel(int c) { return this->Data.data() + c * this->VoxelCount(); }
  const float* Channel(int c) const { return this->Data.data() + c * this->VoxelCount(); }
  void Resize(const int dims[3], int channels)
  {
    std::copy(dims, dims + 3, this->Dims);
    this->Channels = channels;
    // resize() keeps the pages of an earlier, larger build: no new page faults.
    this->Data.resize(static_cast<size_t>(this->VoxelCount()) * channels);
  }
};

/// Sampled Gaussian on [-r, r], normalised, whose discrete variance (in
/// samples^2) equals the requested one. A variance of ~0 gives the identity.
std::vector<float> MakeKernel(double variance)
{
  if (variance < 1e-9)
  {
    return { 1.0f };
  }
  int radius = std::max(1, static_cast<int>(std::ceil(2.0 * std::sqrt(variance))));
  // A kernel of radius r cannot exceed the box's variance r(r+1)/3.
  while (radius * (radius + 1) / 3.0 < 1.05 * variance)
  {
    ++radius;
  }
  auto discreteVariance = [radius](double sigma) {
    double sum = 0.0, second = 0.0;
    for (int i = -radius; i <= radius; ++i)
    {
      const double w = std::exp(-0.5 * i * i / (sigma * sigma));
      sum += w;
      second += w * i * i;
    }
    return second / sum;
  };
  double low = 1e-3, high = 1e3;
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
};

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
  auto halve = [&]() {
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
      plan.Kernels[a] = MakeKernel(missing / (gridSpacing[a] * gridSpacing[a]));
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

/// out[o] = halving prefilter of in at 2o, for one row.
void HalveRow(const float* in, int n, float* out)
{
  const int no = HalvedSize(n);
  if (n == 1)
  {
    out[0] = in[0];
    return;
  }
  out[0] = 0.75f * in[0] + 0.25f * in[1];
  int o = 1;
  for (; o < no - 1; ++o)
  {
    out[o] = 0.25f * in[2 * o - 1] + 0.5f * in[2 * o] + 0.25f * in[2 * o + 1];
  }
  if (o < no)
  {
    const int c = 2 * o;
    out[o] = 0.25f * in[c - 1] + 0.5f * in[c] + 0.25f * (c + 1 < n ? in[c + 1] : in[c]);
  }
}

/// Halves a volume given slice by slice by a source, into out (planar).
/// Source: int Channels() and void Slice(int z, float* planarSlice).
/// Slices are cached so that each input slice is read once per chunk.
template <class Source>
struct HalveWorker
{
  Source& Input;
  int InDims[3];
  PlanarVolume& Out;
  int Channels;
  vtkSMPThreadLocal<std::vector<float>> Scratch;

  HalveWorker(Source& input, const int inDims[3], PlanarVolume& out)
    : Input(input)
    , InDims{ inDims[0], inDims[1], inDims[2] }
    , Out(out)
    , Channels(input.Channels())
  {
  }

  void Initialize() {}
  void Reduce() {}

  void operator()(vtkIdType beginK, vtkIdType endK)
  {
    const int nx = this->InDims[0], ny = this->InDims[1], nz = this->InDims[2];
    const int nxo = this->Out.Dims[0], nyo = this->Out.Dims[1];
    const vtkIdType inSlice = static_cast<vtkIdType>(nx) * ny;
    const vtkIdType rowsSlice = static_cast<vtkIdType>(nx) * nyo;
    const vtkIdType outSlice = static_cast<vtkIdType>(nxo) * nyo;
    const int C = this->Channels;

    // Layout: one input slice, one y-halved slice, three cached xy-halved slices.
    std::vector<float>& scratch = this->Scratch.Local();
    scratch.resize(C * (inSlice + rowsSlice + 3 * outSlice));
    float* slice = scratch.data();
    float* rows = slice + C * inSlice;
    float* cache = rows + C * rowsSlice;
    int cachedZ[3] = { -1, -1, -1 };

    auto halvedSlice = [&](int z) -> const float* {
      float* target = cache + (z % 3) * C * outSlice;
      if (cachedZ[z % 3] == z)
      {
        return target;
      }
      this->Input.Slice(z, slice);
      for (int c = 0; c < C; ++c)
      {
        const float* s = slice + c * inSlice;
        float* r = rows + c * rowsSlice;
        for (int jo = 0; jo < nyo; ++jo)
        {
          Weighted taps[3];
          const int count = HalvingTaps(jo, ny, taps);
          float* out = r + static_cast<vtkIdType>(jo) * nx;
          const float* row0 = s + static_cast<vtkIdType>(taps[0].Index) * nx;
          const float w0 = taps[0].Weight;
          for (int i = 0; i < nx; ++i)
          {
            out[i] = w0 * row0[i];
          }
          for (int t = 1; t < count; ++t)
          {
            const float* row = s + static_cast<vtkIdType>(taps[t].Index) * nx;
            const float w = taps[t].Weight;
            for (int i = 0; i < nx; ++i)
            {
              out[i] += w * row[i];
            }
          }
          HalveRow(out, nx, target + c * outSlice + static_cast<vtkIdType>(jo) * nxo);
        }
      }
      cachedZ[z % 3] = z;
      return target;
    };

    for (vtkIdType k = beginK; k < endK; ++k)
    {
      Weighted taps[3];
      const int count = HalvingTaps(static_cast<int>(k), nz, taps);
      const float* first = halvedSlice(taps[0].Index);
      for (int c = 0; c < C; ++c)
      {
        float* out = this->Out.Channel(c) + k * outSlice;
        const float* in = first + c * outSlice;
        const float w = taps[0].Weight;
        for (vtkIdType i = 0; i < outSlice; ++i)
        {
          out[i] = w * in[i];
        }
      }
      for (int t = 1; t < count; ++t)
      {
        const float* next = halvedSlice(taps[t].Index);
        for (int c = 0; c < C; ++c)
        {
          float* out = this->Out.Channel(c) + k * outSlice;
          const float* in = next + c * outSlice;
          const float w = taps[t].Weight;
          for (vtkIdType i = 0; i < outSlice; ++i)
          {
            out[i] += w * in[i];
          }
        }
      }
    }
  }
};

/// Slices of an already planar volume.
struct PlanarSource
{
  const PlanarVolume& Volume;
  int Channels() const { return this->Volume.Channels; }
  void Slice(int z, float* dst) const
  {
    const vtkIdType n = this->Volume.SliceSize();
    for (int c = 0; c < this->Volume.Channels; ++c)
    {
      std::copy_n(this->Volume.Channel(c) + z * n, n, dst + c * n);
    }
  }
};

/// Normalised moments x, x^2, ... of one component of the input scalars.
template <typename ArrayT>
struct MomentSource
{
  ArrayT* Array;
  int Component;
  int NumberOfComponents;
  int Dims[3];
  int MomentCount;
  double Shift;
  double Scale;
  vtkSMPThreadLocal<vtkIdType> NonFinite;

  int Channels() const { return this->MomentCount; }

  void Slice(int z, float* dst)
  {
    using ValueT = vtk::GetAPIType<ArrayT>;
    const vtkIdType n = static_cast<vtkIdType>(this->Dims[0]) * this->Dims[1];
    const vtkIdType start = n * z;
    auto values = vtk::DataArrayValueRange(this->Array);
    const int nc = this->NumberOfComponents;
    const int comp = this->Component;
    vtkIdType& nonFinite = this->NonFinite.Local();
    if (std::is_integral<ValueT>::value && sizeof(ValueT) <= 2)
    {
      // Exact in float: keep the per-voxel arithmetic in single precision.
      const float shift = static_cast<float>(this->Shift);
      const float scale = static_cast<float>(this->Scale);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const float v = static_cast<float>(values[(start + i) * nc + comp]);
        dst[i] = std::min(1.0f, std::max(0.0f, (v - shift) * scale));
      }
    }
    else
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        const double v = static_cast<double>(values[(start + i) * nc + comp]);
        double x = (v - this->Shift) * this->Scale;
        if (!std::isfinite(v))
        {
          ++nonFinite;
          x = (v > 0.0) ? 1.0 : 0.0; // +Inf: highest; NaN and -Inf: lowest
        }
        dst[i] = static_cast<float>(std::min(1.0, std::max(0.0, x)));
      }
    }
    for (int c = 1; c < this->MomentCount; ++c)
    {
      float* previous = dst + (c - 1) * n;
      float* current = dst + c * n;
      for (vtkIdType i = 0; i < n; ++i)
      {
        current[i] = previous[i] * dst[i];
      }
    }
  }

  vtkIdType CountNonFinite()
  {
    vtkIdType total = 0;
    for (vtkIdType v : this->NonFinite)
    {
      total += v;
    }
    return total;
  }
};

/// Runs f(begin, end) over [0, n) in a few sequential batches (each one
/// multi-threaded), reporting progress in between. Returns false on abort.
template <class Functor, class Progress>
bool ForInBatches(vtkIdType n, Functor& f, Progress& progress)
{
  const vtkIdType batches = std::min<vtkIdType>(n, 4);
  for (vtkIdType b = 0; b < batches; ++b)
  {
    const vtkIdType begin = n * b / batches, end = n * (b + 1) / batches;
    vtkSMPTools::For(begin, end, std::max<vtkIdType>(1, (end - begin) / 8), f);
    if (!progress(static_cast<double>(end) / n))
    {
      return false;
    }
  }
  return true;
}

/// Separable blur of a planar volume: xy per slice into a scratch volume,
/// then z. Borders repeat the edge sample.
struct BlurXYWorker
{
  const PlanarVolume& In;
  PlanarVolume& Out;
  const std::array<std::vector<float>, 3>& Kernels;
  vtkSMPThreadLocal<std::vector<float>> Scratch;

  void operator()(vtkIdType beginZ, vtkIdType endZ)
  {
    const int nx = this->In.Dims[0], ny = this->In.Dims[1];
    const std::vector<float>& kx = this->Kernels[0];
    const std::vector<float>& ky = this->Kernels[1];
    const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2);
    const vtkIdType sliceSize = this->In.SliceSize();
    std::vector<float>& scratch = this->Scratch.Local();
    scratch.resize(nx + 2 * rx + sliceSize);
    float* padded = scratch.data();
    float* rowsX = padded + nx + 2 * rx;
    for (vtkIdType z = beginZ; z < endZ; ++z)
    {
      for (int c = 0; c < this->In.Channels; ++c)
      {
        const float* slice = this->In.Channel(c) + z * sliceSize;
        for (int j = 0; j < ny; ++j)
        {
          const float* row = slice + static_cast<vtkIdType>(j) * nx;
          std::fill_n(padded, rx, row[0]);
          std::copy_n(row, nx, padded + rx);
          std::fill_n(padded + rx + nx, rx, row[nx - 1]);
          float* out = rowsX + static_cast<vtkIdType>(j) * nx;
          for (int i = 0; i < nx; ++i)
          {
            out[i] = kx[0] * padded[i];
          }
          for (int t = 1; t <= 2 * rx; ++t)
          {
            const float w = kx[t];
            const float* shifted = padded + t;
            for (int i = 0; i < nx; ++i)
            {
              out[i] += w * shifted[i];
            }
          }
        }
        float* target = this->Out.Channel(c) + z * sliceSize;
        for (int j = 0; j < ny; ++j)
        {
          float* out = target + static_cast<vtkIdType>(j) * nx;
          for (int t = 0; t <= 2 * ry; ++t)
          {
            const int jj = std::min(ny - 1, std::max(0, j + t - ry));
            const float* in = rowsX + static_cast<vtkIdType>(jj) * nx;
            const float w = ky[t];
            if (t == 0)
            {
              for (int i = 0; i < nx; ++i)
              {
                out[i] = w * in[i];
              }
            }
            else
            {
              for (int i = 0; i < nx; ++i)
              {
                out[i] += w * in[i];
              }
            }
          }
        }
      }
    }
  }
};

struct BlurZWorker
{
  const PlanarVolume& In;
  PlanarVolume& Out;
  const std::vector<float>& Kernel;

  void operator()(vtkIdType beginZ, vtkIdType endZ)
  {
    const int nz = this->In.Dims[2];
    const int rz = static_cast<int>(this->Kernel.size() / 2);
    const vtkIdType sliceSize = this->In.SliceSize();
    for (vtkIdType z = beginZ; z < endZ; ++z)
    {
      for (int c = 0; c < this->In.Channels; ++c)
      {
        float* out = this->Out.Channel(c) + z * sliceSize;
        for (int t = 0; t <= 2 * rz; ++t)
        {
          const vtkIdType zz = std::min<vtkIdType>(nz - 1, std::max<vtkIdType>(0, z + t - rz));
          const float* in = this->In.Channel(c) + zz * sliceSize;
          const float w = this->Kernel[t];
          if (t == 0)
          {
            for (vtkIdType i = 0; i < sliceSize; ++i)
            {
              out[i] = w * in[i];
            }
          }
          else
          {
            for (vtkIdType i = 0; i < sliceSize; ++i)
            {
              out[i] += w * in[i];
            }
          }
        }
      }
    }
  }
};

/// Interleaves a planar level into the output array (float or float16 bits).
template <typename OutT>
struct InterleaveWorker
{
  const PlanarVolume& In;
  OutT* Out;
  void operator()(vtkIdType begin, vtkIdType end)
  {
    const int C = this->In.Channels;
    for (int c = 0; c < C; ++c)
    {
      const float* in = this->In.Channel(c);
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (std::is_same<OutT, float>::value)
        {
          this->Out[i * C + c] = static_cast<OutT>(in[i]);
        }
        else
        {
          this->Out[i * C + c] = static_cast<OutT>(glm::packHalf1x16(in[i]));
        }
      }
    }
  }
};
/// Hands the array, at its concrete type, to a generic builder.
struct ForwardArray
{
  template <typename ArrayT, typename Builder>
  void operator()(ArrayT* array, Builder& build)
  {
    build(array);
  }
};
} // namespace

class vtkVarianceOcclusionMap::vtkInternals
{
public:
  std::vector<LevelPlan> Plans;
  PlanarVolume Base;     // level 0 before its blur
  PlanarVolume Halved;   // a level's input after its halving
  PlanarVolume Blurred;  // xy-blurred scratch
  std::vector<PlanarVolume> Planar; // every built level, planar
  std::vector<vtkSmartPointer<vtkImageData>> Levels;
  int BuiltLevels = 0;
};

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap::vtkVarianceOcclusionMap()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap::~vtkVarianceOcclusionMap() = default;

//------------------------------------------------------------------------------
int vtkVarianceOcclusionMap::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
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
  if (level < 0 || level >= static_cast<int>(this->Internals->Plans.size()) || axis < 0 ||
    axis > 2)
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
  size_t floats = this->Internals->Base.Data.capacity() +
    this->Internals->Halved.Data.capacity() + this->Internals->Blurred.Data.capacity();
  for (const PlanarVolume& volume : this->Internals->Planar)
  {
    floats += volume.Data.capacity();
  }
  return floats * sizeof(float);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionMap::ReleaseWorkingMemory()
{
  vtkInternals& internals = *this->Internals;
  internals.Base = PlanarVolume();
  internals.Halved = PlanarVolume();
  internals.Blurred = PlanarVolume();
  internals.Planar.clear();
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
  if (!input)
  {
    vtkErrorMacro("No input image: connect a vtkImageData to build the map from.");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType voxels = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0 || voxels <= 0)
  {
    vtkErrorMacro("The input image is empty (dimensions " << dims[0] << " x " << dims[1] << " x "
                                                          << dims[2] << ").");
    return 0;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("The input image has no point scalars to build the map from.");
    return 0;
  }
  const int components = scalars->GetNumberOfComponents();
  if (this->InputComponent >= components)
  {
    vtkErrorMacro("InputComponent " << this->InputComponent << " is out of range: the scalars \""
                                    << (scalars->GetName() ? scalars->GetName() : "")
                                    << "\" have " << components << " component(s).");
    return 0;
  }
  if (scalars->GetNumberOfTuples() != voxels)
  {
    vtkErrorMacro("The scalars have " << scalars->GetNumberOfTuples() << " tuples but the image has "
                                      << voxels << " points.");
    return 0;
  }
  double spacing[3];
  input->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::isfinite(spacing[a]) && spacing[a] > 0.0))
    {
      vtkErrorMacro("The input spacing must be positive and finite, axis " << a << " is "
                                                                           << spacing[a] << ".");
      return 0;
    }
  }

  // Plan first: the memory check must come before any allocation.
  internals.Plans = PlanLevels(dims, spacing, this->StartLevel, this->NumberOfLevels);
  const int C = this->NumberOfMoments;
  const double storedBytes = this->StorageType == Float16 ? 2.0 : 4.0;
  double baseVoxels = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    baseVoxels *= internals.Plans[0].Dims[a];
  }
  double levelVoxels = 0.0;
  for (const LevelPlan& plan : internals.Plans)
  {
    levelVoxels += static_cast<double>(plan.Dims[0]) * plan.Dims[1] * plan.Dims[2];
  }
  // Stored levels, their planar copies, and the base, halving and blur scratch.
  const double needed = levelVoxels * C * (storedBytes + 4.0) + 3.0 * baseVoxels * C * 4.0;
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
    levelVoxels * C > static_cast<double>(std::numeric_limits<vtkIdType>::max() / 8))
  {
    vtkErrorMacro("The map of a " << dims[0] << " x " << dims[1] << " x " << dims[2]
                                  << " volume needs " << needed / (1024.0 * 1024.0)
                                  << " MiB, more than the " << limit / (1024.0 * 1024.0)
                                  << " MiB allowed (MaximumMemorySize).");
    return 0;
  }

  double range[2];
  scalars->GetFiniteRange(range, this->InputComponent);
  if (!(range[0] <= range[1]))
  {
    vtkErrorMacro("The scalars have no finite value to build the map from.");
    return 0;
  }
  this->ScalarShift = range[0];
  this->ScalarScale = range[1] > range[0] ? 1.0 / (range[1] - range[0]) : 1.0;
  this->NumberOfNonFiniteValues = 0;

  bool aborted = false;
  auto progress = [this, &aborted](double fraction) {
    this->UpdateProgress(fraction);
    aborted = aborted || this->GetAbortExecute();
    return !aborted;
  };

  try
  {
    // Level 0's unblurred base: the moments at the start resolution.
    auto buildBase = [&](auto* array) {
      using ArrayT = typename std::remove_pointer<decltype(array)>::type;
      MomentSource<ArrayT> source{ array, this->InputComponent, components, { dims[0], dims[1], dims[2] },
        C, this->ScalarShift, this->ScalarScale, {} };
      auto baseProgress = [&](double f) {
        return progress(0.6 * f / std::max(1, this->StartLevel));
      };
      if (this->StartLevel == FullResolution)
      {
        internals.Base.Resize(dims, C);
        auto copy = [&](vtkIdType begin, vtkIdType end) {
          std::vector<float> slice(static_cast<size_t>(C) * dims[0] * dims[1]);
          const vtkIdType n = internals.Base.SliceSize();
          for (vtkIdType z = begin; z < end; ++z)
          {
            source.Slice(static_cast<int>(z), slice.data());
            for (int c = 0; c < C; ++c)
            {
              std::copy_n(slice.data() + c * n, n, internals.Base.Channel(c) + z * n);
            }
          }
        };
        if (!ForInBatches(dims[2], copy, baseProgress))
        {
          return;
        }
      }
      else
      {
        const int halvedDims[3] = { HalvedSize(dims[0]), HalvedSize(dims[1]), HalvedSize(dims[2]) };
        PlanarVolume& first = this->StartLevel == HalfResolution ? internals.Base : internals.Halved;
        first.Resize(halvedDims, C);
        HalveWorker<MomentSource<ArrayT>> worker(source, dims, first);
        if (!ForInBatches(halvedDims[2], worker, baseProgress))
        {
          return;
        }
        if (this->StartLevel == QuarterResolution)
        {
          internals.Base.Resize(internals.Plans[0].Dims, C);
          PlanarSource planar{ internals.Halved };
          HalveWorker<PlanarSource> second(planar, halvedDims, internals.Base);
          auto secondProgress = [&](double f) { return progress(0.3 + 0.3 * f); };
          if (!ForInBatches(internals.Base.Dims[2], second, secondProgress))
          {
            return;
          }
        }
      }
      this->NumberOfNonFiniteValues = source.CountNonFinite();
    };
    if (!vtkArrayDispatch::Dispatch::Execute(scalars, ForwardArray{}, buildBase))
    {
      buildBase(scalars); // any other array type, through the generic API
    }
    if (aborted)
    {
      return 1;
    }
    if (this->NumberOfNonFiniteValues > 0)
    {
      vtkWarningMacro(<< this->NumberOfNonFiniteValues
                      << " non-finite voxel(s): NaN and -Inf are treated as the lowest finite "
                         "value, +Inf as the highest.");
    }

    internals.Planar.resize(this->NumberOfLevels);
    internals.Levels.resize(this->NumberOfLevels);
    double origin[3];
    input->GetOrigin(origin);
    int extent[6];
    input->GetExtent(extent);
    double indexOrigin[3] = { static_cast<double>(extent[0]), static_cast<double>(extent[2]),
      static_cast<double>(extent[4]) };
    double worldOrigin[3];
    input->TransformContinuousIndexToPhysicalPoint(indexOrigin, worldOrigin);

    for (int level = 0; level < this->NumberOfLevels; ++level)
    {
      const LevelPlan& plan = internals.Plans[level];
      const PlanarVolume* source = &internals.Base;
      if (level > 0)
      {
        internals.Halved.Resize(plan.Dims, C);
        PlanarSource planar{ internals.Planar[level - 1] };
        HalveWorker<PlanarSource> worker(planar, internals.Planar[level - 1].Dims, internals.Halved);
        vtkSMPTools::For(0, plan.Dims[2], worker);
        source = &internals.Halved;
      }
      internals.Blurred.Resize(plan.Dims, C);
      internals.Planar[level].Resize(plan.Dims, C);
      BlurXYWorker xy{ *source, internals.Blurred, plan.Kernels, {} };
      vtkSMPTools::For(0, plan.Dims[2], xy);
      BlurZWorker z{ internals.Blurred, internals.Planar[level], plan.Kernels[2] };
      vtkSMPTools::For(0, plan.Dims[2], z);

      // Store: reuse the level's image and array when the layout is the same.
      vtkSmartPointer<vtkImageData>& image = internals.Levels[level];
      if (!image)
      {
        image = vtkSmartPointer<vtkImageData>::New();
      }
      const vtkIdType count = internals.Planar[level].VoxelCount();
      vtkDataArray* moments = image->GetPointData()->GetArray("Moments");
      const int wantedType = this->StorageType == Float16 ? VTK_UNSIGNED_SHORT : VTK_FLOAT;
      if (!moments || moments->GetDataType() != wantedType ||
        moments->GetNumberOfComponents() != C || moments->GetNumberOfTuples() != count)
      {
        vtkSmartPointer<vtkDataArray> created;
        if (wantedType == VTK_FLOAT)
        {
          created = vtkSmartPointer<vtkFloatArray>::New();
        }
        else
        {
          created = vtkSmartPointer<vtkUnsignedShortArray>::New();
        }
        created->SetName("Moments");
        created->SetNumberOfComponents(C);
        created->SetNumberOfTuples(count);
        image->GetPointData()->Initialize();
        image->GetPointData()->SetScalars(created);
        moments = created;
      }
      image->SetDimensions(plan.Dims);
      image->SetSpacing(plan.Spacing);
      image->SetOrigin(worldOrigin);
      image->SetDirectionMatrix(input->GetDirectionMatrix());
      if (wantedType == VTK_FLOAT)
      {
        InterleaveWorker<float> store{ internals.Planar[level],
          static_cast<float*>(moments->GetVoidPointer(0)) };
        vtkSMPTools::For(0, count, store);
      }
      else
      {
        InterleaveWorker<unsigned short> store{ internals.Planar[level],
          static_cast<unsigned short*>(moments->GetVoidPointer(0)) };
        vtkSMPTools::For(0, count, store);
      }
      moments->Modified();

      vtkFieldData* fields = image->GetFieldData();
      fields->Initialize();
      auto addValue = [fields](const char* name, int n, const double* values) {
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

      if (!progress(0.6 + 0.4 * (level + 1) / this->NumberOfLevels))
      {
        output->Initialize();
        return 1;
      }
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
  os << indent << "ScalarShift: " << this->ScalarShift << "\n";
  os << indent << "ScalarScale: " << this->ScalarScale << "\n";
  os << indent << "NumberOfNonFiniteValues: " << this->NumberOfNonFiniteValues << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
  os << indent << "NumberOfBuiltLevels: " << this->Internals->BuiltLevels << "\n";
  for (int level = 0; level < this->Internals->BuiltLevels; ++level)
  {
    const LevelPlan& plan = this->Internals->Plans[level];
    os << indent << "Level " << level << ": " << plan.Dims[0] << " x " << plan.Dims[1] << " x "
       << plan.Dims[2] << ", sigma " << plan.Sigma << "\n";
  }
}
