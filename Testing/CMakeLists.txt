# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(Cxx)
add_subdirectory(Parallel)
# The Python package is wrapped after vtk_module_build has processed these
# tests, so test for what will create it rather than for its target.
if (VARIANCE_OCCLUSION_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  add_subdirectory(Python)
endif ()
