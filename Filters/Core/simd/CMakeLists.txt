# tfdCoreSimd: the one dispatch header the hand-written vector kernels ask which instruction sets
# the processor has (docs/internals/simd.md states the policy).
add_library(tfdCoreSimd INTERFACE)
target_include_directories(tfdCoreSimd INTERFACE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
install(TARGETS tfdCoreSimd EXPORT TFD)
