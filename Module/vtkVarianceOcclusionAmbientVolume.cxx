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
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <utility>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionAmbientVolume);

#if defined(__GNUC__)
#define VO_NOINLINE __attribute__((noinline))
#else
#define VO_NOINLINE
#endif
// GCC on x86 also builds the kernel for AVX2 and AVX-512, chosen at run
// time.
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__))
#define VO_X86_KERNELS 1
#else
#define VO_X86_KERNELS 0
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
};

// The kernel once per instruction set. The pragma comes after every
// header: what they define keeps the baseline's instructions wherever it is
// not inlined, so that no shared inline function is left in AVX for
// callers elsewhere. Only the AVX kernels read two samples' taps per
// vector: SSE2 splits such a vector and runs twice as slow.
#define VO_KERNEL_TAP_PAIRS 0
namespace baseline
{
#include "vtkVarianceOcclusionAmbientVolumeKernel.inl"
}
#undef VO_KERNEL_TAP_PAIRS
#if VO_X86_KERNELS
#define VO_KERNEL_TAP_PAIRS 1
#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2
{
#include "vtkVarianceOcclusionAmbientVolumeKernel.inl"
}
#pragma GCC pop_options
// x86-64-v4's AVX-512 subsets, at GCC's own vector width.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512bw,avx512dq,avx512cd")
namespace avx512
{
#include "vtkVarianceOcclusionAmbientVolumeKernel.inl"
}
#pragma GCC pop_options
#undef VO_KERNEL_TAP_PAIRS
#endif

/// Computes the wanted voxels not computed yet, with one instruction set's
/// estimator and worker.
template <typename EstimatorT, typename WorkerT>
void BuildVoxels(const Frame& u, const std::vector<Level>& levels,
  const std::vector<float>* opacityTable, vtkDataArray* scalars, vtkImageData* field, int component,
  const unsigned char* wanted, unsigned char* computed, float* out)
{
  const EstimatorT estimator(u, levels, opacityTable);
  WorkerT worker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, worker, estimator, field, component, levels[0], wanted, computed, out))
  {
    worker(scalars, estimator, field, component, levels[0], wanted, computed, out);
  }
}

std::atomic<int> InstructionSet(vtkVarianceOcclusionAmbientVolume::InstructionSetAutomatic);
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
        // The kernels index a level's padded voxels in int.
        if (in.Levels[i].Moments.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
        {
          vtkErrorMacro("The occlusion map's level "
            << i << " has " << in.Levels[i].Moments.size()
            << " voxels with its padding, more than the CPU build of the composite occlusion "
               "indexes.");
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
    // A rebuild of the same lattice refills the volume it has: a drag step
    // then touches no fresh pages.
    vtkFloatArray* values = this->Volume
      ? vtkFloatArray::SafeDownCast(this->Volume->GetPointData()->GetScalars())
      : nullptr;
    if (!values || values->GetNumberOfTuples() != count || values->GetNumberOfComponents() != 1)
    {
      vtkNew<vtkFloatArray> created;
      created->SetName("Occlusion");
      created->SetNumberOfTuples(count);
      this->Volume = vtkSmartPointer<vtkImageData>::New();
      this->Volume->GetPointData()->SetScalars(created);
      values = created;
    }
    values->FillValue(0.0f);
    this->Volume->SetDimensions(lattice.Dims);
    this->Volume->SetOrigin(lattice.Origin);
    this->Volume->SetSpacing(lattice.Spacing);
    in.Computed.assign(count, 0);
    in.Signature = std::move(signature);
  }
  const Level& lattice = in.Levels[0];
  const size_t count = in.Computed.size();

  // The voxels a drawn sample may read; all of them without a mask.
  if (inputs.Visible && inputs.Visible->size() == count)
  {
    in.Wanted = *inputs.Visible;
  }
  else
  {
    in.Wanted.assign(count, 1);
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
  const std::vector<float>* table = inputs.OpacityTable ? inputs.OpacityTable : &noTable;
  const int instructionSet = GetInstructionSetInUse();
#if VO_X86_KERNELS
  if (instructionSet == InstructionSetAVX512)
  {
    BuildVoxels<avx512::Estimator, avx512::BuildWorker>(u, in.Levels, table, inputs.Scalars,
      inputs.Field, inputs.Component, in.Wanted.data(), in.Computed.data(), out);
  }
  else if (instructionSet == InstructionSetAVX2)
  {
    BuildVoxels<avx2::Estimator, avx2::BuildWorker>(u, in.Levels, table, inputs.Scalars,
      inputs.Field, inputs.Component, in.Wanted.data(), in.Computed.data(), out);
  }
  else
#endif
  {
    BuildVoxels<baseline::Estimator, baseline::BuildWorker>(u, in.Levels, table, inputs.Scalars,
      inputs.Field, inputs.Component, in.Wanted.data(), in.Computed.data(), out);
  }
  this->Volume->Modified();
  in.Uploaded = false;
  ++this->NumberOfBuilds;
  return true;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionAmbientVolume::SetInstructionSet(int set)
{
  InstructionSet = std::max(static_cast<int>(InstructionSetAutomatic),
    std::min(set, static_cast<int>(InstructionSetAVX512)));
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionAmbientVolume::GetInstructionSet()
{
  return InstructionSet;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionAmbientVolume::GetInstructionSetInUse()
{
  const int asked = InstructionSet == InstructionSetAutomatic
    ? static_cast<int>(InstructionSetAVX512)
    : InstructionSet.load();
#if VO_X86_KERNELS
  static const bool hasAVX512 = __builtin_cpu_supports("avx512f") &&
    __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
    __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512cd");
  static const bool hasAVX2 = __builtin_cpu_supports("avx2");
  if (asked >= InstructionSetAVX512 && hasAVX512)
  {
    return InstructionSetAVX512;
  }
  if (asked >= InstructionSetAVX2 && hasAVX2)
  {
    return InstructionSetAVX2;
  }
#else
  (void)asked;
#endif
  return InstructionSetBaseline;
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionAmbientVolume::InstructionSetToString(int set)
{
  switch (set)
  {
    case InstructionSetAutomatic:
      return "automatic";
    case InstructionSetBaseline:
      return "baseline";
    case InstructionSetAVX2:
      return "AVX2";
    case InstructionSetAVX512:
      return "AVX-512";
    default:
      return "unknown";
  }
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
