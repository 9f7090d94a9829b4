// Fidelity report: how close is the variance occlusion map's ambient
// occlusion to the ground truth, and how close is the GPU mapper to the map?
//
// For each case (a scan and an isovalue) it renders, from the same camera and
// at the same image size:
//  - "mapper": vtkVarianceOcclusionVolumeMapper in occlusion-only output
//    (grey = 1 - occlusion), read back from the window;
//  - "map": the same formula on the CPU (vtkVarianceOcclusionReferenceRenderer's
//    MapOcclusion);
//  - "neighbourhood": the exact Gaussian-weighted fraction of occluding voxels
//    that the map approximates (NeighbourhoodOcclusion);
//  - "raytraced": cosine-weighted ray-traced ambient occlusion
//    (RayTracedOcclusion), the ground truth of section 3.1.
// and prints, per pair (A, B) over the pixels where both have a surface: the
// RMSE, the MAE, the largest |A - B|, the fraction of pixels with
// |A - B| > 0.1, the mean signed
// error mean(A - B) and Pearson's r. map-neighbourhood is the error of
// Chebyshev's bound alone; neighbourhood-raytraced the error of the
// neighbourhood model alone; map-raytraced their sum; mapper-map the GPU
// implementation's. A ray that enters the volume inside the surface is, in
// the reference as in the mapper (and VTK), shaded at its first crossing.
//
// It writes <output>/fidelity-<case>.png: side by side, the mapper (when
// rendered), map, neighbourhood and ray-traced occlusion (grey = 1 -
// occlusion, no surface dark blue), then heat maps of map - neighbourhood,
// map - raytraced and (when rendered) mapper - map (blue negative, white 0,
// red positive, saturating at +-0.5).
//
// Usage: vtkVarianceOcclusionFidelityReport [--data DIR] [--size N]
//   [--rays N] [--output DIR] [--threshold half-voxel|isovalue|VALUE]
//   [--bound chebyshev|hamburger] [--levels N] [--combine max|average]
//   [--cpu-only] [--json] [name:isovalue ...]
// The default cases are engine:80 bunny:1500 foot:40 foot:120 headsq:500
// headsq:1150 from ../shared/data beside the project. The mapper needs an X
// display (run under xvfb-run); without DISPLAY, or with --cpu-only, only the
// CPU pairs are reported. Bunny voxels >= 60000 (outside the scanner's field
// of view) are set to 0, air, before anything else.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"
#include "vtkVarianceOcclusionVolumeMapper.h"
#include "vtkVarianceOcclusionExampleProperty.h"

#include "vtkVarianceOcclusionCliArguments.h"
#include "vtkVarianceOcclusionCliProgram.h"
#include "vtkVarianceOcclusionCliWords.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageThreshold.h"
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
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Mapper = vtkVarianceOcclusionVolumeMapper;

struct Options
{
  std::string DataDirectory; // --data
  std::string OutputDirectory = ".";
  int Size = 128; // pixels of each square panel
  int Rays = 256;
  // The mapper's and the reference's, which number their modes alike.
  int ThresholdMode = Mapper::ThresholdHalfVoxelBelow;
  double ThresholdValue = 0.0; // of ThresholdFixedValue
  int Levels = 4;
  int Combine = Mapper::CombineMaximum;
  int Bound = Mapper::BoundChebyshev; // the mapper's only: the CPU map is Chebyshev's
  bool CpuOnly = false;
  bool Json = false;
  std::vector<std::pair<std::string, double>> Cases;
};

struct Metrics
{
  std::string Name;
  int Pixels = 0;
  double RMSE = 0.0, MAE = 0.0, Largest = 0.0, FractionOver = 0.0, MeanSigned = 0.0, Pearson = 0.0;
};

/// The statistics of a - b over the pixels where mask is set.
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

/// A camera looking at the volume's centre from the front, above and to the
/// right, framing its bounding sphere.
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
  const double length = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
    direction[2] * direction[2]);
  const double angle = 30.0;
  const double distance = 0.7 * radius / std::sin(0.5 * angle * 3.14159265358979 / 180.0);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + distance * direction[0] / length,
    centre[1] + distance * direction[1] / length, centre[2] + distance * direction[2] / length);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(angle);
  camera->SetClippingRange(std::max(1e-3 * distance, distance - 1.5 * radius), distance + 1.5 * radius);
}

