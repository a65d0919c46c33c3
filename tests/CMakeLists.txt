find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(fuzz)
# one formatting style for the tree (.clang-format; clang-format 14, etc/installDependencies)
find_program(SEEPSPH_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(SEEPSPH_CLANG_FORMAT)
    add_test(NAME formatting COMMAND ${PROJECT_SOURCE_DIR}/etc/checkFormatting ${SEEPSPH_CLANG_FORMAT})
endif()
# the speed benchmarks need Google Benchmark (Debian: libbenchmark-dev, which etc/installDependencies
# installs); a plain build without it skips them
find_package(benchmark QUIET)
if(benchmark_FOUND)
    add_subdirectory(benchmarks)
else()
    message(STATUS "Google Benchmark not found: tests/benchmarks not built")
endif()
# What etc/sanitizerTests builds: the applications, every unit test and the executables of the
# end-to-end tests it runs (not all of them: a sanitized object takes about ten seconds).
get_property(seepSanitized GLOBAL PROPERTY SEEPSPH_SANITIZED_TARGETS)
add_custom_target(sanitizedTests DEPENDS seepSphFoam blockParticles seepPotentialFoam ${seepSanitized})
