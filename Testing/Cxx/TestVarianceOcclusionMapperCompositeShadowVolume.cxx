// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The composite blend mode's light volumes (vtkVarianceOcclusionLightVolume)
// against an analytic half-space, against the per-sample march, and their
// rebuild rules.
//
// The oracle. A volume of 0 and 255 filled below the plane z = planeZ, the
// four-moment midpoint estimator (exact for two materials), and a light
// straight up (+z) or straight down. A level holds the filled fraction
// Phi(-d / sigma) at its voxel centres (within 0.0062, see
// vtkVarianceOcclusionTestHalfSpace.h), interpolated linearly between them
// by GL. The soft shadow of a lattice voxel is then the strongest fraction
// that the march of section 4.3 meets along z, from one data voxel out
// along the neighbourhood's normal (away from the gradient of level 0's
// fraction; from the voxel where level 0 is flat, either where the
// fractions' own error spans the floor): from twice level 0's sigma
// on, in steps of ShadowStepLength or, once wider, of the penumbra's
// footprint LightSize d, at the level whose footprint grows as the light's
// penumbra (log2 of LightSize d / sigma0, two levels blended),
// until it leaves the texture or reaches 0.999. Written here on the
// analytic map values, not on the shipped estimator or pyramid code.
// Voxels whose neighbourhood holds only empty space, which no drawn sample
// reads, get no march and must hold 0; on a coarse lattice a sample's read
// moves out by sigma_l - sigma_0 (vo_lightVolumePosition), and the voxels
// it takes there must be marched (they are checked against the march),
// those a lattice spacing beyond must not.
// Tolerance 0.01: the map's step-response bound (the volume is stored as
// half floats, 5e-4 at 1). A march from 1.5 times the start fails it
// (checked). The light size and the march's steps do not show here (light
// up, the first step is the strongest; light down, every march saturates):
// TestVarianceOcclusionMapperShadows checks them. Blending the levels'
// fractions, as here, is blending their moments for two materials and the
// midpoint estimator (vo_pyramidOcclusion blends the moments).
//
// Both light-volume lattices are checked (CompositeLightVolumeLevel 0 and
// 1, the default), and a dim light's (under half the bright light's
// luminance) on level 2's (CompositeDimLightVolumeLevel), beside a bright
// one.
//
// The picture. The shadow-only output (OutputShadowOnly) of the synthetic
// scene with light volumes against the per-sample march, under a key light
// and under vtkLightKit (four of whose five lights are dim, on level 2's
// lattice): the volume holds the same march at level 1's voxels (four
// data voxels apart) from the voxel itself, where a sample starts one
// voxel out along its normal, and a sample interpolates it. Mean
// |difference| at most 0.02 and at most 5% of the pixels off by more than
// 0.1, as for the precomputed occlusion
// (TestVarianceOcclusionMapperCompositeReference). Shadow only, every
// light's visibility counts alike, the dim ones' too. A correct picture
// shows the scene's shells grey on black, darker where they lie in each
// other's shadow.
//
// The lattice pass: drawn three slices at a time through its atlas, the
// level 0 volume is the same, voxel for voxel, as drawn in one piece.
//
// The rules: a light fixed in the scene survives camera moves; a camera
// light rebuilds on each; the colors never rebuild; a moved threshold and
// a shadow parameter do. NaN fails.

#include "vtkVarianceOcclusionLatticePass.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestCompositeHalfSpace.h"
#include "vtkVarianceOcclusionTestHalfSpace.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using vtkVarianceOcclusionTest::HalfSpace::InterpolatedFraction;

