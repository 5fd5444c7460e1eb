# Fast suites run by scripts/test (ctest -LE slow); suites labelled "slow" run on demand.
# Test helpers are included as "tests/..."; each suite sees the libraries it links and no other.
add_library(imrad_test_headers INTERFACE)
imrad_stage_headers(imrad_test_headers INTERFACE tests)

function(imrad_test_suite name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  imrad_target(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} imrad_test_headers GTest::gtest GTest::gtest_main)
  if(IMRAD_PCH)
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h>)
  endif()
  target_compile_definitions(${name} PRIVATE IMRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             IMRAD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_LABEL)
    set(ARG_LABEL fast)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${ARG_LABEL} TIMEOUT 600)
endfunction()

file(GLOB_RECURSE SOLVER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.cpp)
imrad_test_suite(imrad_solver_tests SOURCES ${SOLVER_TESTS} LIBS imrad_solver)

# Global-illumination physics against closed forms: seconds in Release, too slow under ASan
# (where scripts/test leaves the suite out of the build, IMRAD_PHYSICS_TESTS=OFF).
option(IMRAD_PHYSICS_TESTS "Build the physics suite (label physics)" ON)
if(IMRAD_PHYSICS_TESTS)
  file(GLOB_RECURSE PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver_physics/*.cpp)
  imrad_test_suite(imrad_solver_physics_tests SOURCES ${PHYSICS_TESTS} LIBS imrad_solver LABEL physics)
endif()

# io without VTK (scene, photometry, state, output): also built in the sanitizer build.
set(IO_TESTS)
foreach(folder scene photometry state output)
  file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/${folder}/*.cpp)
  list(APPEND IO_TESTS ${tests})
endforeach()
imrad_test_suite(imrad_io_tests SOURCES ${IO_TESTS} LIBS imrad_io imrad_solver)

if(IMRAD_WITH_VTK)
  file(GLOB_RECURSE IO_VTK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/vtk/*.cpp)
  imrad_test_suite(imrad_io_vtk_tests SOURCES ${IO_VTK_TESTS}
                   LIBS imrad_io_vtk imrad_io imrad_solver ${VTK_LIBRARIES})
  if(TARGET imrad_io_vtk_tests)
    vtk_module_autoinit(TARGETS imrad_io_vtk_tests MODULES ${VTK_LIBRARIES})
  endif()
endif()

if(IMRAD_WITH_VTK AND IMRAD_WITH_APPS)
  # The viewer: PVD parsing, camera and colour choices, and off-screen screenshots through the
  # imrad command (those skip without an X display; scripts/test runs them under xvfb-run).
  file(GLOB_RECURSE VIZ_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viz/*.cpp)
  # imrad render casts rays with Embree and draws its PNG without X: a fast suite of its own.
  set(RENDER_TESTS ${VIZ_TESTS})
  list(FILTER RENDER_TESTS INCLUDE REGEX "/render_[^/]*_test\\.cpp$")
  list(FILTER VIZ_TESTS EXCLUDE REGEX "/render_[^/]*_test\\.cpp$")
  imrad_test_suite(imrad_render_tests SOURCES ${RENDER_TESTS}
                   LIBS imrad_viz imrad_io_vtk imrad_io imrad_solver ${VTK_LIBRARIES})
  if(TARGET imrad_render_tests)
    vtk_module_autoinit(TARGETS imrad_render_tests MODULES ${VTK_LIBRARIES})
    target_compile_definitions(imrad_render_tests PRIVATE IMRAD_EXE="$<TARGET_FILE:imrad>")
    add_dependencies(imrad_render_tests imrad)
  endif()
  imrad_test_suite(imrad_viz_tests SOURCES ${VIZ_TESTS}
                   LIBS imrad_viz imrad_io_vtk imrad_io imrad_solver ${VTK_LIBRARIES} LABEL viz)
  if(TARGET imrad_viz_tests)
    vtk_module_autoinit(TARGETS imrad_viz_tests MODULES ${VTK_LIBRARIES})
    target_compile_definitions(imrad_viz_tests PRIVATE IMRAD_EXE="$<TARGET_FILE:imrad>")
    add_dependencies(imrad_viz_tests imrad)
  endif()

  # Every output file opened as ParaView opens it (viz/paraview/check_outputs.py): with pvpython
  # when it is installed, else with python3-vtk9's XML readers (Debian's paraview package
  # conflicts with libvtk9-dev, docs/user/paraview.md), so the check always runs.
  # scripts/paraview unpacks Debian's ParaView into build/paraview (its packages conflict
  # with python3-vtk9); an installed pvpython is the fallback.
  find_program(IMRAD_PVPYTHON pvpython PATHS ${PROJECT_SOURCE_DIR}/build/paraview NO_DEFAULT_PATH)
  find_program(IMRAD_PVPYTHON pvpython)
  find_program(IMRAD_VTK_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(IMRAD_PVPYTHON)
    set(IMRAD_CHECK_PYTHON ${IMRAD_PVPYTHON})
  else()
    set(IMRAD_CHECK_PYTHON ${IMRAD_VTK_PYTHON})
  endif()
  if(IMRAD_CHECK_PYTHON)
    set(PARAVIEW_WORK ${CMAKE_CURRENT_BINARY_DIR}/paraview_check)
    add_test(NAME ParaView.OpensEveryOutputFile
             COMMAND ${IMRAD_CHECK_PYTHON} ${PROJECT_SOURCE_DIR}/viz/paraview/check_outputs.py
                     --imrad $<TARGET_FILE:imrad>
                     --scene ${PROJECT_SOURCE_DIR}/data/scenes/office_downlights.json
                     --work ${PARAVIEW_WORK} --every 3)
    set_tests_properties(ParaView.OpensEveryOutputFile PROPERTIES LABELS paraview TIMEOUT 600
                         FIXTURES_SETUP paraview_output)
    # Every field after each dynamic change (move, remove, add, sun, ...): finite, non-negative
    # illuminances and luminances in result.vtm, interaction_meshes.vtm and every time step.
    add_test(NAME ParaView.EveryFieldStaysPhysicalAfterTheChanges
             COMMAND ${IMRAD_CHECK_PYTHON} ${PROJECT_SOURCE_DIR}/viz/paraview/check_outputs.py
                     --imrad $<TARGET_FILE:imrad>
                     --scene ${PROJECT_SOURCE_DIR}/data/scenes/daylit_office_changes.json
                     --work ${CMAKE_CURRENT_BINARY_DIR}/paraview_check_changes --every 0)
    set_tests_properties(ParaView.EveryFieldStaysPhysicalAfterTheChanges PROPERTIES
                         LABELS paraview TIMEOUT 600 FIXTURES_SETUP paraview_changes_output)
    if(IMRAD_PVPYTHON)
      add_test(NAME ParaView.FiguresScript
               COMMAND ${IMRAD_PVPYTHON} ${PROJECT_SOURCE_DIR}/viz/paraview/imrad_figures.py
                       ${PARAVIEW_WORK}/out --layer downlights -o ${PARAVIEW_WORK}/figures)
    else()
      add_test(NAME ParaView.FiguresScript
               COMMAND ${IMRAD_VTK_PYTHON} -c "import ast, sys; ast.parse(open(sys.argv[1]).read())"
                       ${PROJECT_SOURCE_DIR}/viz/paraview/imrad_figures.py)
    endif()
    set_tests_properties(ParaView.FiguresScript PROPERTIES LABELS paraview TIMEOUT 600
                         FIXTURES_REQUIRED paraview_output)
    # The script written into every output folder, run as a user runs it: a linear scale for
    # the office's downlights (E_total within 100:1), a log scale for the sun's patches beside
    # its faint spill (E_sun over 1000:1).
    if(IMRAD_PVPYTHON)
      add_test(NAME ParaView.OpenInParaViewScriptLinear
               COMMAND ${IMRAD_PVPYTHON} ${PARAVIEW_WORK}/out/open_in_paraview.py
                       --screenshot ${PARAVIEW_WORK}/figures/open_in_paraview.png)
      set_tests_properties(ParaView.OpenInParaViewScriptLinear PROPERTIES LABELS paraview
                           TIMEOUT 600 FIXTURES_REQUIRED paraview_output
                           PASS_REGULAR_EXPRESSION "E_total \\(lux\\), linear scale")
      add_test(NAME ParaView.OpenInParaViewScriptLog
               COMMAND ${IMRAD_PVPYTHON}
                       ${CMAKE_CURRENT_BINARY_DIR}/paraview_check_changes/out/open_in_paraview.py
                       --screenshot ${CMAKE_CURRENT_BINARY_DIR}/paraview_check_changes/open.png)
      set_tests_properties(ParaView.OpenInParaViewScriptLog PROPERTIES LABELS paraview
                           TIMEOUT 600 FIXTURES_REQUIRED paraview_changes_output
                           PASS_REGULAR_EXPRESSION "E_total \\(lux\\), log scale")
    endif()
  endif()

  # End-to-end tests of the imrad command (exit codes, files written, probe accuracy).
  file(GLOB_RECURSE APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
  imrad_test_suite(imrad_app_tests SOURCES ${APP_TESTS}
                   LIBS imrad_io_vtk imrad_io imrad_solver nlohmann_json::nlohmann_json
                        Eigen3::Eigen ${VTK_LIBRARIES})
  if(TARGET imrad_app_tests)
    target_compile_definitions(imrad_app_tests PRIVATE IMRAD_EXE="$<TARGET_FILE:imrad>")
    add_dependencies(imrad_app_tests imrad)
  endif()
endif()

if(IMRAD_FUZZ)
  add_subdirectory(fuzz)
endif()

# The include graph between folders (scripts/check_layers.py): no cycle inside solver/, io/, viz/.
find_program(IMRAD_PYTHON3 python3)
if(IMRAD_PYTHON3)
  add_test(NAME Layers.NoFolderIncludesOneThatIncludesItBack
           COMMAND ${IMRAD_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Layers.NoFolderIncludesOneThatIncludesItBack PROPERTIES LABELS fast)
endif()
