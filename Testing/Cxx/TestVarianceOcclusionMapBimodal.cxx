// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Paper section 3.4: for a volume of exactly two values d1 < d2, Chebyshev's
// one-sided bound on the map is exact. Normalised, d1 -> 0 and d2 -> 1, the
// moments of every voxel are M1 = M2 = p, the blurred fraction of d2-voxels,
// so at t = 1: var = p - p^2 and var / (var + (1 - p)^2) = p. The test
// evaluates the bound on every voxel of every level of the built map and
// compares it with the blurred indicator from the brute-force reference.
//
// Float32 cancellation: var = M2 - M1^2 is evaluated from two stored floats.
// Where p is close to 1 the true variance p (1 - p) is as small as the
// rounding of M2 - M1^2 could be, and the bound 1 / (1 + (1 - p)^2 / var)
// would then be as uncertain as var is. It does not happen here: the values
// are 0 and 1 (or 1 less one ulp, see the scale rounding in the class), so
// x^2 == x and M1 and M2 go through the same float operations; their
// roundings are the same and M2 - M1^2 keeps only the rounding of M1^2. The
// test reports the worst error of the bound evaluated in double from the
// stored floats (what the map holds) and in float (what a shader computes),
// asserts 1e-4 on both, and prints the smallest 1 - p below 1 it met to show
// how close to that cancellation the data came (measured: about 2e-7 worst
// error with 1 - p down to 4e-8).

#include "vtkVarianceOcclusionTestBimodal.h"

int TestVarianceOcclusionMapBimodal(int, char*[])
{
  return vtkVarianceOcclusionTest::Bimodal::RunCases(vtkVarianceOcclusionTest::BuildLevelsOnCPU)
    ? 0
    : 1;
}
