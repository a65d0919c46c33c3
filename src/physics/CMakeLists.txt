# Header-only: the equations, templated on the dimension D.
add_library(seepPhysics INTERFACE)
target_include_directories(seepPhysics INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/terms)
target_link_libraries(seepPhysics INTERFACE seepSph)
