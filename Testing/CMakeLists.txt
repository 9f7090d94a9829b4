add_subdirectory(Cxx)
if (TARGET VarianceOcclusion::Python)
  add_subdirectory(Python)
endif ()
