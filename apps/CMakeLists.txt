file(GLOB_RECURSE IMRAD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(imrad ${IMRAD_APP_SOURCES})
imrad_target(imrad)
imrad_stage_headers(imrad PRIVATE apps)
target_link_libraries(imrad PRIVATE imrad_solver imrad_io imrad_io_vtk imrad_viz CLI11::CLI11
                      fmt::fmt nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS imrad MODULES ${VTK_LIBRARIES})
target_compile_definitions(imrad PRIVATE IMRAD_VERSION="${PROJECT_VERSION}")

# viz/paraview/open_in_paraview.py, which every output folder gets a copy of, as a C++ string.
set(IMRAD_PARAVIEW_SCRIPT ${PROJECT_SOURCE_DIR}/viz/paraview/open_in_paraview.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${IMRAD_PARAVIEW_SCRIPT})
file(READ ${IMRAD_PARAVIEW_SCRIPT} IMRAD_PARAVIEW_SCRIPT_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/paraview_script.inc
     CONTENT "R\"imrad_py(@IMRAD_PARAVIEW_SCRIPT_TEXT@)imrad_py\"\n" @ONLY)
target_include_directories(imrad PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
