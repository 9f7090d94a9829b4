// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The composite blend mode (direct volume rendering) of
// vtkVarianceOcclusionReferenceRenderer, against analytic oracles:
//
// (i) A floor under a wide translucent slab. The scalars are ordered so that
//     no material's band of the transfer function lies between two others
//     that touch (slab 0 < empty 100 < floor 200): the slab (opacity a) and
//     the floor (opacity 1) each border empty space only, with their
//     boundaries where the trilinear field crosses 50 and 149, halfway
//     between voxels. A camera under the slab (its near plane in the gap)
//     sees one opaque floor sample per pixel, exactly on the floor's
//     surface, so its composited occlusion-only grey is 1 - o of that
//     sample. The ray-traced occlusion there is the hemisphere integral
//     int_0^1 2 c (1 - (1 - a)^(L(c) / u)) dc, L(c) the length within reach
//     R of the slab along a ray of polar cosine c, computed here from the
//     geometry alone. A second volume without the floor checks the
//     composited alpha of a vertical ray, 1 - (1 - a)^(d / u). The floor's
//     shadow under a light straight up is the slab's transmittance: along
//     the vertical (hard shadows) and averaged over the light's cone (soft
//     shadows), integrated here.
//     A layer of dense material alone checks layer entry
//     (CompositeLayerEntryOcclusion): every sample takes the truth of its
//     layer's first sample, traced from out of the layer.
// (ii) Bimodal exactness: values 0 and 1 only and a step opacity function
//     (0 below, 1 at 1) make every voxel's opacity its indicator, so the
//     opacity map's first moment is the scalar map's fraction p; with the
//     threshold at the upper value Chebyshev's bound on the scalar map is
//     exactly p (the paper's section 3.4), and both models' formula must
//     agree per sample, hence per composited pixel.
// (iii) Occlusion only darkens: on the synthetic scene with a translucent
//     transfer function, both models, both samplings, every composited
//     occlusion-only grey lies in [0, alpha] and the shaded composite with
//     occlusion is nowhere brighter than the same composite without it.
// Every comparison fails on NaN (vtkVarianceOcclusionTest::Worse and
// explicit std::isfinite checks).

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestReferenceUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTestErrorObserver.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

using namespace vtkVarianceOcclusionReferenceTest;
using vtkVarianceOcclusionTest::Worse;

namespace
{
// Slab over floor: voxel z = k; floor k <= 3 (200), gap 4..7 (100), slab
// 8..11 (0), gap above (100). Boundaries halfway between voxels.
const double FloorTop = 3.5, SlabBottom = 7.5, SlabTop = 11.5;
const double SlabOpacity = 0.3;
const double Step = 0.25;  // SampleDistance, world units (spacing 1)
const double Reach = 12.0; // MaximumDistance

/// An unshaded white property of the given opacity points (value, opacity),
/// opacity per unit distance 1.
vtkSmartPointer<vtkVolumeProperty> WhiteProperty(
  const std::vector<std::pair<double, double>>& points)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& point : points)
  {
    opacity->AddPoint(point.first, point.second);
  }
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(200.0, 1.0, 1.0, 1.0);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(1.0);
  property->ShadeOff();
  return property;
}

vtkSmartPointer<vtkVolumeProperty> SlabProperty()
{
  return WhiteProperty({ { 0.0, SlabOpacity }, { 50.0, SlabOpacity }, { 50.001, 0.0 },
    { 148.9, 0.0 }, { 149.0, 1.0 }, { 200.0, 1.0 } });
}

vtkSmartPointer<vtkImageData> SlabVolume(bool withFloor)
{
  return MakeVolume(48, 48, 24,
    [withFloor](const dvec3& x)
    {
      const int k = static_cast<int>(x.z);
      if (k <= 3)
      {
        return withFloor ? 200.0 : 100.0;
      }
      return k >= 8 && k <= 11 ? 0.0 : 100.0;
    });
}

