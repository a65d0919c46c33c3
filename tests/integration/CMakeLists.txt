# End-to-end tests: each copies a case, runs blockParticles and seepSphFoam, checks the output.
function(seep_case_test name)
    add_executable(${name} ${name}.C)
    target_link_libraries(${name} PRIVATE seepIO seepPhysics GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        SEEPSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SEEPSPH_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
        SEEPSPH_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/cases")
    add_dependencies(${name} seepSphFoam blockParticles seepPotentialFoam)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 LABELS integration)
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
seep_case_test(resumeTest)
seep_case_test(dryRunTest)
seep_case_test(divergenceTest)
seep_case_test(badInputTest)
seep_case_test(drainTest)
seep_case_test(embankmentTest)
seep_case_test(sheetPileTest)
target_link_libraries(sheetPileTest PRIVATE seepSteady)
