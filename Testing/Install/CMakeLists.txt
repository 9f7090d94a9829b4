# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# A downstream project: find_package(VarianceOcclusion) from an install tree,
# link the module, make a mapper. Built and run by TestVarianceOcclusionInstall.
cmake_minimum_required(VERSION 3.12...3.25)
project(VarianceOcclusionDownstream LANGUAGES CXX)
find_package(VarianceOcclusion REQUIRED)
add_executable(downstream downstream.cxx)
target_link_libraries(downstream PRIVATE VTK::RenderingVarianceOcclusion)
vtk_module_autoinit(TARGETS downstream MODULES VTK::RenderingVarianceOcclusion)
