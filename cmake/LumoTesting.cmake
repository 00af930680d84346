# lumo_test(NAME SOURCES... DEPS ...) : one GoogleTest executable per concept, discovered by CTest.
# Tests find the shared corpus through LUMO_CORPUS, else ../shared/corpus beside the checkout
# (TestSupport.cpp).
function(lumo_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} lumo_test_support GTest::gtest_main
        GTest::gmock lumo_options)
    set(labels ${ARG_LABELS})
    gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# lumo_tests_in(DIR DEPS ...) : every DIR/*_test.cpp becomes its own test executable, named after
# the file. Files named *_corpus_test.cpp need ../shared/corpus and carry the CTest label corpus.
function(lumo_tests_in dir)
    cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
    file(GLOB test_sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    foreach(source ${test_sources})
        get_filename_component(stem ${source} NAME_WE)
        set(labels unit)
        if(stem MATCHES "_corpus_test$")
            set(labels corpus)
        endif()
        lumo_test(${stem} SOURCES ${source} DEPS ${ARG_DEPS} LABELS ${labels})
    endforeach()
endfunction()
