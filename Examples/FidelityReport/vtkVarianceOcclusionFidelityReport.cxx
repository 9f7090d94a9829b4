// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Fidelity report: how close is each estimator of the variance occlusion
// map's ambient occlusion to what it estimates, and to the ground truth?
//
// For each case (a scan and an isovalue, or the synthetic scene) it computes
// with vtkVarianceOcclusionReferenceRenderer, from one camera and at one
// image size:
//  - "raytraced": cosine-weighted ray-traced ambient occlusion, the ground
//    truth of section 3.1;
//  - for each sampling (the paper's, along the normal; and cones over the
//    hemisphere), "exact": the same sampling of the exact Gaussian-weighted
//    fraction of occluding voxels that the map's moments summarise;
//  - for each sampling and estimator (Chebyshev's bound, the four-moment
//    upper and lower bounds, their midpoint), the map's occlusion, by the
//    shader's own functions compiled as C++;
// and renders the default parameters with vtkVarianceOcclusionVolumeMapper
// (occlusion-only output, read back) for "mapper".
// It prints per row, over the pixels with a surface: MAE and the mean signed
// error (bias) against the exact neighbourhood of the same sampling (the
// estimator's own error), and MAE and Pearson's r against ray tracing (what
// a viewer sees); then the medians over the cases, the figures the defaults
// are chosen by. A ray that enters the volume inside the surface is, in the
// reference as in the mapper (and VTK), shaded at its first crossing.
//
// It writes <output>/fidelity-<case>.png: side by side (grey = 1 -
// occlusion, no surface dark blue) the ray-traced occlusion, the paper's
// (Chebyshev, along the normal), the exact neighbourhood along the normal,
// the default estimator, the mapper (when rendered), then heat maps of the
// paper's and the default's minus the rays (blue negative, white 0, red
// positive, saturating at +-0.5).
//
// Usage: vtkVarianceOcclusionFidelityReport [options] [name:isovalue ...]
// (--help lists them). --estimator, --sampling, --cones, --levels,
// --combine and --threshold set the default row (the mapper's); the table
// has every sampling and estimator either way. The default cases are
// scene:110 (vtkVarianceOcclusionSceneSource) engine:80 bunny:1500 foot:40
// foot:120 headsq:500 headsq:1150, the scans from ../shared/data beside the
// project. The mapper needs an X display (run under xvfb-run); without
// DISPLAY, or with --cpu-only, it is skipped. Bunny voxels >= 60000
// (outside the scanner's field of view) are set to 0, air, before anything
// else.

// Then, unless --no-dvr (or --json), the DVR table (the composite blend
// mode): for scene, engine and foot with a bone-and-tissue transfer
// function, both composite models, the reference's map formula against its
// ray-traced truth (MAE, bias and Pearson's r of the composited
// occlusion-only greys over the pixels of alpha above 0.01), and, with a
// display, the mapper's occlusion-only picture against the formula (MAE,
// largest difference), then the medians. --dvr-only skips the isosurface
// table; --dvr-size and --dvr-rays size it (64 and 32 by default: the truth
// traces rays from every composited sample). Then the open-surface table
// (vtkVarianceOcclusionFidelityOpenSurfaces.cxx, alone with --open-only):
// the brightness of what the rays call open, with occlusion and soft
// shadows, against Phong, under the light kit and a headlight, for the
// defaults and the candidates they were chosen from.

#include "vtkVarianceOcclusionFidelityReport.h"

