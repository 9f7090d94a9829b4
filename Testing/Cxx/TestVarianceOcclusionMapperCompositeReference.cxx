// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The composite blend mode's shader against the CPU reference renderer's
// composite path, pixel by pixel: the same rays marched front to back with
// the same per-sample formula on the same map
// (vtkVarianceOcclusionReferenceRenderer::SetBlendModeToComposite, its
// "CompositeMapOcclusionOnly" array), and the mapper's occlusion-only
// output (composited greys over black), on the synthetic scene at 64^3
// with a tissue-and-bone transfer function (tissue at opacity 0.08 from 40
// to 120, bone ramping to 0.8 at 170), for both occlusion models and both
// samplings, with the occlusion estimated per sample and precomputed.
//
// Tolerances: the two march the same rays, but VTK's ray caster places its
// samples from the box entry in texture space and rounds the map's lookups
// in float, so a silhouette pixel may meet a sample the reference does not
// (the fidelity report measured a median MAE of 0.003 and maxima of 0.1 to
// 0.3 at such edge pixels on the scene and the scans). Per sample
// (PrecomputeCompositeOcclusionOff): mean |difference| at most 0.01 and at
// most 2% of the pixels off by more than 0.1. A formula that differs from
// the reference's (another estimator, no tangent-plane share, the opacity
// model's path length) is off by more than that on most of the picture.
// Precomputed (the default): the volume holds the same formula at level
// 0's voxels, two data voxels apart here, and a sample interpolates it.
// Level 0's sigma is one lattice spacing, over which the normal sampling's
// occlusion (Phi at two sigma) changes by up to 0.3, and trilinear
// interpolation of such a profile is off by up to h^2/8 |O''|, about 0.03
// per axis, more where the normal turns within a cell (the spheres' rims):
// mean at most 0.02 and at most 5% of the pixels off by more than 0.1.
// TestVarianceOcclusionMapperCompositeVolume checks the volume's values
// themselves against an analytic case. The pictures must hold occlusion
// (mean grey below 0.97 over the drawn pixels) and the reference must draw
// at least 15% of them. NaN fails.
//
// The volume's CPU build has a baseline kernel, an AVX2 one and an
// AVX-512 one (vtkVarianceOcclusionAmbientVolume::SetInstructionSet); with
// neither fused multiply-adds nor reordered sums each must give the
// baseline's floats, bit for bit, in every precomputed case. A CPU without
// one must report a narrower one in use when it is asked for.

#include "vtkVarianceOcclusionAmbientVolume.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h" // the ambient volume's inline GetTexture
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace
{
constexpr int Size = 120;

vtkSmartPointer<vtkVolumeProperty> TissueAndBone(double unit)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(40.0, 0.0);
  opacity->AddPoint(70.0, 0.08);
  opacity->AddPoint(120.0, 0.08);
  opacity->AddPoint(170.0, 0.8);
  opacity->AddPoint(255.0, 0.8);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(40.0, 0.8, 0.4, 0.3);
  color->AddRGBPoint(170.0, 1.0, 1.0, 0.9);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(unit);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

/// The precomputed volume of a new mapper with @a parameters, built with
/// the kernel of @a instructionSet; empty where none was built.
std::vector<float> VolumeWith(int instructionSet, vtkRenderWindow* window, vtkVolume* actor,
  vtkImageData* volume, vtkVarianceOcclusionParameters* parameters)
{
  using AmbientVolume = vtkVarianceOcclusionAmbientVolume;
  AmbientVolume::SetInstructionSet(instructionSet);
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputData(volume);
  mapper->SetBlendModeToComposite();
  mapper->SetMapBuildModeToCPU();
  mapper->SetOutputModeToOcclusionOnly();
  mapper->SetOcclusionParameters(parameters);
  actor->SetMapper(mapper);
  window->Render();
  AmbientVolume::SetInstructionSet(AmbientVolume::InstructionSetAutomatic);
  vtkImageData* built = mapper->GetCompositeOcclusionVolume();
  vtkDataArray* values = built ? built->GetPointData()->GetArray("Occlusion") : nullptr;
  std::vector<float> copy;
  for (vtkIdType t = 0; values && t < values->GetNumberOfTuples(); ++t)
  {
    copy.push_back(static_cast<float>(values->GetComponent(t, 0)));
  }
  return copy;
}

/// Whether each kernel this CPU has (AVX2, AVX-512) builds the baseline's
/// floats, and a kernel it lacks falls back to a narrower one.
bool SameWithEveryKernel(vtkRenderWindow* window, vtkVolume* actor, vtkImageData* volume,
  vtkVarianceOcclusionParameters* parameters)
{
  using AmbientVolume = vtkVarianceOcclusionAmbientVolume;
  const std::vector<float> baseline =
    VolumeWith(AmbientVolume::InstructionSetBaseline, window, actor, volume, parameters);
  bool ok = !baseline.empty();
  const int kernels[] = { AmbientVolume::InstructionSetAVX2, AmbientVolume::InstructionSetAVX512 };
  for (const int kernel : kernels)
  {
    AmbientVolume::SetInstructionSet(kernel);
    const int inUse = AmbientVolume::GetInstructionSetInUse();
    AmbientVolume::SetInstructionSet(AmbientVolume::InstructionSetAutomatic);
    if (inUse != kernel)
    {
      const bool narrower = inUse < kernel && inUse >= AmbientVolume::InstructionSetBaseline;
      std::printf("  no %s kernel on this CPU or build, a narrower one in use: %s\n",
        AmbientVolume::InstructionSetToString(kernel), narrower ? "ok" : "FAILED");
      ok = ok && narrower;
      continue;
    }
    const std::vector<float> built = VolumeWith(kernel, window, actor, volume, parameters);
    size_t differing = 0;
    for (size_t t = 0; t < baseline.size() && t < built.size(); ++t)
    {
      // Bit for bit: NaN in both still differs from nothing but itself.
      differing += std::memcmp(&baseline[t], &built[t], sizeof(float)) != 0 ? 1 : 0;
    }
    const bool same = !baseline.empty() && baseline.size() == built.size() && differing == 0;
    std::printf("  the baseline and %s kernels: %zu of %zu voxels differ: %s\n",
      AmbientVolume::InstructionSetToString(kernel), differing, baseline.size(),
      same ? "ok" : "FAILED");
    ok = ok && same;
  }
  return ok;
}
}