/// The mapper's occlusion-only picture: 1 - grey where the pixel is grey, and
/// the mask of those pixels (the background is magenta).
bool RenderMapper(vtkImageData* volume, vtkCamera* camera, const Options& options, double isovalue,
  double sampleDistance, std::vector<float>& occlusion, std::vector<bool>& mask, double& seconds)
{
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(volume);
  mapper->SetSampleDistance(sampleDistance);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetOutputModeToOcclusionOnly();
  mapper->SetOcclusionThresholdMode(options.ThresholdMode);
  mapper->SetOcclusionThresholdValue(options.ThresholdValue);
  mapper->SetNumberOfOcclusionLevels(options.Levels);
  mapper->SetOcclusionCombineMode(options.Combine);
  mapper->SetOcclusionBound(options.Bound);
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
    "Compares the mapper's occlusion, the CPU map, the exact neighbourhood and ray-traced\n"
    "occlusion on the scans in --data (name.mha), and writes a picture of each case.\n"
    "Default cases: engine:80 bunny:1500 foot:40 foot:120 headsq:500 headsq:1150.\n");
  args.AddDataDirectory(&options.DataDirectory);
  args.AddString("--output", &options.OutputDirectory, "Folder for the pictures. Default '.'.");
  int size[2] = { options.Size, options.Size };
  args.AddSize("--size", size, 8, 4096, "n (or n,n): image size, square. Default 128.");
  args.AddInteger("--rays", &options.Rays, 1, 1 << 20,
    "Ray-traced occlusion: rays per pixel. Default 256.");
  args.AddThreshold(&options.ThresholdMode, &options.ThresholdValue);
  args.AddLevels(&options.Levels);
  args.AddCombine(&options.Combine);
  args.AddBound(&options.Bound,
    "The mapper's bound: chebyshev (default) or hamburger (four moments). The CPU map "
    "column stays Chebyshev's: compare mapper-neighbourhood with and without.");
  args.AddFlag("--cpu-only", &options.CpuOnly, "Leave the mapper out (no display needed).");
  args.AddFlag("--json", &options.Json, "Print JSON instead of tables.");
  const int status = args.Parse();
  if (status >= 0)
  {
    return status;
  }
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
  return -1;
}

