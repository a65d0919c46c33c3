find_package(CGAL REQUIRED) # 2-D constrained Delaunay meshing (SeepageMesh.C), header-only; gmp/mpfr through CGAL::CGAL
add_library(seepSteady SteadySolution.C BaiocchiSolver.C MappedFreeSurfaceSolver.C SteadySolutionFile.C
            SeepageMesh.C FiniteElementSeepage.C MeshSolutionFile.C)
target_include_directories(seepSteady PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seepSteady PUBLIC Eigen3::Eigen PRIVATE seepIO CGAL::CGAL)
