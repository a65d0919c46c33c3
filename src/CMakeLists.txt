# Libraries by subject; each folder is one library.
add_subdirectory(dictionary)   # OpenFOAM-syntax dictionaries and input errors
add_subdirectory(io)           # field files and VTK output
add_subdirectory(sph)          # kernels, particle sets, neighbour lists
add_subdirectory(physics)      # the equations: terms, walls, soil, open boundaries, time step
add_subdirectory(caseSetup)    # reading a case and building its particles
add_subdirectory(postProcessing) # function objects: probes, free surface, flow rate
add_subdirectory(steadySeepage)  # the steady free-surface seepage reference on a grid (seepPotentialFoam)
