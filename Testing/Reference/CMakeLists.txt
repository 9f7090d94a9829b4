# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# VTK::TestingVarianceOcclusion: what the tests, the fidelity report and
# Python compare the mapper with. No OpenGL; the ParaView plugin does not
# load it.
vtk_module_add_module(VTK::TestingVarianceOcclusion
  CLASSES
    vtkVarianceOcclusionReferenceRenderer
    vtkVarianceOcclusionSceneSource)
vtk_module_find_package(PRIVATE CONFIG_MODE PACKAGE glm)
vtk_module_link(VTK::TestingVarianceOcclusion PRIVATE "$<BUILD_INTERFACE:glm::glm>")