int Run(int argc, char* argv[])
{
  Options options;
  const int exitStatus = ParseOptions(argc, argv, options);
  if (exitStatus >= 0)
  {
    return exitStatus;
  }
  if (options.Cases.empty())
  {
    options.Cases = { { "engine", 80.0 }, { "bunny", 1500.0 }, { "foot", 40.0 },
      { "foot", 120.0 }, { "headsq", 500.0 }, { "headsq", 1150.0 } };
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

  std::ostringstream json;
  using Words = vtkVarianceOcclusionCliWords;
  std::ostringstream threshold;
  if (options.ThresholdMode == Mapper::ThresholdFixedValue)
  {
    threshold << options.ThresholdValue;
  }
  else
  {
    threshold << "\"" << Words::Threshold().GetWord(options.ThresholdMode) << "\"";
  }
  json << "{\n  \"size\": " << options.Size << ",\n  \"rays\": " << options.Rays
       << ",\n  \"bound\": \"" << Words::Bound().GetWord(options.Bound) << "\""
       << ",\n  \"threshold\": " << threshold.str() << ",\n  \"levels\": " << options.Levels
       << ",\n  \"combine\": \"" << Words::Combine().GetWord(options.Combine) << "\""
       << ",\n  \"mapper\": " << (gpu ? "true" : "false") << ",\n  \"cases\": [";
  int failures = 0, reported = 0;
  for (size_t c = 0; c < options.Cases.size(); ++c)
  {
    const std::string& name = options.Cases[c].first;
    const double isovalue = options.Cases[c].second;
    const std::string path = options.DataDirectory + "/" + name + ".mha";
    vtkNew<vtkMetaImageReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
      vtkVarianceOcclusionCliProgram::Warn("cannot read '" + path + "': skipped");
      ++failures;
      continue;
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
    vtkNew<vtkCamera> camera;
    FrameVolume(camera, volume);

    vtkNew<vtkVarianceOcclusionReferenceRenderer> reference;
    reference->SetInputData(volume);
    reference->SetCamera(camera);
    reference->SetImageSize(options.Size, options.Size);
    reference->SetIsovalue(isovalue);
    reference->SetNumberOfRays(options.Rays);
    reference->SetOcclusionThresholdMode(options.ThresholdMode);
    reference->SetOcclusionThresholdValue(options.ThresholdValue);
    reference->SetNumberOfOcclusionLevels(options.Levels);
    reference->SetOcclusionCombineMode(options.Combine);
    reference->ComputeShadowVisibilityOff();
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    reference->Update();
    timer->StopTimer();
    const double cpuSeconds = timer->GetElapsedTime();
    vtkImageData* image = reference->GetOutput();
    const std::vector<float> hitMask = ArrayValues(image, "HitMask");
    const std::vector<float> map = ArrayValues(image, "MapOcclusion");
    const std::vector<float> exact = ArrayValues(image, "NeighbourhoodOcclusion");
    const std::vector<float> rays = ArrayValues(image, "RayTracedOcclusion");
    std::vector<bool> mask(hitMask.size());
    for (size_t p = 0; p < mask.size(); ++p)
    {
      mask[p] = hitMask[p] > 0.5f;
    }

    std::vector<bool> compared(mask.size());
    for (size_t p = 0; p < mask.size(); ++p)
    {
      compared[p] = mask[p];
    }
    std::vector<Metrics> metrics;
    metrics.push_back(Compare("map-neighbourhood", map, exact, compared));
    metrics.push_back(Compare("neighbourhood-raytraced", exact, rays, compared));
    metrics.push_back(Compare("map-raytraced", map, rays, compared));

    std::vector<float> mapper;
    std::vector<bool> mapperMask;
    double gpuSeconds = 0.0;
    int maskMismatch = 0;
    if (gpu &&
      RenderMapper(volume, camera, options, isovalue, reference->GetLastSampleDistance(), mapper,
        mapperMask, gpuSeconds))
    {
      std::vector<bool> both(mask.size());
      for (size_t p = 0; p < mask.size(); ++p)
      {
        both[p] = compared[p] && mapperMask[p];
        maskMismatch += mask[p] != mapperMask[p] ? 1 : 0;
      }
      metrics.push_back(Compare("mapper-map", mapper, map, both));
      metrics.push_back(Compare("mapper-neighbourhood", mapper, exact, both));
      metrics.push_back(Compare("mapper-raytraced", mapper, rays, both));
    }
    else
    {
      mapper.clear();
    }

    // The picture.
    const int size = options.Size;
    const int panels = mapper.empty() ? 5 : 7;
    vtkNew<vtkImageData> picture;
    picture->SetDimensions(panels * size, size, 1);
    picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    unsigned char* pixels = static_cast<unsigned char*>(picture->GetScalarPointer());
    const int stride = panels * size;
    int panel = 0;
    if (!mapper.empty())
    {
      GreyPanel(pixels + 3 * size * panel++, stride, mapper, mapperMask, size);
    }
    GreyPanel(pixels + 3 * size * panel++, stride, map, mask, size);
    GreyPanel(pixels + 3 * size * panel++, stride, exact, mask, size);
    GreyPanel(pixels + 3 * size * panel++, stride, rays, mask, size);
    HeatPanel(pixels + 3 * size * panel++, stride, map, exact, compared, size);
    HeatPanel(pixels + 3 * size * panel++, stride, map, rays, compared, size);
    if (!mapper.empty())
    {
      std::vector<bool> both(mask.size());
      for (size_t p = 0; p < mask.size(); ++p)
      {
        both[p] = compared[p] && mapperMask[p];
      }
      HeatPanel(pixels + 3 * size * panel++, stride, mapper, map, both, size);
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
      vtkVarianceOcclusionCliProgram::Warn("cannot write '" + png + "'");
      ++failures;
    }

    int hits = 0;
    for (bool m : mask)
    {
      hits += m ? 1 : 0;
    }
    if (options.Json)
    {
      json << (reported++ ? "," : "") << "\n    {\"name\": \"" << name
           << "\", \"isovalue\": " << isovalue << ", \"hits\": " << hits
           << ", \"reference_seconds\": " << cpuSeconds;
      if (!mapper.empty())
      {
        json << ", \"mapper_frame_seconds\": " << gpuSeconds
             << ", \"hit_mask_mismatches\": " << maskMismatch;
      }
      json << ", \"png\": \"" << png << "\", \"pairs\": {";
      for (size_t m = 0; m < metrics.size(); ++m)
      {
        const Metrics& x = metrics[m];
        json << (m ? ", " : "") << "\"" << x.Name << "\": {\"pixels\": " << x.Pixels
             << ", \"rmse\": " << x.RMSE << ", \"mae\": " << x.MAE
             << ", \"fraction_over_0.1\": " << x.FractionOver
             << ", \"max_abs_error\": " << x.Largest
             << ", \"mean_signed_error\": " << x.MeanSigned << ", \"pearson_r\": " << x.Pearson
             << "}";
      }
      json << "}}";
    }
    else
    {
      std::printf("\n%s, isovalue %g: %d surface pixels of %d x %d, reference %.1f s",
        name.c_str(), isovalue, hits, size, size, cpuSeconds);
      if (!mapper.empty())
      {
        std::printf(", mapper %.3f s/frame, %d pixels where only one has a surface", gpuSeconds,
          maskMismatch);
      }
      std::printf("\n  %-24s %7s %7s %7s %7s %9s %8s %7s\n", "pair (A - B)", "pixels", "RMSE",
        "MAE", "max", ">0.1", "mean A-B", "r");
      for (const Metrics& x : metrics)
      {
        std::printf("  %-24s %7d %7.4f %7.4f %7.4f %8.1f%% %+8.4f %7.3f\n", x.Name.c_str(),
          x.Pixels, x.RMSE, x.MAE, x.Largest, 100.0 * x.FractionOver, x.MeanSigned, x.Pearson);
      }
      std::printf("  picture: %s\n", png.c_str());
    }
  }
  if (options.Json)
  {
    json << "\n  ]\n}\n";
    std::printf("%s", json.str().c_str());
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace

int main(int argc, char* argv[])
{
  return vtkVarianceOcclusionCliProgram::Run("vtkVarianceOcclusionFidelityReport", argc, argv, Run,
    vtkVarianceOcclusionCliProgram::MessagesOneLine);
}
