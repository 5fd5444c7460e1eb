# Readers (scene JSON, OBJ, IES, LDT) need no VTK; the writers of io/output do.
file(GLOB_RECURSE IMRAD_IO_READ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/photometry/*.cpp)
if(NOT IMRAD_IO_READ_SOURCES)
  set(IMRAD_IO_READ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/empty.cpp)
endif()
add_library(imrad_io_read STATIC ${IMRAD_IO_READ_SOURCES})
imrad_target(imrad_io_read)
target_link_libraries(imrad_io_read PUBLIC imrad_solver PRIVATE nlohmann_json::nlohmann_json fmt::fmt)

if(IMRAD_WITH_VTK)
  # state/: the solver state file (binary, no VTK), here for the atomic writer of output/.
  file(GLOB_RECURSE IMRAD_IO_WRITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/output/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/state/*.cpp)
  if(NOT IMRAD_IO_WRITE_SOURCES)
    set(IMRAD_IO_WRITE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/empty.cpp)
  endif()
  add_library(imrad_io_write STATIC ${IMRAD_IO_WRITE_SOURCES})
  imrad_target(imrad_io_write)
  target_link_libraries(imrad_io_write PUBLIC imrad_solver imrad_io_read
                        PRIVATE nlohmann_json::nlohmann_json fmt::fmt ${VTK_LIBRARIES} OpenEXR::OpenEXR)
endif()
