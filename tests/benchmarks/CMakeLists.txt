# Speed benchmarks (Google Benchmark). Not timed tests: ctest runs each for one short iteration
# only (a smoke test that they build and run); docs/performance.md has the measured figures.
add_executable(stepBenchmarks stepBenchmarks.C)
target_link_libraries(stepBenchmarks PRIVATE seepPhysics benchmark::benchmark)
set_property(GLOBAL APPEND PROPERTY SEEPSPH_SANITIZED_TARGETS stepBenchmarks)
add_test(NAME benchmarkSmoke
         COMMAND stepBenchmarks --benchmark_filter=N:10000/threads:1 --benchmark_min_time=0.001)
# every benchmark must have run once (Google Benchmark exits 0 when the filter matches nothing)
set_tests_properties(benchmarkSmoke PROPERTIES LABELS benchmark
                     PASS_REGULAR_EXPRESSION "symplecticStep/N:10000/threads:1"
                     FAIL_REGULAR_EXPRESSION "Failed to match;ERROR")

# The .vtp writers' memory: seepSph's streamed writer against VTK's (docs/performance.md, "VTK's
# writers"); run by hand, not by ctest.
add_executable(vtkWriterMemory vtkWriterMemory.C)
target_link_libraries(vtkWriterMemory PRIVATE seepPhysics seepIO ${VTK_LIBRARIES})
