# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(VarianceOcclusion::RemotingVarianceOcclusion
  CLASSES vtkVarianceOcclusionVolumeRepresentation)
paraview_add_server_manager_xmls(
  XMLS VarianceOcclusionRepresentation.xml)
