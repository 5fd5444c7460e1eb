# One place for compiler flags shared by every imrad target.
add_library(imrad_flags INTERFACE)
target_compile_options(imrad_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                             -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                             -Wdouble-promotion -Wformat=2)
# (-Wnull-dereference is left out: GCC 12 reports it inside CGAL and Eigen templates.)
if(IMRAD_WERROR)
  target_compile_options(imrad_flags INTERFACE -Werror)
endif()
if(IMRAD_SANITIZE)
  target_compile_options(imrad_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                               -fno-sanitize-recover=undefined)
  target_link_options(imrad_flags INTERFACE -fsanitize=address,undefined)
endif()
# libFuzzer's coverage instrumentation on every imrad target; the fuzz targets (tests/fuzz)
# link its driver with -fsanitize=fuzzer.
if(IMRAD_FUZZ)
  target_compile_options(imrad_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Precompiled headers: Eigen and the standard headers most files include cost 4-7 s of parsing
# per file (measured with g++ 12), about half of a clean build. Off: each file parses its own.
option(IMRAD_PCH "Precompile the common headers of each target" ON)
set(IMRAD_PCH_HEADERS <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <memory>
                      <numbers> <optional> <span> <stdexcept> <string> <vector> <Eigen/Core>
                      <Eigen/Geometry>)

# Third-party headers are included as system headers so their warnings do not fail our build.
function(imrad_target name)
  target_link_libraries(${name} PRIVATE imrad_flags)
  if(IMRAD_PCH)
    target_link_libraries(${name} PRIVATE Eigen3::Eigen)
    target_precompile_headers(${name} PRIVATE ${IMRAD_PCH_HEADERS})
  endif()
endfunction()