/// The cosine-weighted hemisphere integral of the accumulated opacity of a
/// slab of thickness d a gap g above the origin (unit distance 1), by the
/// midpoint rule in c: by default the slab seen from the floor.
double SlabOracle(double g = SlabBottom - FloorTop, double d = SlabTop - SlabBottom)
{
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double c = (i + 0.5) / n;
    const double enter = g / c, leave = std::min(Reach, (g + d) / c);
    const double length = std::max(0.0, leave - enter);
    sum += 2.0 * c * (1.0 - std::pow(1.0 - SlabOpacity, length)) / n;
  }
  return sum;
}

vtkSmartPointer<vtkVarianceOcclusionReferenceRenderer> NewComposite(
  vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera, int size)
{
  auto renderer = vtkSmartPointer<vtkVarianceOcclusionReferenceRenderer>::New();
  renderer->SetInputData(volume);
  renderer->SetBlendModeToComposite();
  renderer->SetVolumeProperty(property);
  renderer->SetCamera(camera);
  renderer->SetImageSize(size, size);
  return renderer;
}

/// (i a) to (i d) check each sample's own truth, at the sample: a layer's
/// truth is traced from out of it instead.
vtkSmartPointer<vtkVarianceOcclusionReferenceRenderer> NewSlabComposite(
  vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera, int size)
{
  auto renderer = NewComposite(volume, property, camera, size);
  renderer->GetOcclusionParameters()->CompositeLayerEntryOcclusionOff();
  return renderer;
}

bool TestSlab()
{
  bool ok = true;
  auto property = SlabProperty();
  // (i a) The floor under the slab, seen from under it: 16 x 16 pixels over
  // the middle ([19.5, 27.5]^2; the rays reach 12 sideways at most, the
  // slab spans [0, 47]: no ray leaves it sideways).
  auto volume = SlabVolume(true);
  auto camera = TopCamera(23.5, 23.5, 40.0, 4.0);
  camera->SetClippingRange(40.0 - 5.75, 45.0); // near plane at z = 5.75, in the gap
  const int size = 16, rays = 256;
  auto renderer = NewSlabComposite(volume, property, camera, size);
  renderer->SetSampleDistance(Step);
  renderer->SetMaximumDistance(Reach);
  renderer->SetNumberOfRays(rays);
  renderer->ComputeShadowVisibilityOff();
  renderer->Update();
  vtkImageData* image = renderer->GetOutput();
  double mean = 0.0, worstAlpha = 0.0;
  for (vtkIdType p = 0; p < size * size; ++p)
  {
    const double grey = Value(image, "CompositeRayTracedOcclusionOnly", p);
    const double alpha = Value(image, "CompositeAlpha", p);
    const double map = Value(image, "CompositeMapOcclusionOnly", p);
    if (!std::isfinite(grey) || !std::isfinite(alpha) || !std::isfinite(map) || map < 0.0 ||
      map > 1.0)
    {
      std::printf("slab: pixel %lld not finite or out of [0, 1]: grey %g alpha %g map %g\n",
        static_cast<long long>(p), grey, alpha, map);
      ok = false;
    }
    // One sample of opacity 1: alpha is 1 exactly (up to float storage).
    worstAlpha = Worse(worstAlpha, std::abs(alpha - 1.0));
    mean += (1.0 - grey) / (size * size);
  }
  const double oracle = SlabOracle();
  // Tolerance, from theory: the mean of 256 pixels x 256 rays of values in
  // [0, 1] has a standard error of at most 0.5 / 256 = 0.00195 (the
  // stratification only lowers it): 5 sigma = 0.0098. The midpoint
  // sampling of each ray (segments of 0.25) counts the slab's samples to
  // within one, a Jensen gap of at most (1 - sqrt(q))^2 / 2 = 0.001 with q
  // = 0.7^0.25. Rays with c < 0.08 have their first sample still in the
  // floor (s >= 149 up to 0.01 above it) and count fully occluded: a
  // cosine-weighted share of c^2 = 0.0064. Sum 0.0172.
  const double tolerance = 0.0098 + 0.001 + 0.0064;
  const double error = std::abs(mean - oracle);
  std::printf("slab: ray-traced occlusion on the floor %.5f, hemisphere integral %.5f, |error| "
              "%.5f (tolerance %.4f); worst |alpha - 1| %.2e\n",
    mean, oracle, error, tolerance, worstAlpha);
  if (!(error <= tolerance) || !(worstAlpha <= 1e-6))
  {
    ok = false;
  }

  // (i b) The slab alone, a vertical ray from above: alpha = 1 - (1 - a)^d.
  auto noFloor = SlabVolume(false);
  auto above = TopCamera(23.5, 23.5, 40.0, 4.0);
  auto alphaRenderer = NewSlabComposite(noFloor, property, above, 4);
  alphaRenderer->SetSampleDistance(Step);
  alphaRenderer->ComputeRayTracedOcclusionOff();
  alphaRenderer->ComputeShadowVisibilityOff();
  alphaRenderer->Update();
  const double d = SlabTop - SlabBottom;
  const double expected = 1.0 - std::pow(1.0 - SlabOpacity, d);
  // Tolerance: the samples in the slab are d / Step, one more or less
  // where a sample lands on a boundary; one sample changes alpha by at most
  // (1 - a)^(d - Step) (1 - (1 - a)^Step) = 0.0224.
  const double alphaTolerance =
    std::pow(1.0 - SlabOpacity, d - Step) * (1.0 - std::pow(1.0 - SlabOpacity, Step));
  double worst = 0.0;
  for (vtkIdType p = 0; p < 16; ++p)
  {
    worst =
      Worse(worst, std::abs(Value(alphaRenderer->GetOutput(), "CompositeAlpha", p) - expected));
  }
  std::printf("slab: composited alpha of a vertical ray, worst |alpha - %.4f| %.5f (tolerance "
              "%.4f)\n",
    expected, worst, alphaTolerance);
  return ok && worst <= alphaTolerance;
}

