// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkVarianceOcclusionViewerLoading.h
 * @brief   The viewer's input: a volume file read, or the synthetic scene, and its isovalue.
 *
 * A file's header is checked before a VTK reader sees it
 * (vtkVarianceOcclusionCheckVolumeHeader), against a memory budget; what
 * the readers write to std::cout and std::cerr themselves is held back and
 * explains a failure; a volume with no isosurface is refused.
 *
 * @sa
 * vtkVarianceOcclusionViewerOptions.h vtkVarianceOcclusionVolumeHeaderCheck.h
 */
#ifndef vtkVarianceOcclusionViewerLoading_h
#define vtkVarianceOcclusionViewerLoading_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <string>

struct vtkVarianceOcclusionViewerOptions;

/// What was loaded: the volume (after --mask-above), its name and range.
struct vtkVarianceOcclusionViewerVolume
{
  vtkSmartPointer<vtkImageData> Image;
  std::string Name;
  double Range[2] = { 0.0, 0.0 };
  double Seconds = 0.0;
  double NaturalIsovalue = std::nan(""); // the synthetic scene's own surface
};

/**
 * Reads the input, or makes the synthetic scene, showing progress, and
 * refuses what has no isosurface. Returns false with the reason in failure.
 */
bool vtkVarianceOcclusionLoadViewerVolume(const vtkVarianceOcclusionViewerOptions& options,
  vtkVarianceOcclusionViewerVolume& volume, std::string& failure);

/**
 * The isovalue: --isovalue (inside the data range), the synthetic scene's
 * own, or the histogram's; prints which. Returns false with the reason in
 * failure.
 */
bool vtkVarianceOcclusionChooseViewerIsovalue(const vtkVarianceOcclusionViewerOptions& options,
  const vtkVarianceOcclusionViewerVolume& volume, double& isovalue, std::string& failure);

/**
 * The isovalue from the histogram of component 0: the lower of Otsu's two
 * thresholds for three classes.
 */
double vtkVarianceOcclusionAutomaticIsovalue(vtkImageData* image, const double range[2]);

#endif
