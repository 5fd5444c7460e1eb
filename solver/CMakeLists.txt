# The core: geometry, ray casting, photometry, kernels, interaction meshes, shooting. No VTK.
file(GLOB_RECURSE IMRAD_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(imrad_solver STATIC ${IMRAD_SOLVER_SOURCES})
imrad_target(imrad_solver)
imrad_stage_headers(imrad_solver PUBLIC solver)
target_link_libraries(imrad_solver PUBLIC Eigen3::Eigen TBB::tbb PRIVATE embree CGAL::CGAL)
