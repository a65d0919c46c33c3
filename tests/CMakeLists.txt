find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(fuzz)
# the speed benchmarks need Google Benchmark (Debian: libbenchmark-dev, which etc/installDependencies
# installs); a plain build without it skips them
find_package(benchmark QUIET)
if(benchmark_FOUND)
    add_subdirectory(benchmarks)
else()
    message(STATUS "Google Benchmark not found: tests/benchmarks not built")
endif()