/// The transmittance through the slab toward a light straight up, averaged
/// over a cone of angular diameter lightSize (uniform in its solid angle,
/// the cosine c from cos(atan(lightSize / 2)) to 1): the mean of
/// (1 - a)^(d / c), by the midpoint rule in c.
double SoftSlabOracle(double lightSize)
{
  const double d = SlabTop - SlabBottom;
  const double low = std::cos(std::atan(0.5 * lightSize));
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double c = low + (1.0 - low) * (i + 0.5) / n;
    sum += std::pow(1.0 - SlabOpacity, d / c) / n;
  }
  return sum;
}

/// (i c) The floor's shadow under the slab, the light straight up: its
/// shadow-only grey is the transmittance (opacity 1, strength 1), along
/// one ray for hard shadows, (1 - a)^d, and over the light's cone for soft
/// shadows (SoftSlabOracle). Tolerance, from theory: each shadow ray counts
/// the slab's samples to within one, which moves its transmittance by at
/// most (1 - a)^(d - Step) (1 - (1 - a)^Step) = 0.0224; the light's rays
/// (256, stratified) average values within 0.05 of each other. The light
/// size 2 (a cone of 90 degrees) puts the soft truth 0.05 under the hard
/// one, more than the tolerance: the cone is sampled, not its axis.
bool TestSlabShadow()
{
  auto property = SlabProperty();
  auto volume = SlabVolume(true);
  auto camera = TopCamera(23.5, 23.5, 40.0, 4.0);
  camera->SetClippingRange(40.0 - 5.75, 45.0);
  const int size = 8;
  const double d = SlabTop - SlabBottom;
  const double tolerance =
    std::pow(1.0 - SlabOpacity, d - Step) * (1.0 - std::pow(1.0 - SlabOpacity, Step));
  bool ok = true;
  for (const int mode :
    { vtkVarianceOcclusionParameters::ShadowHard, vtkVarianceOcclusionParameters::ShadowSoft })
  {
    const double lightSize = 2.0;
    auto renderer = NewSlabComposite(volume, property, camera, size);
    renderer->SetSampleDistance(Step);
    renderer->SetNumberOfRays(256);
    renderer->ComputeRayTracedOcclusionOff();
    renderer->ComputeShadowVisibilityOn();
    renderer->SetLightDirection(0.0, 0.0, 1.0);
    renderer->GetOcclusionParameters()->SetShadowMode(mode);
    renderer->GetOcclusionParameters()->SetShadowLightSize(lightSize);
    renderer->Update();
    const bool soft = mode == vtkVarianceOcclusionParameters::ShadowSoft;
    const double expected = soft ? SoftSlabOracle(lightSize) : std::pow(1.0 - SlabOpacity, d);
    double worst = 0.0;
    for (vtkIdType p = 0; p < size * size; ++p)
    {
      worst =
        Worse(worst, std::abs(Value(renderer->GetOutput(), "CompositeShadowOnly", p) - expected));
    }
    std::printf("slab: %s shadow on the floor, worst |grey - %.4f| %.5f (tolerance %.4f)\n",
      soft ? "soft" : "hard", expected, worst, tolerance);
    ok = ok && worst <= tolerance;
  }
  const double gap = std::pow(1.0 - SlabOpacity, d) - SoftSlabOracle(2.0);
  std::printf("slab: hard minus soft truth %.4f\n", gap);
  return ok && gap > tolerance;
}

