add_library(seepCase RunControls.C CaseSettings.C ParticleTable.C ParticleBlocks.C BlockOverlaps.C SystemBuilder.C TimeDirectories.C Arguments.C)
target_include_directories(seepCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seepCase PUBLIC seepDictionary seepIO seepPhysics PRIVATE seepSteady Boost::program_options)