/// The analytic soft shadow at height z toward +z (way 1) or -z (way -1).
void AnalyticShadow(vtkVarianceOcclusionMap* map, double z, double way, double planeZ, double start,
  double step, double lightSize, double textureLow, double textureHigh, double& shadow)
{
  const double sigma0 = map->GetLevelSigma(0);
  const int levels = map->GetNumberOfBuiltLevels();
  const double widest = map->GetLevelSigma(levels - 1);
  const auto inside = [&](double height) { return height >= textureLow && height <= textureHigh; };
  shadow = 0.0;
  double d = start;
  while (true)
  {
    double dk = d;
    for (int k = 0; k < 4; ++k, dk += std::max(step, std::min(lightSize * dk, widest)))
    {
      const double q = z + way * dk;
      if (!inside(q))
      {
        continue;
      }
      double level = std::log2(std::max(lightSize * dk / sigma0, 1.0));
      level = std::min(std::max(level, 0.0), levels - 1.0);
      const int lower = std::min(static_cast<int>(std::floor(level)), levels - 1);
      const double blend = level - lower;
      double fraction = 0.0;
      for (int i = lower; i <= std::min(lower + 1, levels - 1); ++i)
      {
        fraction += (i == lower ? 1.0 - blend : blend) * InterpolatedFraction(map, i, q, planeZ);
      }
      shadow = std::max(shadow, fraction);
    }
    if (shadow >= 0.999 || !inside(z + way * d))
    {
      break;
    }
    d = dk;
  }
}
}

