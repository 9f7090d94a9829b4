// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A volume split by a plane: the occluding fraction (M1 of the binary volume)
// at signed distance d along the normal is the Gaussian CDF Phi(-d / sigma),
// sigma = GetLevelSigma(level), at every level's voxel centres. The discrete
// surface sits half a voxel past the last inside voxel. Axis-aligned planes
// along x, y and z, with isotropic and anisotropic (1, 1, 2.5) spacing, and
// half and full start levels. Edges repeat, and the volume is constant near
// them along the normal, so the borders change nothing.
//
// Tolerance: the map's footprint has exactly the variance sigma^2, but it is
// a cascade of sampled Gaussians and [1 2 1]/4 halvings, not a continuous
// Gaussian, so its step response differs from Phi by a little. Measured: at
// most 6.2e-3 (isotropic, level 0, half a voxel from the surface), 5.2e-4
// along the fine axes of anisotropic data (wider, 3-sigma kernels). A sigma
// 10% off changes Phi by up to phi(1) (1 - 1/1.1) = 0.022 (at d = sigma), so
// 0.01 passes the map and fails a wrong width; the test asserts that
// sigma * 1.1 and sigma / 1.1 both fail.

#include "vtkVarianceOcclusionTestHalfSpace.h"

int TestVarianceOcclusionMapHalfSpace(int, char*[])
{
  return vtkVarianceOcclusionTest::HalfSpace::RunCases(vtkVarianceOcclusionTest::BuildLevelsOnCPU)
    ? 0
    : 1;
}
