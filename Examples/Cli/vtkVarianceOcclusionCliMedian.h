// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkVarianceOcclusionCliMedian.h
 * @brief   The median the programs report of their timings.
 */
#ifndef vtkVarianceOcclusionCliMedian_h
#define vtkVarianceOcclusionCliMedian_h

#include <vector>

/// The middle value, or the mean of the two middle ones; 0 for none.
double vtkVarianceOcclusionCliMedian(std::vector<double> values);

#endif
