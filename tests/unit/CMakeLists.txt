# One GoogleTest executable per subject.
function(seep_unit_test name)
    add_executable(${name} ${name}.C)
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

seep_unit_test(dictionaryTests seepDictionary)
seep_unit_test(fieldFileTests seepIO ${VTK_LIBRARIES})
seep_unit_test(kernelTests seepSph)
seep_unit_test(physicsTests seepPhysics)
seep_unit_test(integratorTests seepPhysics)
seep_unit_test(steadySeepageTests seepSteady)
seep_unit_test(postProcessingTests seepPostProcessing)
