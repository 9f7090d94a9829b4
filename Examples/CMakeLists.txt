# Example programs and benchmarks, built against the module.
add_executable(vtkVarianceOcclusionDemo vtkVarianceOcclusionDemo.cxx)
target_link_libraries(vtkVarianceOcclusionDemo PRIVATE VTK::RenderingVarianceOcclusion VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem)
vtk_module_autoinit(TARGETS vtkVarianceOcclusionDemo MODULES VTK::RenderingVarianceOcclusion)
add_subdirectory(Benchmarks)
add_subdirectory(FidelityReport)