/// (i d) The visible surface's truth, on the slab without its floor, seen
/// from the top: the composited alpha reaches 0.5 inside the slab, so the
/// rays start above its top, in empty space. Its ambient visibility is 1,
/// and so is its light's from straight up; from straight down the light
/// crosses the whole slab, (1 - a)^d, within the tolerance of (i c). The
/// slab's own samples lie inside it: their composited visibility is under
/// 0.9, which is why the surface is traced apart.
bool TestSurfaceVisibility()
{
  auto property = SlabProperty();
  auto volume = SlabVolume(false);
  auto camera = TopCamera(23.5, 23.5, 40.0, 4.0);
  const int size = 8;
  const double d = SlabTop - SlabBottom;
  const double tolerance =
    std::pow(1.0 - SlabOpacity, d - Step) * (1.0 - std::pow(1.0 - SlabOpacity, Step));
  bool ok = true;
  for (const double up : { 1.0, -1.0 })
  {
    auto renderer = NewSlabComposite(volume, property, camera, size);
    renderer->SetSampleDistance(Step);
    renderer->SetMaximumDistance(Reach);
    renderer->SetNumberOfRays(64);
    renderer->SetComputeRayTracedOcclusion(up > 0.0);
    renderer->ComputeShadowVisibilityOff();
    renderer->SetLightDirection(0.0, 0.0, up);
    renderer->Update();
    vtkImageData* image = renderer->GetOutput();
    const double expected = up > 0.0 ? 1.0 : std::pow(1.0 - SlabOpacity, d);
    double ambient = 0.0, light = 0.0, composited = 0.0;
    for (vtkIdType p = 0; p < size * size; ++p)
    {
      ambient = Worse(ambient, std::abs(Value(image, "CompositeSurfaceVisibility", p) - 1.0));
      light =
        Worse(light, std::abs(Value(image, "CompositeSurfaceShadowVisibility", p) - expected));
      if (up > 0.0)
      {
        composited = Worse(composited,
          Value(image, "CompositeRayTracedOcclusionOnly", p) / Value(image, "CompositeAlpha", p));
      }
    }
    std::printf("slab: visible surface, worst |ambient - 1| %.5f, light from %s worst "
                "|visibility - %.4f| %.5f (tolerance %.4f)\n",
      ambient, up > 0.0 ? "above" : "below", expected, light, tolerance);
    ok = ok && ambient <= 1e-6 && light <= (up > 0.0 ? 1e-6 : tolerance);
    if (up > 0.0)
    {
      std::printf(
        "slab: composited ray-traced visibility of its samples at most %.4f\n", composited);
      ok = ok && composited < 0.9;
    }
  }
  return ok;
}

