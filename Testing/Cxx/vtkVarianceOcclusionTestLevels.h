// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestLevels.h
 * @brief Test helper: the levels of a map, however they were built.
 *
 * The analytic checks of the map (half-space, bimodal) take the levels
 * from a LevelBuilder, so that one check covers the CPU map
 * (BuildLevelsOnCPU) and the GPU builder (the mapper tests read its
 * textures back into images laid out like the CPU map's levels).
 */
#ifndef vtkVarianceOcclusionTestLevels_h
#define vtkVarianceOcclusionTestLevels_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"
#include "vtkVarianceOcclusionMap.h"

#include <functional>
#include <vector>

namespace vtkVarianceOcclusionTest
{
using Levels = std::vector<vtkSmartPointer<vtkImageData>>;

/// Builds the map of an image with the given map's properties and returns
/// its levels (empty on failure); afterwards the map's plan (sigmas,
/// kernels, normalisation) describes them.
using LevelBuilder = std::function<Levels(vtkVarianceOcclusionMap*, vtkImageData*)>;

/// The CPU map's own levels.
inline Levels BuildLevelsOnCPU(vtkVarianceOcclusionMap* map, vtkImageData* image)
{
  map->SetInputData(image);
  map->Update();
  Levels levels;
  for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
  {
    levels.push_back(map->GetLevel(level));
  }
  return levels;
}
} // namespace vtkVarianceOcclusionTest

#endif
