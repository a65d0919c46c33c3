# The equations, templated on the dimension D, one folder a subject (headers; three sources
# hold the 2-D rate evaluators, the pass's twelve instances, compiled once for every program, a
# kernel a source so that they build in parallel):
#   terms/            the pair terms of the fused pass, and the list of them
#   rates/            the rate evaluation: neighbour sets, the fused pass, the divergence report
#   walls/            dummy-wall state and impermeability
#   soil/             drag laws and the water's coupling to the fixed soil
#   boundaries/       inlet and outlet buffers
#   timeIntegration/  the integrators and the adaptive time step
add_library(seepPhysics STATIC rates/RateEvaluatorWendlandC6.C rates/RateEvaluatorWendlandC2.C
    rates/RateEvaluatorCubicSpline.C)
target_include_directories(seepPhysics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/terms ${CMAKE_CURRENT_SOURCE_DIR}/rates ${CMAKE_CURRENT_SOURCE_DIR}/walls
    ${CMAKE_CURRENT_SOURCE_DIR}/soil ${CMAKE_CURRENT_SOURCE_DIR}/boundaries ${CMAKE_CURRENT_SOURCE_DIR}/timeIntegration)
target_link_libraries(seepPhysics PUBLIC seepSph seepDictionary)