/// (i e) Layer entry (CompositeLayerEntryOcclusion), on dense material
/// (200, opacity a from 120 up) in empty space (0), seen from the top.
/// One layer, z in [7.6, 15.4] where the trilinear field crosses 120: every
/// composited sample lies in it and takes its first sample's truth, traced
/// from out of the layer: its ambient rays all leave upward into empty
/// space, so the ray-traced occlusion-only grey equals the alpha (to float
/// storage, 1e-6). Under a light from below the shadow ray crosses the
/// whole layer, d = 7.8: the grey is alpha (1 - a (1 - (1 - a)^d)), the
/// first sample's opacity weighting its shadow; within a (1 - a)^(d - Step)
/// (1 - (1 - a)^Step) of it (one shadow sample more or less). Per sample
/// instead, the samples below the top see the layer above them: the grey
/// falls under 0.9 alpha, and the shadow's grey rises above the layer's.
/// Two layers, z in [7.6, 11.4] and [15.6, 19.4], empty space between: the
/// gap ends the first, and the second's entry (z 11.25, the first sample
/// under 11.4) is traced from out of it, one voxel above 11.5, under the
/// first layer a gap g = 3.1 away (3.0 to 3.2 for a sample more or less):
/// alpha - grey is its composited weight, (1 - a)^3.75 (1 - (1 - a)^3.75)
/// for 15 samples of 0.25 in each layer (14 to 16), times the hemisphere
/// integral of the first layer seen from there (SlabOracle(g, 3.8)), to
/// within 0.04 (5 sigma of 64 pixels of 64 rays, and the midpoint
/// sampling's 0.001). A layer that went on through the gap would give 0.
bool TestLayerEntry()
{
  auto property =
    WhiteProperty({ { 0.0, 0.0 }, { 119.9, 0.0 }, { 120.0, SlabOpacity }, { 200.0, SlabOpacity } });
  auto camera = TopCamera(23.5, 23.5, 40.0, 4.0);
  const int size = 8;
  bool ok = true;
  const auto render = [&](vtkImageData* volume, bool layerEntry, bool shadows)
  {
    auto renderer = NewComposite(volume, property, camera, size);
    renderer->GetOcclusionParameters()->SetCompositeLayerEntryOcclusion(layerEntry);
    renderer->GetOcclusionParameters()->SetShadowModeToHard();
    renderer->SetSampleDistance(Step);
    renderer->SetMaximumDistance(Reach);
    renderer->SetNumberOfRays(64);
    renderer->SetComputeShadowVisibility(shadows);
    renderer->SetLightDirection(0.0, 0.0, -1.0);
    renderer->Update();
    return renderer;
  };

  auto one = MakeVolume(48, 48, 24,
    [](const dvec3& x)
    {
      const int k = static_cast<int>(x.z);
      return k >= 8 && k <= 15 ? 200.0 : 0.0;
    });
  const double d = 15.4 - 7.6;
  const double tau = std::pow(1.0 - SlabOpacity, d);
  const double expectedShadow = 1.0 - SlabOpacity * (1.0 - tau);
  const double tolerance =
    SlabOpacity * std::pow(1.0 - SlabOpacity, d - Step) * (1.0 - std::pow(1.0 - SlabOpacity, Step));
  for (const bool layerEntry : { true, false })
  {
    auto renderer = render(one, layerEntry, true);
    vtkImageData* image = renderer->GetOutput();
    double ambient = 0.0, shadow = 0.0, ratio = 0.0, shadowRatio = 1.0;
    for (vtkIdType p = 0; p < size * size; ++p)
    {
      const double alpha = Value(image, "CompositeAlpha", p);
      const double grey = Value(image, "CompositeRayTracedOcclusionOnly", p);
      const double shadowGrey = Value(image, "CompositeShadowOnly", p);
      if (!(alpha > 0.5))
      {
        std::printf("layer entry: pixel %lld has alpha %g, not the layer's\n",
          static_cast<long long>(p), alpha);
        ok = false;
        continue;
      }
      ambient = Worse(ambient, std::abs(grey - alpha));
      shadow = Worse(shadow, std::abs(shadowGrey - alpha * expectedShadow));
      ratio = Worse(ratio, grey / alpha);
      shadowRatio =
        std::isfinite(shadowGrey / alpha) ? std::min(shadowRatio, shadowGrey / alpha) : -1.0;
    }
    if (layerEntry)
    {
      std::printf("layer entry: worst |grey - alpha| %.2e (tolerance 1e-6), shadow from below "
                  "worst |grey - %.4f alpha| %.5f (tolerance %.4f)\n",
        ambient, expectedShadow, shadow, tolerance);
      ok = ok && ambient <= 1e-6 && shadow <= tolerance;
    }
    else
    {
      std::printf("per sample: composited ray-traced visibility at most %.4f (under 0.9), "
                  "least shadow grey %.4f alpha (over %.4f)\n",
        ratio, shadowRatio, expectedShadow);
      ok = ok && ratio < 0.9 && shadowRatio > expectedShadow;
    }
  }

  auto two = MakeVolume(48, 48, 24,
    [](const dvec3& x)
    {
      const int k = static_cast<int>(x.z);
      return (k >= 8 && k <= 11) || (k >= 16 && k <= 19) ? 200.0 : 0.0;
    });
  auto renderer = render(two, true, false);
  vtkImageData* image = renderer->GetOutput();
  double mean = 0.0;
  for (vtkIdType p = 0; p < size * size; ++p)
  {
    mean +=
      (Value(image, "CompositeAlpha", p) - Value(image, "CompositeRayTracedOcclusionOnly", p)) /
      (size * size);
  }
  const auto weight = [](double samples)
  {
    const double layer = std::pow(1.0 - SlabOpacity, samples * Step);
    return layer * (1.0 - layer);
  };
  // The weight (1 - a)^t (1 - (1 - a)^b) is largest for the fewest samples
  // in the first layer and the most in the second, and the reverse.
  const double low = std::pow(1.0 - SlabOpacity, 16 * Step) *
      (1.0 - std::pow(1.0 - SlabOpacity, 14 * Step)) * SlabOracle(3.2, 3.8) -
    0.04;
  const double high = std::pow(1.0 - SlabOpacity, 14 * Step) *
      (1.0 - std::pow(1.0 - SlabOpacity, 16 * Step)) * SlabOracle(3.0, 3.8) +
    0.04;
  std::printf("two layers: mean alpha - grey %.4f, the second's weight %.4f times its "
              "occlusion %.4f, in [%.4f, %.4f]\n",
    mean, weight(15.0), SlabOracle(3.1, 3.8), low, high);
  return ok && mean >= low && mean <= high && low > 0.0;
}

