# imrad_io needs no VTK: scene JSON, OBJ/MTL, IES/LDT, the state file, stats.json, CSV, PVD
# and atomic files; it builds and is tested in the sanitizer build. imrad_io_vtk holds the
# writers that need VTK (result.vtm and friends) and OpenEXR.
set(IMRAD_IO_FOLDERS scene photometry state output)
set(IMRAD_IO_SOURCES)
foreach(folder ${IMRAD_IO_FOLDERS})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  list(APPEND IMRAD_IO_SOURCES ${sources})
endforeach()
add_library(imrad_io STATIC ${IMRAD_IO_SOURCES})
imrad_target(imrad_io)
imrad_stage_headers(imrad_io PUBLIC io/scene io/photometry io/state io/output io/input_error.hpp)
find_package(Threads REQUIRED)
target_link_libraries(imrad_io PUBLIC imrad_solver
                      PRIVATE nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

if(IMRAD_WITH_VTK)
  file(GLOB_RECURSE IMRAD_IO_VTK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vtk/*.cpp)
  add_library(imrad_io_vtk STATIC ${IMRAD_IO_VTK_SOURCES})
  imrad_target(imrad_io_vtk)
  imrad_stage_headers(imrad_io_vtk PUBLIC io/vtk)
  target_link_libraries(imrad_io_vtk PUBLIC imrad_io imrad_solver
                        PRIVATE fmt::fmt ${VTK_LIBRARIES} OpenEXR::OpenEXR)
endif()
