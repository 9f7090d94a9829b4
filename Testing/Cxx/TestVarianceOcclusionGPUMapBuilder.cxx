// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The GPU builder of the map against the CPU map, level by level, on the
// same data: every scalar type the ray caster uploads (uint8, int8, uint16,
// int16, int32, uint32, float, double; the floats with NaN and infinities),
// an odd size (37 x 23 x 19) with anisotropic spacing, two and four
// moments, float32 and float16 storage, the three start levels, a component
// of three-component scalars and a struct-of-arrays array.
//
// Tolerances: float32 levels hold the same sums in another order (the GPU
// halves the three axes in one pass, and its compiler may fuse multiply-adds):
// at most 1e-5 apart on moments in [0, 1]. Float16 levels are the rounding of
// values that far apart: at most 2^-11 relative plus one float16 ulp.
// Every comparison fails on NaN.
//
// A rebuild with changed data of the same size must reuse every texture and
// still match, and the levels must have the layout the mapper uploads.

#include "vtkVarianceOcclusionGPUMapBuilder.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestCompare.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVarianceOcclusionOpenGL.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace
{
/// A smooth field with some noise in [0, 1], moved by `phase`.
double Field(int i, int j, int k, double phase)
{
  const double smooth = 0.5 + 0.25 * std::sin(0.31 * i + phase) * std::cos(0.23 * j) +
    0.2 * std::sin(0.41 * k - 0.5 * phase);
  unsigned int h = static_cast<unsigned int>(i * 73856093u ^ j * 19349663u ^ k * 83492791u);
  h = (h ^ (h >> 13)) * 1274126177u;
  const double noise = ((h >> 8) & 0xffff) / 65535.0 - 0.5;
  return std::min(1.0, std::max(0.0, smooth + 0.1 * noise));
}

/// How the scalars are stored: one component, the field in component 1 of
/// three, or a float array of struct-of-arrays layout.
enum Layouts
{
  OneComponent = 0,
  ThreeComponents = 1,
  StructOfArrays = 2
};

/// An image of @a type spanning most of the type's range.
vtkSmartPointer<vtkImageData> MakeImage(int type, const int dims[3], double phase, int layout)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(1.0, 1.3, 0.8);
  image->SetOrigin(-3.0, 2.0, 0.5);
  image->AllocateScalars(type, layout == ThreeComponents ? 3 : 1);
  if (layout == StructOfArrays)
  {
    vtkNew<vtkSOADataArrayTemplate<float>> soa;
    soa->SetNumberOfComponents(1);
    soa->SetNumberOfTuples(image->GetNumberOfPoints());
    soa->SetName("SOA");
    image->GetPointData()->SetScalars(soa);
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int component = layout == ThreeComponents ? 1 : 0;
  double low = scalars->GetDataTypeMin(), high = scalars->GetDataTypeMax();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    low = -1e3;
    high = 5e3;
  }
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        scalars->SetComponent(
          id, component, std::floor(low + (high - low) * Field(i, j, k, phase)));
        if (layout == ThreeComponents)
        {
          // Other components that must not leak into the map.
          scalars->SetComponent(id, 0, high);
          scalars->SetComponent(id, 2, low + (high - low) * Field(j, k, i, 0.7));
        }
      }
    }
  }
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    scalars->SetComponent(17, component, std::numeric_limits<double>::quiet_NaN());
    scalars->SetComponent(400, component, std::numeric_limits<double>::infinity());
    scalars->SetComponent(999, component, -std::numeric_limits<double>::infinity());
  }
  return image;
}