/// (i f) The opacity level is a fraction of the opacity function's largest
/// value: on a ramp from 0 to a peak at 100, level 0.5 finds 50 whatever
/// the peak (a translucent 0.2 as an opaque 1), to within the 4096-entry
/// table's step of 100 / 4095; level 1 and a function that is 0 throughout
/// find nothing (+inf).
bool TestOpacityThreshold()
{
  bool ok = true;
  for (const double peak : { 0.2, 1.0 })
  {
    vtkNew<vtkPiecewiseFunction> ramp;
    ramp->AddPoint(0.0, 0.0);
    ramp->AddPoint(100.0, peak);
    const double half = vtkVarianceOcclusionParameters::FindOpacityThreshold(ramp, 0.0, 100.0, 0.5);
    const double all = vtkVarianceOcclusionParameters::FindOpacityThreshold(ramp, 0.0, 100.0, 1.0);
    std::printf("opacity level: ramp to %.1f, level 0.5 at %.4f, level 1 at %g\n", peak, half, all);
    ok = ok && std::abs(half - 50.0) <= 100.0 / 4095.0 && std::isinf(all);
  }
  vtkNew<vtkPiecewiseFunction> empty;
  empty->AddPoint(0.0, 0.0);
  empty->AddPoint(100.0, 0.0);
  const double none = vtkVarianceOcclusionParameters::FindOpacityThreshold(empty, 0.0, 100.0, 0.0);
  std::printf("opacity level: a function of 0 throughout, level 0 at %g\n", none);
  return ok && std::isinf(none);
}

