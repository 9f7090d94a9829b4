paraview_add_plugin(VarianceOcclusion
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "0.1"
  MODULES VarianceOcclusion::RemotingVarianceOcclusion
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  XML_DOCUMENTATION OFF)
