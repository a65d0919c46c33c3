# Header-only: kernels, particle sets and the neighbour list, templated on the dimension D.
add_library(seepSph INTERFACE)
target_include_directories(seepSph INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seepSph INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)
