// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestFidelityCamera.h
 * @brief Test helper: the fidelity report's camera, for the tests that
 * guard its figures.
 */
#ifndef vtkVarianceOcclusionTestFidelityCamera_h
#define vtkVarianceOcclusionTestFidelityCamera_h

#include "vtkCamera.h"
#include "vtkImageData.h"

#include <algorithm>
#include <cmath>

namespace vtkVarianceOcclusionTest
{
/// The volume's centre from the front, above and to the right, framing its
/// bounding sphere (vtkVarianceOcclusionFidelityReport's FrameVolume).
inline void FrameVolume(vtkCamera* camera, vtkImageData* volume)
{
  double bounds[6];
  volume->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double length = std::sqrt(0.45 * 0.45 + 1.0 + 0.4 * 0.4);
  const double direction[3] = { 0.45 / length, -1.0 / length, 0.4 / length };
  const double distance = 0.7 * radius / std::sin(15.0 * 3.14159265358979 / 180.0);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + distance * direction[0], centre[1] + distance * direction[1],
    centre[2] + distance * direction[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(
    std::max(1e-3 * distance, distance - 1.5 * radius), distance + 1.5 * radius);
}
} // namespace vtkVarianceOcclusionTest

#endif
