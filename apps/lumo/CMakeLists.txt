file(GLOB lumo_app_sources CONFIGURE_DEPENDS *.cpp)
add_executable(lumo ${lumo_app_sources})
# `lumo demo` renders examples/showroom.wrl from the text embedded here (ShowroomScene.h); an edit
# to the file re-runs CMake, which embeds it again.
set(lumo_showroom ${PROJECT_SOURCE_DIR}/examples/showroom.wrl)
file(READ ${lumo_showroom} LUMO_SHOWROOM_WRL)
if(LUMO_SHOWROOM_WRL MATCHES "\\)lumo_wrl\"")
    message(FATAL_ERROR "${lumo_showroom} holds the raw-string delimiter of ShowroomScene.cpp.in")
endif()
configure_file(ShowroomScene.cpp.in ShowroomScene.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${lumo_showroom})
target_sources(lumo PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/ShowroomScene.cpp)
target_include_directories(lumo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lumo PRIVATE lumo::raster lumo::trace lumo::envmap lumo::scene lumo::image lumo::core CLI11::CLI11 lumo_options)

if(LUMO_TESTS)
    # End-to-end tests run the real binary: exit codes, stderr text, files left behind.
    lumo_tests_in(tests cli DEPS lumo::image lumo::envmap lumo::scene lumo::gl)
    foreach(test_target ${LUMO_TEST_TARGETS})
        add_dependencies(${test_target} lumo)
        target_compile_definitions(${test_target} PRIVATE LUMO_BINARY="$<TARGET_FILE:lumo>"
            LUMO_SHOWROOM_WRL="${lumo_showroom}")
    endforeach()
endif()