#include "vtkVarianceOcclusionExampleProperty.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkVarianceOcclusionCliArguments.h"
#include "vtkVarianceOcclusionCliProgram.h"
#include "vtkVarianceOcclusionCliWords.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageThreshold.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace vtkVarianceOcclusionFidelity
{
Metrics Compare(const std::string& name, const std::vector<float>& a, const std::vector<float>& b,
  const std::vector<bool>& mask)
{
  Metrics m;
  m.Name = name;
  double sa = 0.0, sb = 0.0, saa = 0.0, sbb = 0.0, sab = 0.0, se = 0.0, sae = 0.0, sd = 0.0;
  int over = 0;
  for (size_t p = 0; p < a.size(); ++p)
  {
    if (!mask[p])
    {
      continue;
    }
    const double x = a[p], y = b[p], d = x - y;
    ++m.Pixels;
    sa += x;
    sb += y;
    saa += x * x;
    sbb += y * y;
    sab += x * y;
    se += d * d;
    sae += std::abs(d);
    sd += d;
    over += std::abs(d) > 0.1 ? 1 : 0;
    m.Largest = std::max(m.Largest, std::abs(d));
  }
  if (m.Pixels == 0)
  {
    return m;
  }
  const double n = m.Pixels;
  m.RMSE = std::sqrt(se / n);
  m.MAE = sae / n;
  m.FractionOver = over / n;
  m.MeanSigned = sd / n;
  const double va = saa / n - (sa / n) * (sa / n), vb = sbb / n - (sb / n) * (sb / n);
  const double cov = sab / n - (sa / n) * (sb / n);
  m.Pearson = (va > 1e-12 && vb > 1e-12) ? cov / std::sqrt(va * vb) : 0.0;
  return m;
}

std::vector<float> ArrayValues(vtkImageData* image, const char* name)
{
  vtkDataArray* array = image->GetPointData()->GetArray(name);
  std::vector<float> values(array->GetNumberOfTuples());
  for (vtkIdType p = 0; p < array->GetNumberOfTuples(); ++p)
  {
    values[p] = static_cast<float>(array->GetComponent(p, 0));
  }
  return values;
}

void FrameVolume(vtkCamera* camera, vtkImageData* volume)
{
  double bounds[6];
  volume->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  double direction[3] = { 0.45, -1.0, 0.4 };
  const double length = std::sqrt(
    direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
  const double angle = 30.0;
  const double distance = 0.7 * radius / std::sin(0.5 * angle * 3.14159265358979 / 180.0);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + distance * direction[0] / length,
    centre[1] + distance * direction[1] / length, centre[2] + distance * direction[2] / length);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(angle);
  camera->SetClippingRange(
    std::max(1e-3 * distance, distance - 1.5 * radius), distance + 1.5 * radius);
}

/// The mapper's occlusion-only picture: 1 - grey where the pixel is grey, and
/// the mask of those pixels (the background is magenta).
bool RenderMapper(vtkImageData* volume, vtkCamera* camera, const Options& options,
  vtkVarianceOcclusionParameters* parameters, double isovalue, double sampleDistance,
  std::vector<float>& occlusion, std::vector<bool>& mask, double& seconds)
{
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(volume);
  mapper->SetSampleDistance(sampleDistance);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetOutputModeToOcclusionOnly();
  mapper->SetOcclusionParameters(parameters);
  double range[2];
  volume->GetPointData()->GetScalars()->GetRange(range);
  const double white[3] = { 1.0, 1.0, 1.0 };
  auto property = vtkVarianceOcclusionOpaqueIsosurface(range, isovalue, white);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(options.Size, options.Size);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  renderer->AddVolume(actor);
  renderer->GetActiveCamera()->DeepCopy(camera);
  window->AddRenderer(renderer);
  vtkNew<vtkTimerLog> timer;
  window->Render(); // builds the map and the shader
  timer->StartTimer();
  window->Render();
  timer->StopTimer();
  seconds = timer->GetElapsedTime();

  vtkNew<vtkWindowToImageFilter> grabber;
  grabber->SetInput(window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  grabber->Update();
  vtkUnsignedCharArray* rgb =
    vtkUnsignedCharArray::SafeDownCast(grabber->GetOutput()->GetPointData()->GetScalars());
  const vtkIdType pixels = static_cast<vtkIdType>(options.Size) * options.Size;
  if (!rgb || rgb->GetNumberOfTuples() != pixels)
  {
    return false;
  }
  occlusion.assign(pixels, 0.0f);
  mask.assign(pixels, false);
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const unsigned char* c = rgb->GetPointer(3 * p);
    if (c[0] == c[1] && c[1] == c[2])
    {
      mask[p] = true;
      occlusion[p] = 1.0f - c[0] / 255.0f;
    }
  }
  return true;
}

void GreyPanel(unsigned char* out, int stride, const std::vector<float>& occlusion,
  const std::vector<bool>& mask, int size)
{
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const size_t p = static_cast<size_t>(j) * size + i;
      unsigned char* c = out + (static_cast<size_t>(j) * stride + i) * 3;
      if (!mask[p])
      {
        c[0] = 20;
        c[1] = 30;
        c[2] = 60;
        continue;
      }
      const auto grey = static_cast<unsigned char>(
        std::lround(255.0 * std::min(1.0f, std::max(0.0f, 1.0f - occlusion[p]))));
      c[0] = c[1] = c[2] = grey;
    }
  }
}

void HeatPanel(unsigned char* out, int stride, const std::vector<float>& a,
  const std::vector<float>& b, const std::vector<bool>& mask, int size)
{
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const size_t p = static_cast<size_t>(j) * size + i;
      unsigned char* c = out + (static_cast<size_t>(j) * stride + i) * 3;
      if (!mask[p])
      {
        c[0] = 20;
        c[1] = 30;
        c[2] = 60;
        continue;
      }
      const double e = std::min(1.0, std::max(-1.0, (a[p] - b[p]) / 0.5));
      const double fade = 1.0 - std::abs(e);
      // White at 0, toward red (positive) or blue (negative).
      c[0] = static_cast<unsigned char>(std::lround(255.0 * (e > 0 ? 1.0 : fade)));
      c[1] = static_cast<unsigned char>(std::lround(255.0 * fade));
      c[2] = static_cast<unsigned char>(std::lround(255.0 * (e < 0 ? 1.0 : fade)));
    }
  }
}

std::string Sanitize(const std::string& name)
{
  std::string out;
  for (char c : name)
  {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  }
  return out;
}

