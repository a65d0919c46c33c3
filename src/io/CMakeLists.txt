add_library(seepIO AtomicFile.C FieldFile.C TimeSeriesFile.C VtkWriter.C VtkXml.C)
target_include_directories(seepIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seepIO PUBLIC seepDictionary PRIVATE ZLIB::ZLIB)
