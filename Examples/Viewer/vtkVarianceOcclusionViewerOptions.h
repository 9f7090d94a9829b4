// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkVarianceOcclusionViewerOptions.h
 * @brief   The viewer's options, read from the command line and checked.
 *
 * @sa
 * vtkVarianceOcclusionCliArguments vtkVarianceOcclusionViewerLoading.h
 */
#ifndef vtkVarianceOcclusionViewerOptions_h
#define vtkVarianceOcclusionViewerOptions_h

#include "vtkSmartPointer.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include <cmath>
#include <string>
#include <vector>

/// What the command line asks for; the members hold the defaults.
struct vtkVarianceOcclusionViewerOptions
{
  std::string Input;
  double MemoryLimit = 0.0;                     // MiB for the voxels; 0: half the physical memory
  std::vector<double> RawDimensions{ 0, 0, 0 }; // 0: not raw
  int RawType = VTK_UNSIGNED_CHAR;
  std::vector<double> RawSpacing{ 1.0, 1.0, 1.0 };
  int RawHeaderSize = 0;
  bool RawBigEndian = false;
  int SceneResolution = 128;
  double MaskAbove = std::nan("");

  double Isovalue = std::nan("");
  // --blend: isosurface (default) or composite; composite's transfer
  // function is --colormap's, or the preset's (bone by default).
  int Blend = vtkVolumeMapper::ISOSURFACE_BLEND;
  int Preset = -1; // not given: bone
  std::string ColorMap;
  double SampleDistance = 0.0;

  // The occlusion and shadow parameters: vtkVarianceOcclusionParameters'
  // defaults, set from the options.
  vtkSmartPointer<vtkVarianceOcclusionParameters> Parameters =
    vtkSmartPointer<vtkVarianceOcclusionParameters>::New();
  std::vector<double> Light{ -0.4, 1.0, -0.2 };

  int View = vtkVarianceOcclusionVolumeMapper::OutputShaded;
  int Size[2] = { 512, 512 };
  double Azimuth = 35.0;
  double Elevation = 30.0;
  double Zoom = 1.15;
  double Roll = 0.0;
  std::string Output;
  bool Interactive = false;
  std::string Record;
  std::string Play;
  int Frames = 5;
};

/**
 * Fills the options from the command line and checks them before anything
 * is loaded. Returns -1 to go on, or the exit status after printing the
 * help or the error.
 */
int vtkVarianceOcclusionParseViewerOptions(
  int argc, char* argv[], vtkVarianceOcclusionViewerOptions& options);

#endif
