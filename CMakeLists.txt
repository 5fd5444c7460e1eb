cmake_minimum_required(VERSION 3.22)
project(imrad VERSION 0.1.0 LANGUAGES C CXX)  # C: FindMPI, which VTK::mpi needs

# The solver core (solver/) builds and tests without VTK: IMRAD_WITH_VTK=OFF gives exactly that
# build, which is also the one CI runs under ASan+UBSan.
option(IMRAD_WITH_VTK "Build io writers, viewer and the imrad command (needs VTK 9)" ON)
# OFF with IMRAD_WITH_VTK=ON: the VTK and OpenEXR writers and their tests alone (the sanitizer
# build of scripts/test, which runs them under ASan+UBSan).
option(IMRAD_WITH_APPS "Build the viewer and the imrad command (with IMRAD_WITH_VTK)" ON)
option(IMRAD_WERROR "Treat warnings as errors" ON)
option(IMRAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IMRAD_TESTS "Build the GoogleTest suites" ON)
option(IMRAD_FUZZ "Build the libFuzzer targets of the parsers (tests/fuzz; needs clang)" OFF)
if(IMRAD_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "IMRAD_FUZZ needs clang (libFuzzer): CXX=clang++-14 cmake ...")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

include(cmake/warnings.cmake)
include(cmake/layers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

if(IMRAD_WITH_VTK)
  # Debian's VTK exports VTK::mpi, whose link interface needs the MPI targets.
  find_package(MPI COMPONENTS C)
  find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOCore
               RenderingCore RenderingOpenGL2 InteractionStyle RenderingAnnotation
               InteractionWidgets IOImage ChartsCore ViewsContext2D RenderingContextOpenGL2
               RenderingFreeType)
  find_package(OpenEXR 3 REQUIRED)
  if(IMRAD_WITH_APPS)
    find_package(CLI11 REQUIRED)
  endif()
endif()

add_subdirectory(solver)
add_subdirectory(io)
if(IMRAD_WITH_VTK AND IMRAD_WITH_APPS)
  add_subdirectory(viz)
  add_subdirectory(apps)
endif()

if(IMRAD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
