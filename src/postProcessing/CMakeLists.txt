# An OBJECT library: each function object registers itself (FunctionObjectTable) in its own file,
# which the linker would drop from a static archive since nothing else refers to it.
add_library(seepPostProcessing OBJECT FunctionObject.C Probes.C Sets.C FreeSurface.C FlowRate.C SectionFlow.C ReferenceError.C
            WaterBalance.C)
target_include_directories(seepPostProcessing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seepPostProcessing PUBLIC seepDictionary seepIO seepPhysics seepSteady PRIVATE GSL::gsl)
