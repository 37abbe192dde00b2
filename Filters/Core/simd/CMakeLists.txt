# tfdCoreSimd: the dispatch the core asks which instruction sets it may use at run time, and the
# only folder where hand-written vector kernels may live (docs/internals/simd.md).
add_library(tfdCoreSimd STATIC Dispatch.cxx)
set_target_properties(tfdCoreSimd PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(tfdCoreSimd PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_compile_features(tfdCoreSimd PUBLIC cxx_std_17)
if (TFD_SIMD)
  target_compile_definitions(tfdCoreSimd PUBLIC TFD_SIMD_ENABLED)
endif ()
install(TARGETS tfdCoreSimd EXPORT TFD ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
