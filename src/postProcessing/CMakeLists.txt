add_library(seepPostProcessing FunctionObject.C Probes.C FreeSurface.C FlowRate.C SectionFlow.C ReferenceError.C)
target_include_directories(seepPostProcessing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seepPostProcessing PUBLIC seepDictionary seepIO seepPhysics PRIVATE GSL::gsl)
target_link_libraries(seepPostProcessing PUBLIC seepSteady)
