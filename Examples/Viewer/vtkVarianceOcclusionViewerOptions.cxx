// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionViewerOptions.h"
#include "vtkVarianceOcclusionViewerTransfer.h"

#include "vtkVarianceOcclusionCliArguments.h"
#include "vtkVarianceOcclusionCliProgram.h"
#include "vtkVarianceOcclusionCliWords.h"

#include <vtksys/SystemTools.hxx>

//------------------------------------------------------------------------------
int vtkVarianceOcclusionParseViewerOptions(
  int argc, char* argv[], vtkVarianceOcclusionViewerOptions& options)
{
  using Words = vtkVarianceOcclusionCliWords;
  vtkVarianceOcclusionCliArguments args(argc, argv);
  args.AcceptPositionalArguments(true);
  args.SetUsage("Usage: vtkVarianceOcclusionViewer [options] [volume]\n"
                "Renders an isosurface (or, with --blend composite, the volume) with\n"
                "variance occlusion map ambient occlusion and soft shadows.\n"
                "volume: .mha/.mhd, .vti, .nrrd/.nhdr, a DICOM series folder, or raw with\n"
                "--raw-dims. Without one: a synthetic scene of concavities and overhangs.\n");
  args.AddNumber("--memory-limit", &options.MemoryLimit,
    "MiB the input's voxels may take; larger inputs are refused before anything is read. "
    "Default: half the physical memory.");
  args.AddNumbers("--raw-dims", &options.RawDimensions,
    "nx,ny,nz: read the input as raw voxels of these dimensions, x fastest.");
  args.AddWord("--raw-type", Words::RawType(), &options.RawType,
    "Raw voxel type: uint8 (default), int8, uint16, int16, uint32, int32, float, double.");
  args.AddNumbers(
    "--raw-spacing", &options.RawSpacing, "sx,sy,sz: raw voxel spacing. Default 1,1,1.");
  args.AddInteger("--raw-header", &options.RawHeaderSize, 0, VTK_INT_MAX,
    "Bytes to skip at the start of a raw file. Default 0.");
  args.AddFlag("--raw-big-endian", &options.RawBigEndian,
    "Raw voxels are big endian (default little endian).");
  args.AddNumber("--mask-above", &options.MaskAbove,
    "Voxels at or above this value become the lowest value (a scanner's out-of-view mark).");
  args.AddInteger("--scene-resolution", &options.SceneResolution, 8, 1024,
    "Samples per axis of the synthetic scene used when no file is given. Default 128.");
  args.AddNumber("--isovalue", &options.Isovalue,
    "Isovalue in data units. Default: from the histogram (Otsu, 3 classes, lower cut).");
  args.AddNumber("--sample-distance", &options.SampleDistance, 0.0, VTK_DOUBLE_MAX,
    "Ray step in world units. Default: the smallest spacing.");
  args.AddWord("--blend", Words::Blend(), &options.Blend,
    "isosurface (default) or composite (direct volume rendering).");
  args.AddWord("--preset", vtkVarianceOcclusionViewerPresetWords(), &options.Preset,
    vtkVarianceOcclusionViewerPresetHelp());
  args.AddString("--colormap", &options.ColorMap,
    "With --blend composite: a ParaView color map JSON file (Export color map): "
    "RGBPoints in data units, and the opacity from its Points if it has them, else from "
    "--preset.");
  // The parameters' own defaults are where the options start.
  vtkVarianceOcclusionParameters* p = options.Parameters;
  int compositeModel = p->GetCompositeOcclusionModel();
  double opacityLevel = p->GetCompositeOpacityLevel();
  args.AddWord("--composite-model", Words::CompositeModel(), &compositeModel,
    "With --blend composite: what occludes, scalar-moments (default: the scalars' map "
    "above the --opacity-level threshold) or opacity-map (a map of the scalar opacity).");
  args.AddNumber("--opacity-level", &opacityLevel, 0.0, 1.0,
    "With --blend composite and scalar-moments: the fraction, 0 to 1, of the transfer "
    "function's largest scalar opacity above which material occludes. Default 0.5.");
  bool perSampleEffects = false;
  args.AddPerSampleEffects(&perSampleEffects);
  bool noOcclusion = false, viewDependent = false;
  double strength = p->GetOcclusionStrength(), offsetScale = p->GetOcclusionOffsetScale();
  double thresholdValue = p->GetOcclusionThresholdValue(), lightSize = p->GetShadowLightSize();
  double shadowStrength = p->GetShadowStrength();
  int levels = p->GetNumberOfOcclusionLevels(), combine = p->GetOcclusionCombineMode();
  int thresholdMode = p->GetOcclusionThresholdMode(), estimator = p->GetOcclusionEstimator();
  int sampling = p->GetOcclusionSampling(), cones = p->GetNumberOfOcclusionCones();
  int shadowMode = p->GetShadowMode();
  args.AddFlag("--no-occlusion", &noOcclusion, "Turn ambient occlusion off.");
  args.AddNumber("--strength", &strength, 0.0, 1.0, "Occlusion strength, 0 to 1. Default 1.");
  args.AddLevels(&levels);
  args.AddNumber("--offset-scale", &offsetScale, 0.0,
    vtkVarianceOcclusionParameters::MaximumOcclusionOffsetScale,
    "Along the normal: sample offset in units of each level's sigma, 0 to 16. Default 2.");
  args.AddCombine(&combine);
  args.AddThreshold(&thresholdMode, &thresholdValue);
  args.AddEstimator(&estimator);
  args.AddSampling(&sampling, &cones);
  args.AddFlag("--view-dependent", &viewDependent,
    "Along the normal: view-dependent occlusion (normal + view).");
  args.AddWord(
    "--shadows", Words::Shadows(), &shadowMode, "Shadows: none (default), hard or soft.");
  args.AddNumber("--light-size", &lightSize, 0.0,
    vtkVarianceOcclusionParameters::MaximumShadowLightSize,
    "Soft shadows: penumbra width per unit of distance from the occluder. Default 0.1.");
  args.AddNumber(
    "--shadow-strength", &shadowStrength, 0.0, 1.0, "Shadow strength, 0 to 1. Default 1.");
  args.AddNumbers("--light", &options.Light,
    "x,y,z: direction to the light in camera coordinates (x right, y up, z to the viewer). "
    "Default -0.4,1,-0.2 (above, a little left and behind).");
  args.AddWord("--view", Words::View(), &options.View,
    "What to show: shaded (default), occlusion (1 - occlusion as grey) or shadow.");
  args.AddSize(
    "--size", options.Size, 16, 8192, "w,h (or n for n,n): image size. Default 512,512.");
  args.AddNumber("--azimuth", &options.Azimuth,
    "Camera azimuth in degrees about the volume's z axis. Default 35.");
  args.AddNumber("--elevation", &options.Elevation, "Camera elevation in degrees. Default 30.");
  args.AddNumber(
    "--zoom", &options.Zoom, "Camera zoom after fitting the volume, > 0. Default 1.15.");
  args.AddNumber("--roll", &options.Roll,
    "Camera roll in degrees (180 turns data whose z axis points down upright). Default 0.");
  args.AddString("--output", &options.Output,
    "Write a PNG here. Default variance-occlusion.png unless --interactive.");
  args.AddFlag("--interactive", &options.Interactive, "Open a window (h in it lists the keys).");
  args.AddString(
    "--record", &options.Record, "With --interactive: save the mouse and key events to this file.");
  args.AddString("--play", &options.Play,
    "Replay events saved by --record in the window, then write --output and quit.");
  args.AddInteger("--frames", &options.Frames, 0, VTK_INT_MAX,
    "Frames timed after the first one (median printed). Default 5.");
  const int status = args.Parse();
  p->SetAmbientOcclusion(!noOcclusion);
  p->SetOcclusionStrength(strength);
  p->SetNumberOfOcclusionLevels(levels);
  p->SetOcclusionOffsetScale(offsetScale);
  p->SetOcclusionCombineMode(combine);
  p->SetOcclusionThresholdMode(thresholdMode);
  p->SetOcclusionThresholdValue(thresholdValue);
  p->SetOcclusionEstimator(estimator);
  p->SetOcclusionSampling(sampling);
  p->SetNumberOfOcclusionCones(cones);
  p->SetViewDependentOcclusion(viewDependent);
  p->SetShadowMode(shadowMode);
  p->SetShadowLightSize(lightSize);
  p->SetShadowStrength(shadowStrength);
  p->SetCompositeOcclusionModel(compositeModel);
  p->SetCompositeOpacityLevel(opacityLevel);
  p->SetCompositeLayerEntryOcclusion(!perSampleEffects);
  if (status >= 0)
  {
    return status;
  }
  const std::vector<std::string>& inputs = args.GetPositionalArguments();
  if (inputs.size() > 1)
  {
    return vtkVarianceOcclusionCliProgram::Fail(
      "more than one input: '" + inputs[0] + "' and '" + inputs[1] + "'");
  }
  options.Input = inputs.empty() ? "" : inputs[0];

  if (!(options.Zoom > 0))
  {
    return vtkVarianceOcclusionCliProgram::Fail("--zoom expects a number > 0");
  }
  if (options.Blend != vtkVolumeMapper::COMPOSITE_BLEND &&
    (!options.ColorMap.empty() || options.Preset >= 0))
  {
    return vtkVarianceOcclusionCliProgram::Fail("--preset and --colormap need --blend composite");
  }
  // Debian's VTK draws only through X and aborts without a display.
  if (!vtkVarianceOcclusionCliProgram::HasDisplay())
  {
    return vtkVarianceOcclusionCliProgram::FailWithoutDisplay();
  }
  if (!options.Play.empty() && !vtksys::SystemTools::FileExists(options.Play, true))
  {
    return vtkVarianceOcclusionCliProgram::Fail(
      "cannot read the events in '" + options.Play + "': no such file");
  }
  if (options.Output.empty() && !options.Interactive)
  {
    options.Output = "variance-occlusion.png";
  }
  return -1;
}