/// The worst excess over the tolerance (<= 0 passes), and the worst
/// difference, of one level.
void CompareLevel(vtkDataArray* cpu, vtkDataArray* gpu, bool half, double& excess, double& worst)
{
  const vtkIdType n = cpu->GetNumberOfValues();
  if (!gpu || gpu->GetNumberOfValues() != n ||
    gpu->GetNumberOfComponents() != cpu->GetNumberOfComponents())
  {
    excess = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const auto* cpuBits = static_cast<const unsigned short*>(cpu->GetVoidPointer(0));
  const auto* gpuBits = static_cast<const unsigned short*>(gpu->GetVoidPointer(0));
  const auto* cpuFloats = static_cast<const float*>(cpu->GetVoidPointer(0));
  const auto* gpuFloats = static_cast<const float*>(gpu->GetVoidPointer(0));
  for (vtkIdType v = 0; v < n; ++v)
  {
    double a, b, tolerance;
    if (half)
    {
      a = glm::unpackHalf1x16(cpuBits[v]);
      b = glm::unpackHalf1x16(gpuBits[v]);
      const double m = std::max(std::abs(a), std::abs(b));
      // One float16 ulp at m: 2^(e - 10), subnormals 2^-24.
      const double ulp = m > 0.0 ? std::ldexp(1.0, std::max(-24, std::ilogb(m) - 10)) : 0.0;
      tolerance = std::ldexp(m, -11) + ulp + 1e-5;
    }
    else
    {
      a = cpuFloats[v];
      b = gpuFloats[v];
      tolerance = 1e-5;
    }
    const double difference = std::abs(a - b);
    worst = vtkVarianceOcclusionTest::Worse(worst, difference);
    excess = vtkVarianceOcclusionTest::Worse(excess, difference - tolerance);
  }
}

struct Case
{
  int Type;
  int Moments;
  int Storage;
  int Start;
  int Layout = OneComponent;
};

bool RunCase(vtkOpenGLRenderWindow* window, const Case& c, const int dims[3])
{
  vtkSmartPointer<vtkImageData> image = MakeImage(c.Type, dims, 0.0, c.Layout);
  const int component = c.Layout == ThreeComponents ? 1 : 0;
  vtkNew<vtkVarianceOcclusionMap> cpu;
  cpu->SetNumberOfMoments(c.Moments);
  cpu->SetStorageType(c.Storage);
  cpu->SetStartLevel(c.Start);
  cpu->SetInputComponent(component);
  cpu->SetInputData(image);
  vtkNew<vtkVarianceOcclusionMap> plan;
  plan->SetNumberOfMoments(c.Moments);
  plan->SetStorageType(c.Storage);
  plan->SetStartLevel(c.Start);
  plan->SetInputComponent(component);
  vtkNew<vtkVarianceOcclusionGPUMapBuilder> builder;

  bool ok = true;
  std::vector<vtkTextureObject*> firstTextures;
  for (int step = 0; step < 2 && ok; ++step)
  {
    if (step == 1)
    {
      // New data of the same size: the time-step case.
      image->ShallowCopy(MakeImage(c.Type, dims, 1.3, c.Layout));
      image->Modified();
    }
    cpu->Update();
    const auto begin = std::chrono::steady_clock::now();
    const bool built = builder->Build(window, plan, image);
    window->WaitForCompletion(); // glFinish: the GPU work, not just its submission
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (!built || builder->GetNumberOfLevels() != cpu->GetNumberOfBuiltLevels() ||
      builder->GetFailure() != vtkVarianceOcclusionGPUMapBuilder::NoFailure)
    {
      std::printf("FAIL %s: the GPU build failed (%s) or made %d levels instead of %d\n",
        vtkImageScalarTypeNameMacro(c.Type), builder->GetFailureReason().c_str(),
        builder->GetNumberOfLevels(), cpu->GetNumberOfBuiltLevels());
      return false;
    }
    if (plan->GetScalarShift() != cpu->GetScalarShift() ||
      plan->GetScalarScale() != cpu->GetScalarScale() || plan->GetNumberOfBuiltLevels() != 0)
    {
      std::printf("FAIL: the plan's normalisation differs from the build's\n");
      return false;
    }
    double excess = 0.0, worst = 0.0;
    for (int level = 0; level < cpu->GetNumberOfBuiltLevels(); ++level)
    {
      vtkDataArray* moments = cpu->GetLevel(level)->GetPointData()->GetArray("Moments");
      vtkSmartPointer<vtkDataArray> downloaded = builder->DownloadLevel(level);
      CompareLevel(
        moments, downloaded, c.Storage == vtkVarianceOcclusionMap::Float16, excess, worst);
      vtkTextureObject* texture = builder->GetLevelTexture(level);
      int levelDims[3];
      cpu->GetLevel(level)->GetDimensions(levelDims);
      const unsigned int format =
        c.Moments == 4 ? (c.Storage ? GL_RGBA16F : GL_RGBA32F) : (c.Storage ? GL_RG16F : GL_RG32F);
      if (static_cast<int>(texture->GetWidth()) != levelDims[0] ||
        static_cast<int>(texture->GetHeight()) != levelDims[1] ||
        static_cast<int>(texture->GetDepth()) != levelDims[2] ||
        texture->GetInternalFormat(VTK_FLOAT, c.Moments, false) != format ||
        texture->GetWrapS() != vtkTextureObject::ClampToBorder ||
        texture->GetWrapR() != vtkTextureObject::ClampToBorder ||
        texture->GetMagnificationFilter() != vtkTextureObject::Linear)
      {
        std::printf("FAIL: level %d's texture does not have the mapper's layout\n", level);
        ok = false;
      }
      if (step == 0)
      {
        firstTextures.push_back(texture);
      }
      else if (firstTextures[level] != texture)
      {
        std::printf("FAIL: the rebuild of level %d made a new texture\n", level);
        ok = false;
      }
    }
    const char* layouts[] = { "", ", component 1 of 3", ", SOA" };
    std::printf("%-15s moments %d %s start %d%s step %d: max |GPU - CPU| %.3g (over "
                "tolerance by %.3g), GPU build %.1f ms, %.2f MiB on the GPU\n",
      vtkImageScalarTypeNameMacro(c.Type), c.Moments, c.Storage ? "float16" : "float32", c.Start,
      layouts[c.Layout], step, worst, excess, 1e3 * seconds,
      builder->GetTextureMemorySize() / (1024.0 * 1024.0));
    if (!(excess <= 0.0))
    {
      std::printf("FAIL: the GPU levels differ from the CPU map's\n");
      ok = false;
    }
  }
  if (builder->GetNumberOfBuilds() != 2)
  {
    std::printf("FAIL: %d GPU builds counted instead of 2\n", builder->GetNumberOfBuilds());
    ok = false;
  }
  builder->ReleaseGraphicsResources(window);
  return ok;
}
} // namespace

