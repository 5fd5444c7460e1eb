# Who may include whom, checked by the compiler. Each library's headers are staged as links
# under build/include/<target>/, and a target sees only its own stage and those of the
# libraries it links (PUBLIC include directories propagate along target_link_libraries).
# An include of a folder a target may not use therefore fails to build:
#   imrad_solver   solver/                       (no io, viz, apps)
#   imrad_io       io/scene, photometry, state, output, input_error.hpp  (+ solver)
#   imrad_io_vtk   io/vtk                        (+ io, solver; VTK and OpenEXR)
#   imrad_viz      viz/                          (+ io_vtk, io, solver)
#   imrad          apps/                         (+ everything)
function(imrad_stage_headers target scope)
  set(stage ${PROJECT_BINARY_DIR}/include/${target})
  foreach(item ${ARGN})
    get_filename_component(parent ${stage}/${item} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT EXISTS ${stage}/${item})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${item} ${stage}/${item} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(${target} ${scope} ${stage})
endfunction()