int TestVarianceOcclusionMapperCompositeShadowVolume(int, char*[])
{
  bool ok = true;
  const auto check = [&](bool condition, const char* what)
  {
    std::printf("%s: %s\n", what, condition ? "ok" : "FAILED");
    ok = ok && condition;
  };

  // The analytic half-space.
  vtkVarianceOcclusionTest::CompositeHalfSpace halfSpace(48, 21); // layer 20 on the lattice
  vtkImageData* image = halfSpace.Image;
  vtkPiecewiseFunction* opacity = halfSpace.Opacity;
  vtkColorTransferFunction* color = halfSpace.Color;
  vtkVolumeProperty* property = halfSpace.Property;
  const double h = halfSpace.Spacing;
  const double planeZ = halfSpace.PlaneZ;

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBlendModeToComposite();
  mapper->SetMapBuildModeToCPU();
  vtkVarianceOcclusionParameters* parameters = mapper->GetOcclusionParameters();
  parameters->AmbientOcclusionOff();
  parameters->SetShadowModeToSoft();
  parameters->SetOcclusionEstimator(vtkVarianceOcclusionParameters::EstimatorFourMomentMidpoint);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOff();
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPosition(0.0, 0.0, 10.0);
  renderer->AddLight(light);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 64);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(30.0);
  window->Render();
  check(mapper->GetCompositeShadowsPrecomputed(), "the first frame reads the light volume");

  vtkVarianceOcclusionMap* map = mapper->GetOcclusionMap();
  const double sigma0 = map->GetLevelSigma(0);
  const double start = 2.0 * sigma0;
  const double step = sigma0; // soft shadows' automatic step
  const double textureLow = -1.0 - 0.5 * h, textureHigh = 1.0 + 0.5 * h;
  // |value - the analytic march| of the lattice voxel at height z toward
  // the light along way, marched from one data voxel out along the
  // neighbourhood's normal (from the voxel where it has none), against the
  // nearest of the normal's readings.
  const auto marchError = [&](double z, double way, double from, double value)
  {
    return vtkVarianceOcclusionTest::HalfSpace::NearestWayError(map, z, planeZ, value,
      [&](double normal)
      {
        double expected = 0.0;
        AnalyticShadow(map, z + normal * h, way, planeZ, from, step,
          parameters->GetShadowLightSize(), textureLow, textureHigh, expected);
        return expected;
      });
  };
  // Both lattices (CompositeLightVolumeLevel): level 0's, and level 1's,
  // with half as many voxels along z.
  double levelSpacing[2] = { 0.0, 0.0 };
  // A sample reads level l's light volume moved out by sigma_l - sigma_0
  // (vo_lightVolumePosition), in whole level 0 spacings for the mask.
  const auto reach = [&](int level)
  {
    const double h0 = levelSpacing[0];
    return level == 0 || !(h0 > 0.0)
      ? 0.0
      : h0 * std::ceil((map->GetLevelSigma(level) - sigma0) / h0 - 1e-9);
  };
  for (const int level : { 0, 1 })
  {
    mapper->SetCompositeLightVolumeLevel(level);
    for (const double way : { 1.0, -1.0 })
    {
      light->SetPosition(0.0, 0.0, 10.0 * way);
      window->Render();
      vtkImageData* shadows = mapper->GetCompositeShadowVolume(0);
      vtkDataArray* shadow = shadows ? shadows->GetPointData()->GetArray("Shadow") : nullptr;
      const vtkVarianceOcclusionTest::LatticeColumn column(shadows);
      if (shadows)
      {
        levelSpacing[level] = column.Spacing[2];
      }
      double worst = 0.0, worstLater = 0.0, skipped = 0.0;
      int checked = 0, empty = 0;
      for (int k = 0; shadow && k < column.Size(); ++k)
      {
        const double z = column.Z(k);
        const double value = shadow->GetComponent(column.Voxel(k), 0);
        // What a read takes is marched (checked against the march below);
        // what none takes, a coarse lattice's rounding of the mask aside
        // (one of its spacings), gets no march.
        if (!column.Read(k, halfSpace, reach(level)))
        {
          if (!column.Read(k, halfSpace, reach(level) + (level > 0 ? column.Spacing[2] : 0.0)))
          {
            skipped = vtkVarianceOcclusionTest::Worse(skipped, std::abs(value));
            ++empty;
          }
          continue;
        }
        const double error = marchError(z, way, start, value);
        worst = vtkVarianceOcclusionTest::Worse(worst, error);
        worstLater =
          vtkVarianceOcclusionTest::Worse(worstLater, marchError(z, way, 1.5 * start, value));
        ++checked;
        std::printf("  light %s, z %+.3f: volume %.4f, |volume - analytic| %.4f\n",
          way > 0 ? "up" : "down", z, value, error);
      }
      std::printf("level %d, light %s: worst |volume - analytic| %.4f over %d voxels; 1.5 times "
                  "the start %.4f\n",
        level, way > 0 ? "up" : "down", worst, checked, worstLater);
      check(checked >= (level == 0 ? 10 : 5) && worst <= 0.01,
        "the light volume equals the analytic half-space");
      std::printf("worst value of the %d voxels no drawn sample reads: %g\n", empty, skipped);
      check(empty >= 2 && skipped == 0.0, "what no drawn sample reads gets no march");
      check(worstLater > 0.01, "a march from 1.5 times the start fails the same bound");
    }
  }
  check(std::abs(levelSpacing[1] - 2.0 * levelSpacing[0]) <= 1e-9 * levelSpacing[1],
    "level 1's lattice is twice as coarse");

  // The lattice pass draws its slices through an atlas, as many as fit in
  // one draw (here all of them). Drawn three slices at a time, in several
  // draws, the light volume just checked against the half-space must come
  // back voxel for voxel the same.
  {
    mapper->SetCompositeLightVolumeLevel(0);
    light->SetPosition(0.0, 0.0, 10.0);
    window->Render();
    // The volume's values, and its dimensions in dims.
    int dims[3] = { 0, 0, 0 };
    const auto values = [&]()
    {
      std::vector<double> out;
      vtkImageData* shadows = mapper->GetCompositeShadowVolume(0);
      vtkDataArray* shadow = shadows ? shadows->GetPointData()->GetArray("Shadow") : nullptr;
      for (vtkIdType v = 0; shadow && v < shadow->GetNumberOfTuples(); ++v)
      {
        out.push_back(shadow->GetComponent(v, 0));
      }
      if (shadows)
      {
        shadows->GetDimensions(dims);
      }
      return out;
    };
    const std::vector<double> whole = values();
    const int previous = vtkVarianceOcclusionLatticePass::GetMaximumVoxelsPerDraw();
    vtkVarianceOcclusionLatticePass::SetMaximumVoxelsPerDraw(3 * dims[0] * dims[1]);
    light->SetPosition(0.0, 0.0, -10.0);
    window->Render(); // a rebuild with the light moved, and another with it back
    light->SetPosition(0.0, 0.0, 10.0);
    window->Render();
    const std::vector<double> pieces = values();
    vtkVarianceOcclusionLatticePass::SetMaximumVoxelsPerDraw(previous);
    mapper->SetCompositeLightVolumeLevel(1);
    double worst = whole.empty() || whole.size() != pieces.size() ? 1.0 : 0.0;
    for (size_t v = 0; v < whole.size() && v < pieces.size(); ++v)
    {
      worst = vtkVarianceOcclusionTest::Worse(worst, std::abs(whole[v] - pieces[v]));
    }
    std::printf("light volume of %d slices, three slices a draw: worst |difference| %g over %zu "
                "voxels\n",
      dims[2], worst, whole.size());
    check(dims[2] > 6 && worst == 0.0, "three slices a draw give the same light volume");
  }

  // A dim light (under half the bright one's luminance) straight up,
  // beside the bright one straight down: its volume is on level 2's lattice
  // (CompositeDimLightVolumeLevel) and follows the same analytic march;
  // with the dim level set to 1 it shares the bright light's lattice.
  light->SetPosition(0.0, 0.0, -10.0);
  vtkNew<vtkLight> dimLight;
  dimLight->SetLightTypeToSceneLight();
  dimLight->PositionalOff();
  dimLight->SetFocalPoint(0.0, 0.0, 0.0);
  dimLight->SetPosition(0.0, 0.0, 10.0);
  dimLight->SetIntensity(0.3);
  renderer->AddLight(dimLight);
  window->Render();
  {
    vtkImageData* bright = mapper->GetCompositeShadowVolume(0);
    const double brightSpacing = bright ? bright->GetSpacing()[2] : 0.0;
    vtkImageData* dim = mapper->GetCompositeShadowVolume(1);
    vtkDataArray* shadow = dim ? dim->GetPointData()->GetArray("Shadow") : nullptr;
    const vtkVarianceOcclusionTest::LatticeColumn column(dim);
    double worst = 0.0;
    int checked = 0;
    for (int k = 0; shadow && k < column.Size(); ++k)
    {
      if (!column.Read(k, halfSpace, reach(2)))
      {
        continue;
      }
      const double value = shadow->GetComponent(column.Voxel(k), 0);
      const double error = marchError(column.Z(k), 1.0, start, value);
      worst = vtkVarianceOcclusionTest::Worse(worst, error);
      ++checked;
      std::printf("  dim light up, z %+.3f: volume %.4f, |volume - analytic| %.4f\n", column.Z(k),
        value, error);
    }
    const double dimSpacing = dim ? column.Spacing[2] : 0.0;
    std::printf("dim light on level 2: spacing %.4f (bright light's %.4f), worst |volume - "
                "analytic| %.4f over %d voxels\n",
      dimSpacing, brightSpacing, worst, checked);
    check(std::abs(brightSpacing - levelSpacing[1]) <= 1e-9 * levelSpacing[1] &&
        std::abs(dimSpacing - 2.0 * levelSpacing[1]) <= 1e-9 * levelSpacing[1],
      "the dim light's volume is on level 2's lattice, the bright one's on level 1's");
    check(checked >= 2 && worst <= 0.01, "the dim light's volume equals the analytic half-space");
    mapper->SetCompositeDimLightVolumeLevel(1);
    window->Render();
    dim = mapper->GetCompositeShadowVolume(1);
    check(dim && std::abs(dim->GetSpacing()[2] - levelSpacing[1]) <= 1e-9 * levelSpacing[1],
      "CompositeDimLightVolumeLevel 1 puts it on level 1's lattice");
    mapper->SetCompositeDimLightVolumeLevel(2);
  }
  renderer->RemoveLight(dimLight);
  window->Render();

  // The rules.
  const int first = mapper->GetNumberOfCompositeShadowBuilds();
  renderer->GetActiveCamera()->Azimuth(20.0);
  window->Render();
  color->AddRGBPoint(128.0, 0.2, 0.5, 0.9);
  window->Render();
  check(mapper->GetNumberOfCompositeShadowBuilds() == first,
    "a scene light survives camera moves and color changes");
  light->SetPosition(3.0, 0.0, -10.0);
  window->Render();
  check(mapper->GetNumberOfCompositeShadowBuilds() == first + 1, "a moved light rebuilds");
  opacity->RemovePoint(100.0);
  opacity->AddPoint(130.0, 0.0);
  window->Render();
  check(mapper->GetNumberOfCompositeShadowBuilds() == first + 2, "a moved threshold rebuilds");
  parameters->SetShadowLightSize(0.2);
  window->Render();
  check(mapper->GetNumberOfCompositeShadowBuilds() == first + 3, "a shadow parameter rebuilds");
  light->SetLightTypeToCameraLight();
  light->SetPosition(-0.5, 0.8, 1.0);
  window->Render();
  const int camera = mapper->GetNumberOfCompositeShadowBuilds();
  renderer->GetActiveCamera()->Azimuth(20.0);
  window->Render();
  check(mapper->GetNumberOfCompositeShadowBuilds() == camera + 1,
    "a camera light rebuilds on a camera move");
  mapper->PrecomputeCompositeShadowsOff();
  window->Render();
  check(!mapper->GetCompositeShadowsPrecomputed(), "PrecomputeCompositeShadowsOff");

  // The picture against the per-sample march.
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(64);
  scene->Update();
  vtkNew<vtkVarianceOcclusionVolumeMapper> sceneMapper;
  sceneMapper->SetInputData(scene->GetOutput());
  sceneMapper->SetBlendModeToComposite();
  sceneMapper->SetOutputModeToShadowOnly();
  sceneMapper->GetOcclusionParameters()->AmbientOcclusionOff();
  sceneMapper->GetOcclusionParameters()->SetShadowModeToSoft();
  vtkNew<vtkPiecewiseFunction> sceneOpacity;
  sceneOpacity->AddPoint(0.0, 0.0);
  sceneOpacity->AddPoint(40.0, 0.0);
  sceneOpacity->AddPoint(70.0, 0.08);
  sceneOpacity->AddPoint(120.0, 0.08);
  sceneOpacity->AddPoint(170.0, 0.8);
  sceneOpacity->AddPoint(255.0, 0.8);
  vtkNew<vtkVolumeProperty> sceneProperty;
  sceneProperty->SetScalarOpacity(sceneOpacity);
  sceneProperty->SetInterpolationTypeToLinear();
  sceneProperty->ShadeOn();
  vtkNew<vtkVolume> sceneVolume;
  sceneVolume->SetMapper(sceneMapper);
  sceneVolume->SetProperty(sceneProperty);
  vtkNew<vtkRenderer> sceneRenderer;
  sceneRenderer->AddVolume(sceneVolume);
  vtkNew<vtkLight> keyLight;
  keyLight->SetLightTypeToCameraLight();
  keyLight->SetPosition(-0.5, 0.8, 1.0);
  sceneRenderer->AddLight(keyLight);
  vtkNew<vtkRenderWindow> sceneWindow;
  sceneWindow->SetSize(120, 120);
  sceneWindow->SetMultiSamples(0);
  sceneWindow->AddRenderer(sceneRenderer);
  vtkVarianceOcclusionTest::SetSceneCamera(sceneRenderer);
  // The key light alone, then ParaView's light kit, whose fill, back and
  // head lights are dim: their volumes are on level 2's lattice.
  for (const bool kit : { false, true })
  {
    if (kit)
    {
      sceneRenderer->RemoveAllLights();
      vtkNew<vtkLightKit> lightKit;
      lightKit->AddLightsToRenderer(sceneRenderer);
    }
    std::vector<unsigned char> pictures[2];
    for (const bool precomputed : { false, true })
    {
      sceneMapper->SetPrecomputeCompositeShadows(precomputed);
      pictures[precomputed] = vtkVarianceOcclusionTest::RenderAndRead(sceneWindow);
      check(sceneMapper->GetCompositeShadowsPrecomputed() == precomputed,
        precomputed ? "the scene reads its light volumes" : "the scene marches per sample");
    }
    double sum = 0.0, drawn = 0.0;
    size_t off = 0;
    const size_t pixels = pictures[0].size() / 3;
    for (size_t p = 0; p < pixels && pictures[1].size() == pictures[0].size(); ++p)
    {
      const double perSample = pictures[0][3 * p] / 255.0;
      const double difference = std::abs(pictures[1][3 * p] / 255.0 - perSample);
      sum += difference;
      off += !(difference <= 0.1) ? 1 : 0;
      drawn += perSample > 0.02 ? 1.0 : 0.0;
    }
    const double mean = pixels ? sum / pixels : std::nan("");
    const double offShare = pixels ? double(off) / pixels : std::nan("");
    std::printf("scene, %s, shadow only: mean |volumes - per sample| %.4f, %.2f%% of pixels off "
                "by > 0.1, %.0f pixels drawn\n",
      kit ? "light kit" : "key light", mean, 100.0 * offShare, drawn);
    check(mean <= 0.02 && offShare <= 0.05 && drawn >= 0.15 * pixels,
      "the light volumes draw the per-sample shadows");
  }
  return ok ? 0 : 1;
}
