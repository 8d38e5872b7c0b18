# RTB: testbed for the modal approximate model and shape controller of a deployable antenna reflector,
# checked against an independent Simbody truth plant.
cmake_minimum_required(VERSION 3.25)
project(RTB VERSION 0.1.0 LANGUAGES C CXX Fortran)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RTB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RTB_BENCHMARKS "Build the Google Benchmark programs" ON)

# cmake/rtb_target.cmake: rtb_warnings() and rtb_uses_simbody(), which gives every target that includes Simbody
# -UNDEBUG (Debian's libSimTK* were built without NDEBUG, [SIMBODY-701] in docs/references.md) and C++17.
include(cmake/rtb_target.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)

enable_testing()

# One library per part; a part is built when its folder has a CMakeLists.txt.
foreach(part core lqr thermal bodies reflector render rf verify)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
add_subdirectory(tests)
if(RTB_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