bool TestBimodal()
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(40);
  scene->SmoothEdgesOff();
  scene->SetInsideValue(1);
  scene->SetOutsideValue(0);
  scene->Update();
  vtkImageData* volume = scene->GetOutput();
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> opacity;
  // A step at the upper value: FindOpacityThreshold's table (4096 entries
  // over [0, 1]) puts the threshold at 1 - 2.4e-10, 1 in float.
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(4094.0 / 4095.0, 0.0);
  opacity->AddPoint(1.0, 1.0);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->ShadeOff();
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(1.2, -4.0, 2.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(1.0, 10.0);

  bool ok = true;
  for (int sampling : { vtkVarianceOcclusionParameters::SamplingNormal,
         vtkVarianceOcclusionParameters::SamplingCones })
  {
    std::vector<float> images[2];
    std::vector<float> alpha;
    int levels = 0;
    for (int model : { vtkVarianceOcclusionParameters::CompositeScalarMoments,
           vtkVarianceOcclusionParameters::CompositeOpacityMap })
    {
      auto renderer = NewComposite(volume, property, camera, 48);
      renderer->GetOcclusionParameters()->SetOcclusionSampling(sampling);
      renderer->GetOcclusionParameters()->SetOcclusionEstimatorToChebyshev();
      renderer->GetOcclusionParameters()->SetCompositeOcclusionModel(model);
      renderer->GetOcclusionParameters()->SetCompositeOpacityLevel(0.999999);
      renderer->ComputeRayTracedOcclusionOff();
      renderer->ComputeShadowVisibilityOff();
      renderer->Update();
      levels = renderer->GetLastNumberOfOcclusionLevels();
      vtkImageData* image = renderer->GetOutput();
      for (vtkIdType p = 0; p < 48 * 48; ++p)
      {
        images[model].push_back(static_cast<float>(Value(image, "CompositeMapOcclusionOnly", p)));
        if (model == 0)
        {
          alpha.push_back(static_cast<float>(Value(image, "CompositeAlpha", p)));
        }
      }
    }
    // Tolerance: the existing bimodal test's bound on Chebyshev's error per
    // level estimate, 1e-4 (float evaluation). Along the normal the levels
    // combine by their maximum: the same bound. Along cones each level's
    // share beyond the tangent plane divides by 1 - plane >= 1/2 (every
    // axis leans into the hemisphere, so the plane holds less than half),
    // and the front-to-back sum over the levels adds the errors: 2 L 1e-4
    // per cone, and the cones' weights sum to 1. Compositing weighs by
    // alpha <= 1; float storage adds 1e-6.
    const double tolerance =
      (sampling == vtkVarianceOcclusionParameters::SamplingCones ? 2.0 * levels : 1.0) * 1e-4 +
      1e-6;
    double worst = 0.0;
    int covered = 0;
    for (size_t p = 0; p < alpha.size(); ++p)
    {
      worst = Worse(worst, std::abs(static_cast<double>(images[0][p]) - images[1][p]));
      covered += alpha[p] > 0.5f ? 1 : 0;
    }
    std::printf("bimodal, %s: worst |scalar model - opacity model| %.2e over %d covered pixels "
                "(tolerance %.1e)\n",
      vtkVarianceOcclusionParameters::SamplingModeToString(sampling), worst, covered, tolerance);
    ok = ok && worst <= tolerance && covered > 100;
  }
  return ok;
}

