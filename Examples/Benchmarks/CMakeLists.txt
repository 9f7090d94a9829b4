# Prints build times of the map against a bandwidth floor and stock VTK
# filters. Not a test: nothing here is timed by ctest.
add_executable(vtkVarianceOcclusionMapBenchmark vtkVarianceOcclusionMapBenchmark.cxx)
target_link_libraries(vtkVarianceOcclusionMapBenchmark PRIVATE
  VTK::RenderingVarianceOcclusion VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::ImagingCore VTK::ImagingGeneral VTK::ImagingMath VTK::IOImage)
# Where to find ../shared/data by default.
target_compile_definitions(vtkVarianceOcclusionMapBenchmark PRIVATE
  "VARIANCE_OCCLUSION_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
vtk_module_autoinit(TARGETS vtkVarianceOcclusionMapBenchmark
  MODULES VTK::RenderingVarianceOcclusion VTK::IOImage)
