// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestCompare.h
 * @brief Test helper: comparisons that fail on NaN.
 *
 * std::max(worst, NaN) returns worst and NaN < tolerance is false, so a
 * test that tracks its worst error with std::max passes on NaN. Worse keeps
 * NaN once seen, and every tolerance check written as worst <= tolerance
 * (or worst < tolerance) then fails.
 */
#ifndef vtkVarianceOcclusionTestCompare_h
#define vtkVarianceOcclusionTestCompare_h

#include <cmath>

namespace vtkVarianceOcclusionTest
{
/// The larger of worst and value, NaN winning over any number.
inline double Worse(double worst, double value)
{
  return (std::isnan(worst) || std::isnan(value) || value > worst)
    ? (std::isnan(worst) ? worst : value)
    : worst;
}
} // namespace vtkVarianceOcclusionTest

#endif
