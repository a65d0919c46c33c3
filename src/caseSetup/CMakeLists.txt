# An OBJECT library: the drag laws register themselves (dragLaws/DragLawTable.H) in files that
# nothing else refers to, which the linker would drop from a static archive.
add_library(seepCase OBJECT RunControls.C CaseSettings.C ParticleTable.C ParticleBlocks.C BlockOverlaps.C
            SystemBuilder.C TimeDirectories.C Arguments.C dragLaws/Darcy.C dragLaws/Ergun.C)
target_include_directories(seepCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/dragLaws)
target_link_libraries(seepCase PUBLIC seepDictionary seepIO seepPhysics PRIVATE seepSteady Boost::program_options)