/// Fills the options from the command line. Returns -1 to go on, or the
/// exit status after printing the help or the error.
int ParseOptions(int argc, char* argv[], Options& options)
{
  vtkVarianceOcclusionCliArguments args(argc, argv);
  args.AcceptPositionalArguments(true);
  args.SetUsage(
    "Usage: vtkVarianceOcclusionFidelityReport [options] [name:isovalue ...]\n"
    "Compares every sampling and estimator of the map's occlusion with the exact\n"
    "neighbourhood and with ray-traced occlusion, on the synthetic scene (scene) and the\n"
    "scans in --data (name.mha), renders the default with the mapper, and writes a\n"
    "picture of each case. Default cases: scene:110 engine:80 bunny:1500 foot:40\n"
    "foot:120 headsq:500 headsq:1150.\n");
  args.AddDataDirectory(&options.DataDirectory);
  args.AddString("--output", &options.OutputDirectory, "Folder for the pictures. Default '.'.");
  int size[2] = { options.Size, options.Size };
  args.AddSize("--size", size, 8, 4096, "n (or n,n): image size, square. Default 128.");
  args.AddInteger(
    "--rays", &options.Rays, 1, 1 << 20, "Ray-traced occlusion: rays per pixel. Default 256.");
  vtkVarianceOcclusionParameters* p = options.Defaults;
  int levels = p->GetNumberOfOcclusionLevels(), combine = p->GetOcclusionCombineMode();
  int thresholdMode = p->GetOcclusionThresholdMode(), estimator = p->GetOcclusionEstimator();
  int sampling = p->GetOcclusionSampling(), cones = p->GetNumberOfOcclusionCones();
  double thresholdValue = p->GetOcclusionThresholdValue();
  args.AddThreshold(&thresholdMode, &thresholdValue);
  args.AddLevels(&levels);
  args.AddCombine(&combine);
  args.AddEstimator(&estimator,
    "The default row's and the mapper's estimator: four-moment-upper (default), "
    "four-moment-midpoint, four-moment-lower, four-moment-blend or chebyshev.");
  args.AddSampling(&sampling, &cones);
  bool perSampleEffects = !p->GetCompositeLayerEntryOcclusion();
  args.AddPerSampleEffects(&perSampleEffects);
  args.AddFlag("--cpu-only", &options.CpuOnly, "Leave the mapper out (no display needed).");
  args.AddFlag("--json", &options.Json, "Print JSON instead of tables (no DVR table).");
  args.AddFlag("--no-dvr", &options.NoDvr, "Leave the DVR (composite) tables out.");
  args.AddFlag("--dvr-only", &options.DvrOnly, "Only the DVR (composite) tables.");
  args.AddFlag("--open-only", &options.OpenOnly,
    "Only the DVR table of open surfaces' brightness (the defaults study).");
  args.AddInteger("--dvr-rays", &options.DvrRays, 1, 1 << 20,
    "DVR table: ray-traced occlusion rays per sample. Default 32.");
  args.AddInteger("--dvr-size", &options.DvrSize, 8, 4096,
    "DVR table: image size, square. Default 64 (the truth costs rays per sample).");
  const int status = args.Parse();
  if (status >= 0)
  {
    return status;
  }
  p->SetNumberOfOcclusionLevels(levels);
  p->SetOcclusionCombineMode(combine);
  p->SetOcclusionThresholdMode(thresholdMode);
  p->SetOcclusionThresholdValue(thresholdValue);
  p->SetOcclusionEstimator(estimator);
  p->SetOcclusionSampling(sampling);
  p->SetNumberOfOcclusionCones(cones);
  p->SetCompositeLayerEntryOcclusion(!perSampleEffects);
  if (size[0] != size[1])
  {
    return vtkVarianceOcclusionCliProgram::Fail(
      "--size expects a square (n or n,n): the panels are square");
  }
  options.Size = size[0];
  for (const std::string& argument : args.GetPositionalArguments())
  {
    const size_t colon = argument.find(':');
    double isovalue;
    if (colon == 0 || colon == std::string::npos ||
      !vtkVarianceOcclusionCliArguments::ToNumber(argument.substr(colon + 1), isovalue))
    {
      return vtkVarianceOcclusionCliProgram::Fail(
        "a case is name:isovalue, e.g. engine:80, got '" + argument + "'");
    }
    options.Cases.emplace_back(argument.substr(0, colon), isovalue);
  }
  if (options.Cases.empty())
  {
    options.Cases = { { "scene", 110.0 }, { "engine", 80.0 }, { "bunny", 1500.0 }, { "foot", 40.0 },
      { "foot", 120.0 }, { "headsq", 500.0 }, { "headsq", 1150.0 } };
  }
  return -1;
}

vtkSmartPointer<vtkImageData> LoadCase(const std::string& name, const Options& options)
{
  if (name == "scene")
  {
    vtkNew<vtkVarianceOcclusionSceneSource> scene;
    scene->Update();
    return scene->GetOutput();
  }
  const std::string path = options.DataDirectory + "/" + name + ".mha";
  vtkNew<vtkMetaImageReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    std::fprintf(stderr, "Cannot read %s: skipped.\n", path.c_str());
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> volume = reader->GetOutput();
  if (name == "bunny")
  {
    vtkNew<vtkImageThreshold> outOfView;
    outOfView->SetInputData(volume);
    outOfView->ThresholdByUpper(60000.0);
    outOfView->ReplaceInOn();
    outOfView->SetInValue(0.0);
    outOfView->ReplaceOutOff();
    outOfView->Update();
    volume = outOfView->GetOutput();
  }
  return volume;
}

/// One row of the table: a sampling with an estimator, or its exact
/// neighbourhood; the occlusion per pixel and the figures.
struct Row
{
  std::string Name;
  int Sampling = 0;
  int Estimator = 0;
  bool Exact = false;
  bool Default = false;
  std::vector<float> Occlusion;
  Metrics AgainstExact, AgainstRays;
};

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::nan("");
  }
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<DvrCase> DvrCases()
{
  return { { "scene", 40.0, 70.0, 120.0, 170.0 }, { "engine", 50.0, 70.0, 140.0, 170.0 },
    { "foot", 25.0, 40.0, 80.0, 110.0 } };
}

