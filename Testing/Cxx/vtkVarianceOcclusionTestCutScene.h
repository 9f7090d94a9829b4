// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestCutScene.h
 * @brief Test helper: a floor, a box A and a box B floating beside it,
 * between A and a light from the upper right; with or without B. A
 * clipping plane or a cropping region at x = 0.1 removes B (and the floor
 * past it), so the volume without B, cut the same way, is what the cut
 * volume must look like when cut-away material does not occlude.
 */
#ifndef vtkVarianceOcclusionTestCutScene_h
#define vtkVarianceOcclusionTestCutScene_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

namespace vtkVarianceOcclusionTest
{
/// 80^3 voxels over [-1, 1]^3, 200 inside the shapes and 20 outside.
inline vtkSmartPointer<vtkImageData> Boxes(bool withB)
{
  const int n = 80;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1));
  image->SetOrigin(-1.0, -1.0, -1.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  unsigned char* values = static_cast<unsigned char*>(image->GetScalarPointer());
  auto in = [](double v, double low, double high) { return v >= low && v <= high; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = -1.0 + 2.0 * i / (n - 1), y = -1.0 + 2.0 * j / (n - 1),
                     z = -1.0 + 2.0 * k / (n - 1);
        const bool floor = z < -0.6;
        const bool a = in(x, -0.6, -0.05) && in(y, -0.4, 0.4) && in(z, -0.6, 0.1);
        const bool b = withB && in(x, 0.15, 0.7) && in(y, -0.4, 0.4) && in(z, -0.1, 0.5);
        values[(k * n + j) * n + i] = (floor || a || b) ? 200 : 20;
      }
  return image;
}
} // namespace vtkVarianceOcclusionTest

#endif