int TestVarianceOcclusionGPUMapBuilder(int, char*[])
{
  vtkNew<vtkRenderWindow> renderWindow;
  vtkNew<vtkRenderer> renderer;
  renderWindow->AddRenderer(renderer);
  renderWindow->SetSize(64, 64);
  renderWindow->Render();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderWindow);
  if (!window)
  {
    std::printf("FAIL: no OpenGL render window\n");
    return EXIT_FAILURE;
  }
  window->MakeCurrent();

  const int dims[3] = { 37, 23, 19 };
  bool ok = true;
  const int types[] = { VTK_UNSIGNED_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_SHORT, VTK_SHORT, VTK_INT,
    VTK_UNSIGNED_INT, VTK_FLOAT, VTK_DOUBLE };
  for (int type : types)
  {
    for (int moments : { 2, 4 })
    {
      for (int storage : { vtkVarianceOcclusionMap::Float32, vtkVarianceOcclusionMap::Float16 })
      {
        ok = RunCase(
               window, { type, moments, storage, vtkVarianceOcclusionMap::HalfResolution }, dims) &&
          ok;
      }
    }
  }
  for (int start :
    { vtkVarianceOcclusionMap::FullResolution, vtkVarianceOcclusionMap::QuarterResolution })
  {
    ok = RunCase(window, { VTK_SHORT, 4, vtkVarianceOcclusionMap::Float32, start }, dims) && ok;
    ok = RunCase(window, { VTK_FLOAT, 2, vtkVarianceOcclusionMap::Float16, start }, dims) && ok;
  }
  // The map's component of multi-component scalars (8-bit: raw upload;
  // int32: normalised on the CPU), and an array of another memory layout.
  for (int type : { VTK_UNSIGNED_CHAR, VTK_INT })
  {
    ok = RunCase(window,
           { type, 4, vtkVarianceOcclusionMap::Float32, vtkVarianceOcclusionMap::HalfResolution,
             ThreeComponents },
           dims) &&
      ok;
  }
  ok = RunCase(window,
         { VTK_FLOAT, 2, vtkVarianceOcclusionMap::Float16, vtkVarianceOcclusionMap::HalfResolution,
           StructOfArrays },
         dims) &&
    ok;
  // Even sizes fold the last sample into its neighbour.
  const int even[3] = { 16, 10, 8 };
  ok = RunCase(window,
         { VTK_UNSIGNED_CHAR, 4, vtkVarianceOcclusionMap::Float32,
           vtkVarianceOcclusionMap::HalfResolution },
         even) &&
    ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