vtkSmartPointer<vtkVolumeProperty> BoneAndTissue(const DvrCase& entry, vtkImageData* volume)
{
  double range[2], spacing[3];
  volume->GetPointData()->GetScalars()->GetRange(range);
  volume->GetSpacing(spacing);
  const double high = range[1];
  const double unit = std::max({ spacing[0], spacing[1], spacing[2] });
  const double tissueStart = entry.Tissue, tissuePeak = entry.TissuePeak;
  const double boneStart = entry.Bone, bonePeak = entry.BonePeak;
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(std::min(0.0, tissueStart - 1.0), 0.0);
  opacity->AddPoint(tissueStart, 0.0);
  opacity->AddPoint(tissuePeak, 0.08);
  opacity->AddPoint(boneStart, 0.08);
  opacity->AddPoint(bonePeak, 0.8);
  opacity->AddPoint(std::max(high, bonePeak + 1.0), 0.8);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(tissueStart, 0.8, 0.4, 0.3);
  color->AddRGBPoint(bonePeak, 1.0, 1.0, 0.9);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(unit);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

std::vector<unsigned char> RenderComposite(vtkImageData* volume, vtkVolumeProperty* property,
  vtkCamera* camera, int size, vtkVarianceOcclusionVolumeMapper* mapper, double sampleDistance,
  const std::function<void(vtkRenderer*)>& addLights)
{
  mapper->SetBlendModeToComposite();
  mapper->SetInputData(volume);
  mapper->SetSampleDistance(sampleDistance);
  mapper->AutoAdjustSampleDistancesOff();
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(actor);
  renderer->GetActiveCamera()->DeepCopy(camera);
  addLights(renderer);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grabber;
  grabber->SetInput(window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  grabber->Update();
  vtkUnsignedCharArray* rgb =
    vtkUnsignedCharArray::SafeDownCast(grabber->GetOutput()->GetPointData()->GetScalars());
  const vtkIdType pixels = static_cast<vtkIdType>(size) * size;
  if (!rgb || rgb->GetNumberOfTuples() != pixels)
  {
    return {};
  }
  return std::vector<unsigned char>(rgb->GetPointer(0), rgb->GetPointer(0) + 3 * pixels);
}

/// The mapper's composite occlusion-only picture (grey over black), or with
/// @a toLight (a directional light, in world coordinates) its shadow-only
/// one: the grey per pixel, estimated per sample or precomputed.
bool RenderCompositeMapper(vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera,
  int size, vtkVarianceOcclusionParameters* parameters, double sampleDistance, bool precomputed,
  std::vector<float>& grey, const double* toLight = nullptr)
{
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetPrecomputeCompositeOcclusion(precomputed);
  mapper->SetPrecomputeCompositeShadows(precomputed);
  mapper->SetOutputMode(toLight ? vtkVarianceOcclusionVolumeMapper::OutputShadowOnly
                                : vtkVarianceOcclusionVolumeMapper::OutputOcclusionOnly);
  mapper->SetOcclusionParameters(parameters);
  const std::vector<unsigned char> rgb =
    RenderComposite(volume, property, camera, size, mapper, sampleDistance,
      [toLight](vtkRenderer* renderer)
      {
        if (toLight)
        {
          vtkNew<vtkLight> light;
          light->SetLightTypeToSceneLight();
          light->PositionalOff();
          light->SetFocalPoint(0.0, 0.0, 0.0);
          light->SetPosition(toLight[0], toLight[1], toLight[2]);
          renderer->AddLight(light);
        }
      });
  if (rgb.empty())
  {
    return false;
  }
  grey.assign(rgb.size() / 3, 0.0f);
  for (size_t p = 0; p < grey.size(); ++p)
  {
    grey[p] = rgb[3 * p] / 255.0f;
  }
  return true;
}

vtkSmartPointer<vtkVarianceOcclusionReferenceRenderer> NewCompositeReference(vtkImageData* volume,
  vtkVolumeProperty* property, vtkCamera* camera, vtkVarianceOcclusionParameters* parameters,
  int size, int rays)
{
  auto reference = vtkSmartPointer<vtkVarianceOcclusionReferenceRenderer>::New();
  reference->SetInputData(volume);
  reference->SetBlendModeToComposite();
  reference->SetVolumeProperty(property);
  reference->SetOcclusionParameters(parameters);
  reference->SetCamera(camera);
  reference->SetImageSize(size, size);
  reference->SetNumberOfRays(rays);
  return reference;
}

/// One case's soft shadows against the ray-traced transmittance.
struct DvrShadowRow
{
  std::string Name;
  int Pixels = 0;
  Metrics Precomputed;
  Metrics PerSample;
};

/// The soft shadows of one case, scalar model, under a directional light
/// from the upper left of the view: the reference's transmittance averaged
/// over the light's area (the truth), against the mapper's shadow-only
/// pictures, over the pixels of alpha above 0.01.
DvrShadowRow MeasureDvrShadows(const Options& options, const std::string& name,
  vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera, int size, bool gpu)
{
  DvrShadowRow row;
  row.Name = name;
  using Parameters = vtkVarianceOcclusionParameters;
  vtkNew<Parameters> parameters;
  parameters->DeepCopy(options.Defaults);
  parameters->SetCompositeOcclusionModel(Parameters::CompositeScalarMoments);
  parameters->AmbientOcclusionOff();
  parameters->SetShadowModeToSoft();
  // The light: up and to the left of the view, in world coordinates.
  double up[3], direction[3], right[3], toLight[3];
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(direction);
  vtkMath::Cross(direction, up, right);
  for (int a = 0; a < 3; ++a)
  {
    toLight[a] = 0.8 * up[a] - 0.5 * right[a] - 0.4 * direction[a];
  }
  vtkMath::Normalize(toLight);
  auto shaded = vtkSmartPointer<vtkVolumeProperty>::New();
  shaded->DeepCopy(property);
  shaded->ShadeOn();
  auto reference = NewCompositeReference(volume, shaded, camera, parameters, size, options.DvrRays);
  reference->SetLightDirection(toLight);
  reference->ComputeRayTracedOcclusionOff();
  reference->ComputeShadowVisibilityOn();
  reference->Update();
  const std::vector<float> truth = ArrayValues(reference->GetOutput(), "CompositeShadowOnly");
  const std::vector<float> alpha = ArrayValues(reference->GetOutput(), "CompositeAlpha");
  std::vector<bool> mask(alpha.size());
  for (size_t p = 0; p < mask.size(); ++p)
  {
    mask[p] = alpha[p] > 0.01f;
    row.Pixels += mask[p] ? 1 : 0;
  }
  std::vector<float> precomputed, perSample;
  const double step = reference->GetLastSampleDistance();
  if (gpu &&
    RenderCompositeMapper(
      volume, shaded, camera, size, parameters, step, true, precomputed, toLight) &&
    RenderCompositeMapper(
      volume, shaded, camera, size, parameters, step, false, perSample, toLight))
  {
    row.Precomputed = Compare("shadows-precomputed", precomputed, truth, mask);
    row.PerSample = Compare("shadows-per-sample", perSample, truth, mask);
  }
  return row;
}

/// The DVR (composite blend mode) table: per case and model, the
/// reference's map formula against its ray-traced truth (composited
/// occlusion-only greys, over the pixels of alpha above 0.01), the
/// mapper's per-sample picture against the formula, and its precomputed
/// picture (the default) against the formula and the rays. Returns the
/// cases that failed.
int RunDvrTable(const Options& options, bool gpu)
{
  using Parameters = vtkVarianceOcclusionParameters;
  const int models[2] = { Parameters::CompositeScalarMoments, Parameters::CompositeOpacityMap };
  std::vector<double> mae[2], bias[2], pearson[2], mapperMae[2], mapperMax[2];
  std::vector<double> volumeMae[2], volumeRaysMae[2], volumeRaysPearson[2];
  std::vector<DvrShadowRow> shadowRows;
  int failures = 0;
  const int size = options.DvrSize;
  std::printf("\nDVR (composite blend mode), %d x %d, %d rays per sample: composited "
              "occlusion-only greys, formula against ray-traced truth%s\n",
    size, size, options.DvrRays, gpu ? ", and the mapper against the formula" : "");
  std::printf("  %-8s %-14s %7s %9s %9s %8s %11s %11s %11s %10s %8s %8s\n", "case", "model",
    "pixels", "MAE rays", "bias rays", "r rays", "MAE mapper", "max mapper", "MAE precomp",
    "precomp-ray", "r precomp", "seconds");
  for (const DvrCase& entry : DvrCases())
  {
    vtkSmartPointer<vtkImageData> volume = LoadCase(entry.Name, options);
    if (!volume)
    {
      std::printf("  %-8s skipped: no data\n", entry.Name.c_str());
      continue;
    }
    auto property = BoneAndTissue(entry, volume);
    vtkNew<vtkCamera> camera;
    FrameVolume(camera, volume);
    std::vector<float> rays;
    for (int m = 0; m < 2; ++m)
    {
      vtkNew<Parameters> parameters;
      parameters->DeepCopy(options.Defaults);
      parameters->SetCompositeOcclusionModel(models[m]);
      auto reference =
        NewCompositeReference(volume, property, camera, parameters, size, options.DvrRays);
      reference->ComputeShadowVisibilityOff();
      reference->SetComputeRayTracedOcclusion(rays.empty()); // the truth once per case
      vtkNew<vtkTimerLog> timer;
      timer->StartTimer();
      reference->Update();
      timer->StopTimer();
      vtkImageData* image = reference->GetOutput();
      if (!image->GetPointData()->GetArray("CompositeAlpha"))
      {
        ++failures;
        continue;
      }
      if (rays.empty())
      {
        rays = ArrayValues(image, "CompositeRayTracedOcclusionOnly");
      }
      const std::vector<float> formula = ArrayValues(image, "CompositeMapOcclusionOnly");
      const std::vector<float> alpha = ArrayValues(image, "CompositeAlpha");
      std::vector<bool> mask(alpha.size());
      int pixels = 0;
      for (size_t p = 0; p < mask.size(); ++p)
      {
        mask[p] = alpha[p] > 0.01f;
        pixels += mask[p] ? 1 : 0;
      }
      const Metrics againstRays = Compare("formula-rays", formula, rays, mask);
      mae[m].push_back(againstRays.MAE);
      bias[m].push_back(againstRays.MeanSigned);
      pearson[m].push_back(againstRays.Pearson);
      std::string mapperColumns = "          -           -           -          -        -";
      std::vector<float> mapper, precomputed;
      const double step = reference->GetLastSampleDistance();
      if (gpu &&
        RenderCompositeMapper(volume, property, camera, size, parameters, step, false, mapper) &&
        RenderCompositeMapper(volume, property, camera, size, parameters, step, true, precomputed))
      {
        std::vector<bool> all(mapper.size(), true);
        const Metrics againstFormula = Compare("mapper-formula", mapper, formula, all);
        const Metrics volumeFormula = Compare("precomputed-formula", precomputed, formula, all);
        const Metrics volumeRays = Compare("precomputed-rays", precomputed, rays, mask);
        mapperMae[m].push_back(againstFormula.MAE);
        mapperMax[m].push_back(againstFormula.Largest);
        volumeMae[m].push_back(volumeFormula.MAE);
        volumeRaysMae[m].push_back(volumeRays.MAE);
        volumeRaysPearson[m].push_back(volumeRays.Pearson);
        char text[128];
        std::snprintf(text, sizeof(text), "%11.4f %11.4f %11.4f %10.4f %8.3f", againstFormula.MAE,
          againstFormula.Largest, volumeFormula.MAE, volumeRays.MAE, volumeRays.Pearson);
        mapperColumns = text;
      }
      std::printf("  %-8s %-14s %7d %9.4f %+9.4f %8.3f %s %8.1f\n", entry.Name.c_str(),
        Parameters::CompositeOcclusionModelToString(models[m]), pixels, againstRays.MAE,
        againstRays.MeanSigned, againstRays.Pearson, mapperColumns.c_str(),
        timer->GetElapsedTime());
    }
    shadowRows.push_back(
      MeasureDvrShadows(options, entry.Name, volume, property, camera, size, gpu));
  }
  std::printf("\nDVR soft shadows, %d x %d, %d rays over the light per sample: composited "
              "shadow-only greys, ScalarMoments, one directional light; the mapper with light "
              "volumes (precomputed) and per sample against the ray-traced transmittance\n",
    size, size, options.DvrRays);
  std::printf("  %-8s %7s %13s %11s %13s %11s\n", "case", "pixels", "MAE precomp", "r precomp",
    "MAE per sample", "r per sample");
  std::vector<double> shadowColumns[4];
  for (const DvrShadowRow& row : shadowRows)
  {
    std::printf("  %-8s %7d %13.4f %11.3f %13.4f %11.3f\n", row.Name.c_str(), row.Pixels,
      row.Precomputed.MAE, row.Precomputed.Pearson, row.PerSample.MAE, row.PerSample.Pearson);
    shadowColumns[0].push_back(row.Precomputed.MAE);
    shadowColumns[1].push_back(row.Precomputed.Pearson);
    shadowColumns[2].push_back(row.PerSample.MAE);
    shadowColumns[3].push_back(row.PerSample.Pearson);
  }
  if (!shadowRows.empty())
  {
    std::printf("  %-8s %7s %13.4f %11.3f %13.4f %11.3f\n", "median", "", Median(shadowColumns[0]),
      Median(shadowColumns[1]), Median(shadowColumns[2]), Median(shadowColumns[3]));
  }
  std::printf("  medians:\n");
  for (int m = 0; m < 2; ++m)
  {
    std::printf("  %-8s %-14s %7s %9.4f %+9.4f %8.3f", "",
      Parameters::CompositeOcclusionModelToString(models[m]), "", Median(mae[m]), Median(bias[m]),
      Median(pearson[m]));
    if (!mapperMae[m].empty())
    {
      std::printf(" %11.4f %11.4f %11.4f %10.4f %8.3f", Median(mapperMae[m]), Median(mapperMax[m]),
        Median(volumeMae[m]), Median(volumeRaysMae[m]), Median(volumeRaysPearson[m]));
    }
    std::printf("\n");
  }
  return failures;
}
} // namespace vtkVarianceOcclusionFidelity

namespace
{
using namespace vtkVarianceOcclusionFidelity;

int Run(int argc, char* argv[])
{
  Options options;
  const int exitStatus = ParseOptions(argc, argv, options);
  if (exitStatus >= 0)
  {
    return exitStatus;
  }
  if (!vtksys::SystemTools::MakeDirectory(options.OutputDirectory))
  {
    return vtkVarianceOcclusionCliProgram::Fail(
      "cannot create the output folder '" + options.OutputDirectory + "'");
  }
  const bool gpu = !options.CpuOnly && vtkVarianceOcclusionCliProgram::HasDisplay();
  if (!options.CpuOnly && !gpu && !options.Json)
  {
    std::printf("No DISPLAY: the mapper is skipped (run under xvfb-run for it).\n");
  }

  using Parameters = vtkVarianceOcclusionParameters;
  vtkVarianceOcclusionParameters* defaults = options.Defaults;

  // The rows, the same for every case.
  std::vector<Row> rowTemplate;
  for (int sampling : { Parameters::SamplingNormal, Parameters::SamplingCones })
  {
    Row exact;
    exact.Name = std::string(Parameters::SamplingModeToString(sampling)) + ", exact";
    exact.Sampling = sampling;
    exact.Exact = true;
    rowTemplate.push_back(exact);
    for (int estimator : { Parameters::EstimatorChebyshev, Parameters::EstimatorFourMomentUpper,
           Parameters::EstimatorFourMomentLower, Parameters::EstimatorFourMomentMidpoint })
    {
      Row row;
      row.Name = std::string(Parameters::SamplingModeToString(sampling)) + ", " +
        Parameters::EstimatorToString(estimator);
      row.Sampling = sampling;
      row.Estimator = estimator;
      row.Default = sampling == defaults->GetOcclusionSampling() &&
        estimator == defaults->GetOcclusionEstimator();
      rowTemplate.push_back(row);
    }
  }
  std::vector<std::vector<Row>> allRows;
  std::vector<Metrics> mapperMetrics;

  std::ostringstream json;
  json << "{\n  \"size\": " << options.Size << ",\n  \"rays\": " << options.Rays
       << ",\n  \"threshold\": \"" << defaults->GetOcclusionThresholdModeAsString() << "\""
       << ",\n  \"threshold_value\": " << defaults->GetOcclusionThresholdValue()
       << ",\n  \"levels\": " << defaults->GetNumberOfOcclusionLevels() << ",\n  \"combine\": \""
       << defaults->GetOcclusionCombineModeAsString() << "\""
       << ",\n  \"default\": \"" << defaults->GetOcclusionSamplingAsString() << ", "
       << defaults->GetOcclusionEstimatorAsString()
       << "\", \"cones\": " << defaults->GetNumberOfOcclusionCones()
       << ",\n  \"mapper\": " << (gpu ? "true" : "false") << ",\n  \"cases\": [";
  int failures = 0, reported = 0;
  const std::vector<std::pair<std::string, double>> noCases;
  for (const auto& caseEntry : options.DvrOnly || options.OpenOnly ? noCases : options.Cases)
  {
    const std::string& name = caseEntry.first;
    const double isovalue = caseEntry.second;
    vtkSmartPointer<vtkImageData> volume = LoadCase(name, options);
    if (!volume)
    {
      ++failures;
      continue;
    }
    vtkNew<vtkCamera> camera;
    FrameVolume(camera, volume);

    // One map of four moments serves every estimator (Chebyshev's reads the
    // first two).
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetInputData(volume);
    map->SetNumberOfMoments(4);
    map->SetNumberOfLevels(defaults->GetNumberOfOcclusionLevels());
    map->Update();

    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    std::vector<Row> rows = rowTemplate;
    std::vector<float> rays, hitMask;
    double sampleDistance = 0.0;
    for (int sampling : { Parameters::SamplingNormal, Parameters::SamplingCones })
    {
      std::vector<float> exact;
      for (Row& row : rows)
      {
        if (row.Sampling != sampling || row.Exact)
        {
          continue;
        }
        vtkNew<Parameters> parameters;
        parameters->DeepCopy(defaults);
        parameters->SetOcclusionSampling(sampling);
        parameters->SetOcclusionEstimator(row.Estimator);
        vtkNew<vtkVarianceOcclusionReferenceRenderer> reference;
        reference->SetInputData(volume);
        reference->SetOcclusionMap(map);
        reference->SetOcclusionParameters(parameters);
        reference->SetCamera(camera);
        reference->SetImageSize(options.Size, options.Size);
        reference->SetIsovalue(isovalue);
        reference->SetNumberOfRays(options.Rays);
        reference->ComputeShadowVisibilityOff();
        // The rays once per case, the exact neighbourhood once per sampling.
        reference->SetComputeRayTracedOcclusion(rays.empty());
        reference->SetComputeNeighbourhoodOcclusion(exact.empty());
        reference->Update();
        vtkImageData* image = reference->GetOutput();
        if (rays.empty())
        {
          rays = ArrayValues(image, "RayTracedOcclusion");
          hitMask = ArrayValues(image, "HitMask");
          sampleDistance = reference->GetLastSampleDistance();
        }
        if (exact.empty())
        {
          exact = ArrayValues(image, "NeighbourhoodOcclusion");
        }
        row.Occlusion = ArrayValues(image, "MapOcclusion");
      }
      for (Row& row : rows)
      {
        if (row.Sampling == sampling && row.Exact)
        {
          row.Occlusion = exact;
        }
      }
    }
    timer->StopTimer();
    const double cpuSeconds = timer->GetElapsedTime();
    std::vector<bool> mask(hitMask.size());
    int hits = 0;
    for (size_t p = 0; p < mask.size(); ++p)
    {
      mask[p] = hitMask[p] > 0.5f;
      hits += mask[p] ? 1 : 0;
    }
    const Row* paper = nullptr;
    const Row* exactNormal = nullptr;
    const Row* chosen = nullptr;
    for (Row& row : rows)
    {
      const Row* exact = nullptr;
      for (const Row& other : rows)
      {
        exact = other.Exact && other.Sampling == row.Sampling ? &other : exact;
      }
      if (!row.Exact)
      {
        row.AgainstExact = Compare(row.Name, row.Occlusion, exact->Occlusion, mask);
      }
      row.AgainstRays = Compare(row.Name, row.Occlusion, rays, mask);
      paper = row.Sampling == Parameters::SamplingNormal &&
          row.Estimator == Parameters::EstimatorChebyshev && !row.Exact
        ? &row
        : paper;
      exactNormal = row.Sampling == Parameters::SamplingNormal && row.Exact ? &row : exactNormal;
      chosen = row.Default ? &row : chosen;
    }

    std::vector<float> mapper;
    std::vector<bool> mapperMask;
    double gpuSeconds = 0.0;
    int maskMismatch = 0;
    Metrics mapperAgainstReference;
    if (gpu && chosen &&
      RenderMapper(volume, camera, options, defaults, isovalue, sampleDistance, mapper, mapperMask,
        gpuSeconds))
    {
      std::vector<bool> both(mask.size());
      for (size_t p = 0; p < mask.size(); ++p)
      {
        both[p] = mask[p] && mapperMask[p];
        maskMismatch += mask[p] != mapperMask[p] ? 1 : 0;
      }
      mapperAgainstReference = Compare("mapper-reference", mapper, chosen->Occlusion, both);
      mapperMetrics.push_back(mapperAgainstReference);
    }
    else
    {
      mapper.clear();
    }
    // An integer scan again as float: VTK's integer textures are filtered
    // to their own precision on software GL and scaled by 2^n / (2^n - 1),
    // which the exact reference does not reproduce. The copy's figure is
    // the method's own agreement (docs/fidelity.md).
    Metrics floatCopyAgainstReference;
    int floatCopyMismatch = -1;
    vtkDataArray* scalars = volume->GetPointData()->GetScalars();
    if (!mapper.empty() && scalars->GetDataType() != VTK_FLOAT &&
      scalars->GetDataType() != VTK_DOUBLE)
    {
      vtkNew<vtkImageData> copy;
      copy->CopyStructure(volume);
      vtkNew<vtkFloatArray> values;
      values->DeepCopy(scalars);
      values->SetName(scalars->GetName());
      copy->GetPointData()->SetScalars(values);
      std::vector<float> copied;
      std::vector<bool> copiedMask;
      double seconds = 0.0;
      if (RenderMapper(
            copy, camera, options, defaults, isovalue, sampleDistance, copied, copiedMask, seconds))
      {
        std::vector<bool> both(mask.size());
        floatCopyMismatch = 0;
        for (size_t p = 0; p < mask.size(); ++p)
        {
          both[p] = mask[p] && copiedMask[p];
          floatCopyMismatch += mask[p] != copiedMask[p] ? 1 : 0;
        }
        floatCopyAgainstReference =
          Compare("float copy-reference", copied, chosen->Occlusion, both);
      }
    }

    // The picture.
    const int size = options.Size;
    std::vector<const std::vector<float>*> greys = { &rays, &paper->Occlusion,
      &exactNormal->Occlusion };
    if (chosen)
    {
      greys.push_back(&chosen->Occlusion);
    }
    const int panels = static_cast<int>(greys.size()) + (mapper.empty() ? 0 : 1) + (chosen ? 2 : 1);
    vtkNew<vtkImageData> picture;
    picture->SetDimensions(panels * size, size, 1);
    picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    unsigned char* pixels = static_cast<unsigned char*>(picture->GetScalarPointer());
    const int stride = panels * size;
    int panel = 0;
    for (const std::vector<float>* grey : greys)
    {
      GreyPanel(pixels + 3 * size * panel++, stride, *grey, mask, size);
    }
    if (!mapper.empty())
    {
      GreyPanel(pixels + 3 * size * panel++, stride, mapper, mapperMask, size);
    }
    HeatPanel(pixels + 3 * size * panel++, stride, paper->Occlusion, rays, mask, size);
    if (chosen)
    {
      HeatPanel(pixels + 3 * size * panel++, stride, chosen->Occlusion, rays, mask, size);
    }
    std::ostringstream caseName;
    caseName << name << "-" << isovalue;
    const std::string png =
      options.OutputDirectory + "/fidelity-" + Sanitize(caseName.str()) + ".png";
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(picture);
    writer->SetFileName(png.c_str());
    writer->Write();
    if (writer->GetErrorCode() != 0)
    {
      std::fprintf(stderr, "Cannot write %s.\n", png.c_str());
      ++failures;
    }

    if (options.Json)
    {
      json << (reported++ ? "," : "") << "\n    {\"name\": \"" << name
           << "\", \"isovalue\": " << isovalue << ", \"hits\": " << hits
           << ", \"reference_seconds\": " << cpuSeconds;
      if (!mapper.empty())
      {
        json << ", \"mapper_frame_seconds\": " << gpuSeconds
             << ", \"hit_mask_mismatches\": " << maskMismatch
             << ", \"mapper_against_reference\": {\"rmse\": " << mapperAgainstReference.RMSE
             << ", \"mae\": " << mapperAgainstReference.MAE << "}";
        if (floatCopyMismatch >= 0)
        {
          json << ", \"float_copy_against_reference\": {\"rmse\": "
               << floatCopyAgainstReference.RMSE << ", \"mae\": " << floatCopyAgainstReference.MAE
               << ", \"hit_mask_mismatches\": " << floatCopyMismatch << "}";
        }
      }
      json << ", \"png\": \"" << png << "\", \"rows\": [";
      for (size_t r = 0; r < rows.size(); ++r)
      {
        const Row& row = rows[r];
        json << (r ? ", " : "") << "{\"row\": \"" << row.Name << "\"";
        if (!row.Exact)
        {
          json << ", \"exact_mae\": " << row.AgainstExact.MAE
               << ", \"exact_bias\": " << row.AgainstExact.MeanSigned;
        }
        json << ", \"raytraced_mae\": " << row.AgainstRays.MAE
             << ", \"raytraced_bias\": " << row.AgainstRays.MeanSigned
             << ", \"raytraced_r\": " << row.AgainstRays.Pearson << "}";
      }
      json << "]}";
    }
    else
    {
      std::printf("\n%s, isovalue %g: %d surface pixels of %d x %d, reference %.1f s", name.c_str(),
        isovalue, hits, size, size, cpuSeconds);
      if (!mapper.empty())
      {
        std::printf(", mapper %.3f s/frame; mapper - reference RMSE %.4f, %d pixels where only "
                    "one has a surface",
          gpuSeconds, mapperAgainstReference.RMSE, maskMismatch);
        if (floatCopyMismatch >= 0)
        {
          std::printf(
            "; as float: RMSE %.4f, %d pixels", floatCopyAgainstReference.RMSE, floatCopyMismatch);
        }
      }
      std::printf("\n  %-28s %10s %10s %10s %10s %8s\n", "sampling, estimator", "MAE exact",
        "bias exact", "MAE rays", "bias rays", "r rays");
      for (const Row& row : rows)
      {
        if (row.Exact)
        {
          std::printf("  %-28s %10s %10s", row.Name.c_str(), "", "");
        }
        else
        {
          std::printf("  %-28s %10.4f %+10.4f", row.Name.c_str(), row.AgainstExact.MAE,
            row.AgainstExact.MeanSigned);
        }
        std::printf(" %10.4f %+10.4f %8.3f%s\n", row.AgainstRays.MAE, row.AgainstRays.MeanSigned,
          row.AgainstRays.Pearson, row.Default ? "  (default)" : "");
      }
      std::printf("  picture: %s\n", png.c_str());
    }
    allRows.push_back(rows);
  }

  // The medians over the cases: what the defaults are chosen by.
  if (!allRows.empty())
  {
    if (options.Json)
    {
      json << "\n  ],\n  \"medians\": [";
    }
    else
    {
      std::printf("\nMedians over %zu cases\n  %-28s %10s %10s %10s %10s\n", allRows.size(),
        "sampling, estimator", "MAE exact", "bias exact", "MAE rays", "r rays");
    }
    for (size_t r = 0; r < rowTemplate.size(); ++r)
    {
      std::vector<double> maeExact, biasExact, maeRays, rRays;
      for (const std::vector<Row>& rows : allRows)
      {
        maeExact.push_back(rows[r].AgainstExact.MAE);
        biasExact.push_back(rows[r].AgainstExact.MeanSigned);
        maeRays.push_back(rows[r].AgainstRays.MAE);
        rRays.push_back(rows[r].AgainstRays.Pearson);
      }
      const Row& row = rowTemplate[r];
      if (options.Json)
      {
        json << (r ? ", " : "") << "{\"row\": \"" << row.Name << "\"";
        if (!row.Exact)
        {
          json << ", \"exact_mae\": " << Median(maeExact)
               << ", \"exact_bias\": " << Median(biasExact);
        }
        json << ", \"raytraced_mae\": " << Median(maeRays) << ", \"raytraced_r\": " << Median(rRays)
             << "}";
      }
      else if (row.Exact)
      {
        std::printf("  %-28s %10s %10s %10.4f %10.3f\n", row.Name.c_str(), "", "", Median(maeRays),
          Median(rRays));
      }
      else
      {
        std::printf("  %-28s %10.4f %+10.4f %10.4f %10.3f%s\n", row.Name.c_str(), Median(maeExact),
          Median(biasExact), Median(maeRays), Median(rRays), row.Default ? "  (default)" : "");
      }
    }
    if (options.Json)
    {
      json << "]";
    }
  }
  if (!options.Json && !options.NoDvr)
  {
    failures += options.OpenOnly ? 0 : RunDvrTable(options, gpu);
    failures += RunOpenSurfaceTable(options, gpu);
  }
  if (options.Json)
  {
    json << (allRows.empty() ? "\n  ]" : "") << "\n}\n";
    std::printf("%s", json.str().c_str());
  }
  return failures == 0 ? 0 : 1;
}
} // namespace

int main(int argc, char* argv[])
{
  return vtkVarianceOcclusionCliProgram::Run("vtkVarianceOcclusionFidelityReport", argc, argv, Run,
    vtkVarianceOcclusionCliProgram::MessagesOneLine);
}
