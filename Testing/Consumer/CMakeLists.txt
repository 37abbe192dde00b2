# A project outside TFD that uses its installed CMake package, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(TFDConsumer LANGUAGES CXX)

find_package(TFD REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel)

add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE TFD::FiltersDesign TFD::Core VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS consumer MODULES TFD::FiltersDesign)
