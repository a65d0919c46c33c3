add_library(seepDictionary Dictionary.C)
target_include_directories(seepDictionary PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seepDictionary PUBLIC Eigen3::Eigen)