int TestVarianceOcclusionMapperCompositeReference(int, char*[])
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(64);
  scene->Update();
  vtkImageData* volume = scene->GetOutput();
  double spacing[3];
  volume->GetSpacing(spacing);
  auto property = TissueAndBone(spacing[0]);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputData(volume);
  mapper->SetBlendModeToComposite();
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetOutputModeToOcclusionOnly();
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(actor);
  window->AddRenderer(renderer);
  vtkVarianceOcclusionTest::SetSceneCamera(renderer);

  using Parameters = vtkVarianceOcclusionParameters;
  bool ok = true;
  for (const bool precomputed : { false, true })
  {
    for (const int model : { Parameters::CompositeScalarMoments, Parameters::CompositeOpacityMap })
    {
      for (const int sampling : { Parameters::SamplingCones, Parameters::SamplingNormal })
      {
        vtkNew<Parameters> parameters;
        parameters->SetCompositeOcclusionModel(model);
        parameters->SetOcclusionSampling(sampling);

        vtkNew<vtkVarianceOcclusionReferenceRenderer> reference;
        reference->SetInputData(volume);
        reference->SetBlendModeToComposite();
        reference->SetVolumeProperty(property);
        reference->SetOcclusionParameters(parameters);
        reference->SetCamera(renderer->GetActiveCamera());
        reference->SetImageSize(Size, Size);
        reference->ComputeRayTracedOcclusionOff();
        reference->ComputeShadowVisibilityOff();
        reference->Update();
        vtkDataArray* formula =
          reference->GetOutput()->GetPointData()->GetArray("CompositeMapOcclusionOnly");
        vtkDataArray* alpha = reference->GetOutput()->GetPointData()->GetArray("CompositeAlpha");

        mapper->SetOcclusionParameters(parameters);
        mapper->SetPrecomputeCompositeOcclusion(precomputed);
        mapper->SetSampleDistance(reference->GetLastSampleDistance());
        const std::vector<unsigned char> picture = vtkVarianceOcclusionTest::RenderAndRead(window);

        double sum = 0.0, drawnGrey = 0.0;
        size_t off = 0, drawn = 0;
        const size_t pixels = picture.size() / 3;
        const bool sizesAgree = formula && alpha &&
          static_cast<size_t>(formula->GetNumberOfTuples()) == pixels && pixels > 0;
        for (size_t p = 0; sizesAgree && p < pixels; ++p)
        {
          const double expected = formula->GetComponent(static_cast<vtkIdType>(p), 0);
          const double observed = picture[3 * p] / 255.0;
          const double difference = std::abs(observed - expected);
          sum += difference;
          off += !(difference <= 0.1) ? 1 : 0;
          if (alpha->GetComponent(static_cast<vtkIdType>(p), 0) > 0.01)
          {
            ++drawn;
            drawnGrey += expected;
          }
        }
        const double mean = sizesAgree ? sum / pixels : std::nan("");
        const double offShare = sizesAgree ? double(off) / pixels : std::nan("");
        const double meanGrey = drawn ? drawnGrey / drawn : std::nan("");
        const double meanLimit = precomputed ? 0.02 : 0.01;
        const double offLimit = precomputed ? 0.05 : 0.02;
        const bool caseOk = mean <= meanLimit && offShare <= offLimit && meanGrey < 0.97 &&
          drawn >= 0.15 * pixels && mapper->GetCompositeOcclusionPrecomputed() == precomputed;
        std::printf("%s%s, %s: mean |mapper - reference| %.4f, %.2f%% of pixels off by > 0.1, "
                    "%zu drawn pixels of mean grey %.3f: %s\n",
          precomputed ? "precomputed, " : "per sample, ",
          Parameters::CompositeOcclusionModelToString(model),
          Parameters::SamplingModeToString(sampling), mean, 100.0 * offShare, drawn, meanGrey,
          caseOk ? "ok" : "FAILED");
        ok = ok && caseOk;
        if (precomputed)
        {
          ok = SameWithEveryKernel(window, actor, volume, parameters) && ok;
          actor->SetMapper(mapper);
        }
      }
    }
  }
  return ok ? 0 : 1;
}
