add_executable(seepPotentialFoam seepPotentialFoam.C SeepageCase.C SteadyOutput.C)
    target_link_libraries(seepPotentialFoam PRIVATE seepCase seepSteady)
