# End-to-end tests: each copies a case, runs blockParticles and seepSphFoam, checks the output.
# Arguments after the name are more test properties (COST: ctest starts the costliest first).
function(seep_case_test name)
    add_executable(${name} ${name}.C)
    target_link_libraries(${name} PRIVATE seepIO seepPhysics GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        SEEPSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SEEPSPH_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
        SEEPSPH_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/cases")
    add_dependencies(${name} seepSphFoam blockParticles seepPotentialFoam)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 LABELS integration ${ARGN})
endfunction()

seep_case_test(tankTest)
seep_case_test(soilColumnTest)
seep_case_test(darcyDamTest)
seep_case_test(steadyStartTest)
seep_case_test(damBreakTest)
seep_case_test(fineSoilTest)
seep_case_test(infiltrationTest)
seep_case_test(drawdownTest)
seep_case_test(highHeadTest)
# (under the sanitizers one of its runs takes 160 s: started first, it runs beside the unit tests)
seep_case_test(resumeTest COST 100)
seep_case_test(dryRunTest)
seep_case_test(divergenceTest)
seep_case_test(badInputTest)
seep_case_test(drainTest)
seep_case_test(embankmentTest)
target_link_libraries(embankmentTest PRIVATE seepSteady)
seep_case_test(sheetPileTest)
target_link_libraries(sheetPileTest PRIVATE seepSteady)

# The executables of the end-to-end tests etc/sanitizerTests runs (its regex picks the tests):
# the sanitized build makes only these of them.
set_property(GLOBAL APPEND PROPERTY SEEPSPH_SANITIZED_TARGETS resumeTest dryRunTest divergenceTest badInputTest)