bool TestDarkens()
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(48);
  scene->Update();
  vtkImageData* volume = scene->GetOutput();
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(60.0, 0.0);
  opacity->AddPoint(100.0, 0.1);
  opacity->AddPoint(150.0, 0.1);
  opacity->AddPoint(180.0, 0.9);
  opacity->AddPoint(255.0, 0.9);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(100.0, 0.9, 0.5, 0.4);
  color->AddRGBPoint(200.0, 1.0, 1.0, 0.9);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.6);
  property->SetSpecular(0.3);
  property->SetScalarOpacityUnitDistance(0.05);
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(1.5, -4.0, 2.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(1.0, 10.0);

  bool ok = true;
  const double eps = 1e-6; // float storage of sums of at most 1
  for (int model : { vtkVarianceOcclusionParameters::CompositeScalarMoments,
         vtkVarianceOcclusionParameters::CompositeOpacityMap })
  {
    for (int sampling : { static_cast<int>(vtkVarianceOcclusionParameters::SamplingNormal),
           static_cast<int>(vtkVarianceOcclusionParameters::SamplingCones), -1 })
    {
      // -1: cones, each sample its own effects.
      auto renderer = NewComposite(volume, property, camera, 32);
      renderer->GetOcclusionParameters()->SetOcclusionSampling(
        sampling < 0 ? vtkVarianceOcclusionParameters::SamplingCones : sampling);
      renderer->GetOcclusionParameters()->SetCompositeLayerEntryOcclusion(sampling >= 0);
      renderer->GetOcclusionParameters()->SetCompositeOcclusionModel(model);
      renderer->SetNumberOfRays(8);
      renderer->SetLightDirection(0.3, -0.2, 1.0);
      renderer->Update();
      vtkImageData* image = renderer->GetOutput();
      double worstGrey = 0.0, worstColor = 0.0;
      int darkened = 0, bad = 0;
      for (vtkIdType p = 0; p < 32 * 32; ++p)
      {
        const double alpha = Value(image, "CompositeAlpha", p);
        bad += std::isfinite(alpha) && alpha >= 0.0 && alpha <= 1.0 + eps ? 0 : 1;
        for (const char* name :
          { "CompositeMapOcclusionOnly", "CompositeRayTracedOcclusionOnly", "CompositeShadowOnly" })
        {
          const double grey = Value(image, name, p);
          bad += std::isfinite(grey) && grey >= 0.0 ? 0 : 1;
          worstGrey = Worse(worstGrey, grey - alpha);
        }
        darkened += Value(image, "CompositeMapOcclusionOnly", p) < alpha - 0.01 ? 1 : 0;
        for (int c = 0; c < 3; ++c)
        {
          const double shaded = Value(image, "CompositeColor", p, c);
          const double plain = Value(image, "CompositeColorUnoccluded", p, c);
          bad += std::isfinite(shaded) && std::isfinite(plain) && shaded >= 0.0 ? 0 : 1;
          worstColor = Worse(worstColor, shaded - plain);
        }
      }
      std::printf("darkens, %s, %s: worst grey - alpha %.2e, worst occluded - unoccluded %.2e "
                  "(tolerance %.0e), %d pixels darkened, %d invalid values\n",
        vtkVarianceOcclusionParameters::CompositeOcclusionModelToString(model),
        sampling < 0 ? "Cones per sample"
                     : vtkVarianceOcclusionParameters::SamplingModeToString(sampling),
        worstGrey, worstColor, eps, darkened, bad);
      ok = ok && worstGrey <= eps && worstColor <= eps && bad == 0 && darkened > 10;
    }
  }
  return ok;
}

/// Runs the renderer expecting an error whose message contains text.
bool ExpectError(vtkVarianceOcclusionReferenceRenderer* renderer, const char* text)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkTest::ErrorObserver> executiveErrors;
  const unsigned long a = renderer->AddObserver(vtkCommand::ErrorEvent, errors);
  const unsigned long b =
    renderer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  renderer->Modified();
  renderer->Update();
  renderer->RemoveObserver(a);
  renderer->GetExecutive()->RemoveObserver(b);
  const std::string message = errors->GetErrorMessage() + executiveErrors->GetErrorMessage();
  const bool pass = message.find(text) != std::string::npos;
  std::printf("bad input: expected an error with \"%s\": %s\n", text, pass ? "got it" : "missing");
  return pass;
}

bool TestBadInput()
{
  auto volume = SlabVolume(true);
  auto camera = TopCamera(23.5, 23.5, 40.0, 4.0);
  auto renderer = vtkSmartPointer<vtkVarianceOcclusionReferenceRenderer>::New();
  renderer->SetInputData(volume);
  renderer->SetCamera(camera);
  renderer->SetImageSize(4, 4);
  renderer->SetBlendModeToComposite();
  bool ok = ExpectError(renderer, "needs a volume property");
  // An opacity map that is not one: the scalars' own map.
  auto property = SlabProperty();
  renderer->SetVolumeProperty(property);
  renderer->GetOcclusionParameters()->SetCompositeOcclusionModelToOpacityMap();
  vtkNew<vtkVarianceOcclusionMap> scalarMap;
  scalarMap->SetInputData(volume);
  scalarMap->Update();
  renderer->SetOpacityMap(scalarMap);
  ok = ExpectError(renderer, "normalised over [0, 1]") && ok;
  return ok;
}
} // namespace

int TestVarianceOcclusionReferenceComposite(int, char*[])
{
  bool ok = TestSlab();
  ok = TestSlabShadow() && ok;
  ok = TestSurfaceVisibility() && ok;
  ok = TestLayerEntry() && ok;
  ok = TestOpacityThreshold() && ok;
  ok = TestBimodal() && ok;
  ok = TestDarkens() && ok;
  ok = TestBadInput() && ok;
  return ok ? 0 : 1;
}
