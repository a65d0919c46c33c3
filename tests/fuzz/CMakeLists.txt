# The fuzz targets' corpora replayed as ordinary tests; etc/fuzzTests builds the same targets with
# clang and libFuzzer and fuzzes them.
add_executable(dictionaryCorpus dictionaryFuzzer.C replayCorpus.C)
target_link_libraries(dictionaryCorpus PRIVATE seepDictionary)
set_property(GLOBAL APPEND PROPERTY SEEPSPH_SANITIZED_TARGETS dictionaryCorpus)
add_test(NAME dictionaryCorpus COMMAND dictionaryCorpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/dictionary)
