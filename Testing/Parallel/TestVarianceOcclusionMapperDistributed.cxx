// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// np processes render one z-slab brick each, with ghost layers, through the
// distributed mapper; process 0 composites the bricks front to back (as
// ParaView's ordered compositing does) and renders the whole volume serially
// with the same camera, then compares. Usage:
//   mpirun -np 2 TestVarianceOcclusionMapperDistributed MODE [options]
// MODE: occlusion (ambient occlusion, no shadows), soft (soft shadows, no
// occlusion), both, hard (hard shadows). Options: --data FILE.mha (else the
// built-in scene, 128^3), --iso VALUE, --size N (300), --ghost G (20),
// --frames F (timed frames after the first), --png PREFIX (write the
// pictures), --no-check (benchmark only), --first-global L (the map's
// FirstGlobalLevel, -1 automatic: the reach rule, every level global with
// soft shadows; 8 the reach rule alone), --headlight (a headlight instead of the
// scene light: isolates VTK's scene-light path), --wavelet N (VTK's
// vtkRTAnalyticSource, N^3 points, instead of the scene), --sample-distance
// S (in voxels, 0.5), --camera X,Y,Z (the eye from the center, in volume
// widths; 1.1,-1.6,0.9), --split-at Z (np 2: the z index where the slabs
// meet), --occlusion-only (the mapper's OutputOcclusionOnly), --composite
// (the composite blend mode: translucent material from --iso minus --band
// (30), opacity 0.15 at --iso and 0.8 at --iso plus twice --band, opacities
// per voxel; both pictures estimate per sample, as a brick does).
// What a correct picture shows: the scene's shapes (ball in a bowl, torus,
// boxes, a slab over a floor) shaded, darker in the concavities and, with
// shadows, under the slab; the composite is the serial picture: no seam or
// crack across the middle of the volume (the slab boundary) and no shadow
// that stops there. With --composite on the wavelet: its translucent
// shells and denser cores, the same across the slabs' shared face.
// The goals (issue 11) are the test's tolerances: mean difference at most
// 0.5/255 and at most 0.1% of pixels off by more than 10/255 in any channel,
// for occlusion, soft and both. Hard shadows follow the stated rule (exact
// for occluders in the brick and its ghost layers, past them the first
// global level at 1/2): its test checks the same goals on a light whose
// shadow rays stay within the ghost width of their receivers' brick, so
// that the rule predicts equality; NaN pixels fail. The composite blend
// mode's layers (CompositeLayerEntryOcclusion) go on across the shared
// face: a layer that began in the brick in front takes the effects of its
// first sample there, found in the ghost layers. Its test holds the same
// goals; a brick that started its layers again at the face measured 0.84%
// of pixels off, along the face (issue 21).

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkExtractVOI.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMPIController.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string Mode = "both";
  std::string Data;
  double Iso = 110.0;
  int Size = 300;
  int Ghost = 20;
  int Frames = 0;
  std::string Png;
  bool Check = true;
  bool Headlight = false;
  int FirstGlobal = -1;
  double SampleDistance = 0.5;           // in voxels
  double Camera[3] = { 1.1, -1.6, 0.9 }; // from the center, in volume widths
  int SplitAt = VTK_INT_MIN;             // the z index where two bricks meet
  bool OcclusionOnly = false;
  int Wavelet = 0;
  bool Composite = false;
  double Band = 30.0; // the composite transfer function's translucent band, below Iso
};

struct View
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVarianceOcclusionVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
};

