# An OBJECT library: the block types (blocks/) and drag laws (dragLaws/) register themselves
# (RunTimeSelectionTable.H) in files that nothing else refers to, which the linker would drop
# from a static archive.
add_library(seepCase OBJECT RunControls.C CaseSettings.C ParticleTable.C ParticleBlocks.C BlockOverlaps.C
            SystemBuilder.C TimeDirectories.C Arguments.C CaseSteadyDomain.C
            blocks/BlockGeometry.C blocks/Region.C blocks/FluidBlock.C blocks/SoilBlock.C blocks/WallBlock.C blocks/OpenBoundaryBlock.C blocks/DrainBlock.C blocks/SheetPileBlock.C
            dragLaws/Darcy.C dragLaws/Ergun.C)
target_include_directories(seepCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/blocks
                           ${CMAKE_CURRENT_SOURCE_DIR}/dragLaws)
target_link_libraries(seepCase PUBLIC seepDictionary seepIO seepPhysics seepSteady PRIVATE Boost::program_options)