void Configure(View& v, const Options& o, vtkImageData* data, const double bounds[6])
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  if (o.Composite)
  {
    // Translucent material around the isovalue, nearly opaque above it: the
    // layers that a ray carries across the bricks' shared face.
    color->AddRGBPoint(o.Iso - o.Band, 0.75, 0.45, 0.35);
    color->AddRGBPoint(o.Iso, 0.9, 0.7, 0.55);
    color->AddRGBPoint(o.Iso + 2.0 * o.Band, 1.0, 0.97, 0.9);
    opacity->AddPoint(o.Iso - o.Band, 0.0);
    opacity->AddPoint(o.Iso, 0.15);
    opacity->AddPoint(o.Iso + 2.0 * o.Band, 0.8);
  }
  else
  {
    color->AddRGBPoint(0.0, 0.95, 0.85, 0.65);
    color->AddRGBPoint(65535.0, 0.95, 0.85, 0.65);
    opacity->AddPoint(0.0, 1.0);
    opacity->AddPoint(65535.0, 1.0);
  }
  v.Property->SetColor(color);
  v.Property->SetScalarOpacity(opacity);
  v.Property->ShadeOn();
  v.Property->SetInterpolationTypeToLinear();
  v.Property->SetAmbient(0.35);
  v.Property->SetDiffuse(0.65);
  v.Property->SetSpecular(0.15);
  v.Property->SetSpecularPower(20.0);
  v.Property->GetIsoSurfaceValues()->SetValue(0, o.Iso);
  v.Mapper->SetInputData(data);
  if (o.Composite)
  {
    v.Mapper->SetBlendModeToComposite();
    // A brick estimates per sample; so does the serial picture it is held to.
    v.Mapper->PrecomputeCompositeOcclusionOff();
    v.Mapper->PrecomputeCompositeShadowsOff();
    // The opacities per voxel, not per world unit (the scene is two units wide).
    v.Property->SetScalarOpacityUnitDistance(data->GetSpacing()[0]);
  }
  else
  {
    v.Mapper->SetBlendModeToIsoSurface();
  }
  v.Mapper->SetAutoAdjustSampleDistances(0);
  // Half a voxel, in world units: the scene spans [-1, 1] with 127 voxels
  // per axis, so 0.5 would be 32 voxels a step, which misses thin parts of
  // every shape and cuts the picture into bands.
  const double* spacing = data->GetSpacing();
  v.Mapper->SetSampleDistance(o.SampleDistance * std::min({ spacing[0], spacing[1], spacing[2] }));
  v.Mapper->SetMapBuildModeToCPU();
  if (o.OcclusionOnly)
  {
    v.Mapper->SetOutputModeToOcclusionOnly();
  }
  v.Mapper->GetOcclusionParameters()->SetAmbientOcclusion(
    o.Mode == "occlusion" || o.Mode == "both");
  if (o.Mode == "soft" || o.Mode == "both")
  {
    v.Mapper->GetOcclusionParameters()->SetShadowModeToSoft();
  }
  else if (o.Mode == "hard")
  {
    v.Mapper->GetOcclusionParameters()->SetShadowModeToHard();
  }
  v.Volume->SetMapper(v.Mapper);
  v.Volume->SetProperty(v.Property);
  v.Renderer->AddVolume(v.Volume);
  v.Renderer->SetBackground(0.0, 0.0, 0.0);
  v.Renderer->SetBackgroundAlpha(0.0);
  // One light from above and aside (+z is up: across the slabs' faces), with
  // an ambient color so that shadowed parts stay visible.
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double d = bounds[1] - bounds[0];
  if (o.Mode == "hard")
  {
    // Shadow rays along x, in the plane of the slabs: they stay inside the
    // receiver's brick and its ghost layers.
    light->SetPosition(c[0] + d, c[1], c[2]);
  }
  else
  {
    light->SetPosition(c[0] + 0.3 * d, c[1] - 0.4 * d, c[2] + d);
  }
  light->SetFocalPoint(c);
  light->SetAmbientColor(1.0, 1.0, 1.0);
  if (o.Headlight)
  {
    light->SetLightTypeToHeadlight();
  }
  v.Renderer->AddLight(light);
  v.Window->SetOffScreenRendering(1);
  v.Window->SetAlphaBitPlanes(1);
  v.Window->SetMultiSamples(0);
  v.Window->SetSize(o.Size, o.Size);
  v.Window->AddRenderer(v.Renderer);
  vtkCamera* camera = v.Renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + o.Camera[0] * d, c[1] + o.Camera[1] * d, c[2] + o.Camera[2] * d);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  v.Renderer->ResetCameraClippingRange(const_cast<double*>(bounds));
}

std::vector<unsigned char> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkUnsignedCharArray* a =
    vtkArrayDownCast<vtkUnsignedCharArray>(grab->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
}

void WritePng(const std::vector<unsigned char>& rgba, int size, const std::string& name)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(size, size, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  unsigned char* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < rgba.size() / 4; ++i)
  {
    std::copy_n(&rgba[4 * i], 3, p + 3 * i);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(name.c_str());
  writer->SetInputData(image);
  writer->Write();
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--data")
      o.Data = next();
    else if (a == "--iso")
      o.Iso = std::atof(next().c_str());
    else if (a == "--size")
      o.Size = std::atoi(next().c_str());
    else if (a == "--ghost")
      o.Ghost = std::atoi(next().c_str());
    else if (a == "--frames")
      o.Frames = std::atoi(next().c_str());
    else if (a == "--png")
      o.Png = next();
    else if (a == "--first-global")
      o.FirstGlobal = std::atoi(next().c_str());
    else if (a == "--camera")
      std::sscanf(next().c_str(), "%lf,%lf,%lf", o.Camera, o.Camera + 1, o.Camera + 2);
    else if (a == "--wavelet")
      o.Wavelet = std::atoi(next().c_str());
    else if (a == "--occlusion-only")
      o.OcclusionOnly = true;
    else if (a == "--split-at")
      o.SplitAt = std::atoi(next().c_str());
    else if (a == "--sample-distance")
      o.SampleDistance = std::atof(next().c_str());
    else if (a == "--composite")
      o.Composite = true;
    else if (a == "--band")
      o.Band = std::atof(next().c_str());
    else if (a == "--headlight")
      o.Headlight = true;
    else if (a == "--no-check")
      o.Check = false;
    else
      o.Mode = a;
  }

  // Every process reads or makes the whole volume and keeps its brick: the
  // same bricks a split reader (.vti) would give.
  vtkSmartPointer<vtkImageData> volume;
  if (!o.Data.empty())
  {
    if (!vtksys::SystemTools::FileExists(o.Data))
    {
      if (rank == 0)
      {
        std::printf("skipped: %s is missing\n", o.Data.c_str());
      }
      controller->Finalize();
      return 125;
    }
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName(o.Data.c_str());
    reader->Update();
    volume = reader->GetOutput();
  }
  else if (o.Wavelet > 1)
  {
    const int half = o.Wavelet / 2;
    vtkNew<vtkRTAnalyticSource> wavelet;
    wavelet->SetWholeExtent(
      -half, o.Wavelet - half - 1, -half, o.Wavelet - half - 1, -half, o.Wavelet - half - 1);
    wavelet->Update();
    volume = wavelet->GetOutput();
  }
  else
  {
    vtkNew<vtkVarianceOcclusionSceneSource> scene;
    scene->SetResolution(128);
    scene->Update();
    volume = scene->GetOutput();
  }
  int whole[6];
  volume->GetExtent(whole);
  double bounds[6];
  volume->GetBounds(bounds);
  const int slab = (whole[5] - whole[4] + 1) / size / 16 * 16;
  int piece[6] = { whole[0], whole[1], whole[2], whole[3], whole[4] + rank * slab,
    rank == size - 1 ? whole[5] : whole[4] + (rank + 1) * slab };
  if (o.SplitAt != VTK_INT_MIN && size == 2)
  {
    piece[4] = rank == 0 ? whole[4] : o.SplitAt;
    piece[5] = rank == 0 ? o.SplitAt : whole[5];
  }
  int extent[6];
  std::copy_n(piece, 6, extent);
  extent[4] = std::max(whole[4], piece[4] - o.Ghost);
  extent[5] = std::min(whole[5], piece[5] + o.Ghost);
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(volume);
  voi->SetVOI(extent);
  voi->Update();
  vtkNew<vtkImageData> brick;
  brick->ShallowCopy(voi->GetOutput());
  if (!o.Check)
  {
    volume = nullptr; // the benchmark's processes hold their brick only
  }

  int failures = 0;
  {
    View v;
    Configure(v, o, brick, bounds);
    v.Mapper->SetController(controller);
    v.Mapper->SetWholeExtent(whole);
    v.Mapper->SetPieceExtent(piece);
    v.Mapper->GetOcclusionMap()->SetFirstGlobalLevel(o.FirstGlobal);
    controller->Barrier();
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    v.Window->Render();
    timer->StopTimer();
    const double first = timer->GetElapsedTime();
    vtkVarianceOcclusionMap* map = v.Mapper->GetOcclusionMap();
    double frame = 0.0;
    if (o.Frames > 0)
    {
      controller->Barrier();
      timer->StartTimer();
      for (int f = 0; f < o.Frames; ++f)
      {
        v.Renderer->GetActiveCamera()->Azimuth(0.5);
        v.Window->Render();
        controller->Barrier(); // a frame ends when every brick is drawn
      }
      timer->StopTimer();
      frame = timer->GetElapsedTime() / o.Frames;
      // The map build alone, collective: a modified input rebuilds it.
      brick->Modified();
      const int builds = map->GetNumberOfBuilds();
      controller->Barrier();
      timer->StartTimer();
      map->Update();
      timer->StopTimer();
      const double build = timer->GetElapsedTime();
      if (map->GetNumberOfBuilds() != builds + 1)
      {
        std::printf("FAILED: rank %d: the timed map build did not build (%d builds before, %d "
                    "after)\n",
          rank, builds, map->GetNumberOfBuilds());
      }
      double mine[4] = { build, frame, first, 0.0 }, worst[4];
      mine[3] = (brick->GetActualMemorySize() * 1024.0 + map->GetMapMemorySize() +
                  map->GetWorkingMemorySize()) /
        1048576.0;
      controller->Reduce(mine, worst, 4, vtkCommunicator::MAX_OP, 0);
      if (rank == 0)
      {
        std::printf("np %d: map build %.1f ms, frame %.1f ms (first frame %.1f ms), per rank: "
                    "brick+map+buffers %.1f MiB max, first global level %d, map collectives "
                    "%.0f bytes sent per rank, frame collectives 0 bytes (compositing aside)\n",
          size, 1000.0 * worst[0], 1000.0 * worst[1], 1000.0 * worst[2], worst[3],
          map->GetBuiltFirstGlobalLevel(), map->GetCommunicationSize());
      }
      // Back to the compared camera.
      v.Renderer->GetActiveCamera()->Azimuth(-0.5 * o.Frames);
      v.Window->Render();
    }
    if (rank == 0)
    {
      std::printf("first global level %d, ghost width %d, %g bytes sent per map build\n",
        map->GetBuiltFirstGlobalLevel(), map->GetBuiltGhostWidth(), map->GetCommunicationSize());
    }
    // The mapper's default: every level global for soft shadows.
    if (o.Check && o.FirstGlobal < 0 && size > 1 &&
      v.Mapper->GetOcclusionParameters()->GetShadowMode() ==
        vtkVarianceOcclusionParameters::ShadowSoft &&
      map->GetBuiltFirstGlobalLevel() != 0)
    {
      std::printf("FAILED: soft shadows on a distributed volume built first global level %d, "
                  "expected 0 by default\n",
        map->GetBuiltFirstGlobalLevel());
      ++failures;
    }
    if (!o.Check)
    {
      controller->Finalize();
      return 0;
    }
    std::vector<unsigned char> mineImage = Grab(v.Window);
    std::vector<unsigned char> all(rank == 0 ? mineImage.size() * size : 0);
    controller->Gather(mineImage.data(), all.data(), static_cast<vtkIdType>(mineImage.size()), 0);
    if (rank == 0)
    {
      // Front to back: slabs by the distance of their middle to the camera.
      double eye[3];
      v.Renderer->GetActiveCamera()->GetPosition(eye);
      std::vector<int> order(size);
      for (int r = 0; r < size; ++r)
      {
        order[r] = r;
      }
      auto middle = [&](int r)
      {
        const int z0 = whole[4] + r * slab,
                  z1 = r == size - 1 ? whole[5] : whole[4] + (r + 1) * slab;
        return bounds[4] + 0.5 * (z0 + z1 - 2 * whole[4]) * volume->GetSpacing()[2];
      };
      std::sort(order.begin(), order.end(),
        [&](int a, int b) { return std::abs(eye[2] - middle(a)) < std::abs(eye[2] - middle(b)); });
      const size_t n = mineImage.size();
      std::vector<double> composite(n, 0.0);
      for (int r : order)
      {
        const unsigned char* img = all.data() + static_cast<size_t>(r) * n;
        for (size_t p = 0; p < n; p += 4)
        {
          const double behind = 1.0 - composite[p + 3];
          for (int c = 0; c < 4; ++c)
          {
            composite[p + c] += behind * img[p + c] / 255.0;
          }
        }
      }
      std::vector<unsigned char> composed(n);
      for (size_t e = 0; e < n; ++e)
      {
        composed[e] = static_cast<unsigned char>(
          std::lround(255.0 * std::min(1.0, std::max(0.0, composite[e]))));
      }
      // The serial picture of the whole volume, same camera.
      View s;
      Configure(s, o, volume, bounds);
      s.Window->Render();
      std::vector<unsigned char> serial = Grab(s.Window);
      double sum = 0.0;
      size_t off = 0, covered = 0;
      std::vector<unsigned char> difference(n, 255);
      for (size_t p = 0; p < n; p += 4)
      {
        int worst = 0;
        for (int c = 0; c < 3; ++c)
        {
          const int d = std::abs(int(composed[p + c]) - int(serial[p + c]));
          sum += d;
          worst = std::max(worst, d);
        }
        off += worst > 10 ? 1 : 0;
        covered += serial[p + 3] > 0 ? 1 : 0;
        difference[p] = difference[p + 1] = difference[p + 2] =
          static_cast<unsigned char>(std::min(255, 8 * worst));
      }
      const size_t pixels = n / 4;
      const double mean = sum / (3.0 * pixels);
      const double fraction = double(off) / pixels;
      std::printf("%s np=%d vs np=1: mean difference %.3f/255 (goal <= 0.5), %zu of %zu pixels "
                  "(%.3f%%, goal <= 0.1%%) off by more than 10/255; %zu pixels show the volume\n",
        o.Mode.c_str(), size, mean, off, pixels, 100.0 * fraction, covered);
      if (!(mean <= 0.5) || !(fraction <= 0.001) || covered < pixels / 20)
      {
        std::printf("FAILED: %s outside the goals\n", o.Mode.c_str());
        failures = 1;
      }
      if (!o.Png.empty())
      {
        WritePng(composed, o.Size, o.Png + "-np" + std::to_string(size) + ".png");
        WritePng(serial, o.Size, o.Png + "-np1.png");
        WritePng(difference, o.Size, o.Png + "-difference.png");
      }
    }
  }
  controller->Broadcast(&failures, 1, 0);
  if (rank == 0 && failures == 0)
  {
    std::printf("distributed render ok\n");
  }
  controller->Finalize();
  return failures;
}
