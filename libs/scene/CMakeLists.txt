file(GLOB scene_sources CONFIGURE_DEPENDS src/*.cpp)
lumo_library(scene
    SOURCES ${scene_sources}
    DEPS lumo::core
    PRIVATE_DEPS ZLIB::ZLIB)

if(LUMO_TESTS)
    lumo_tests_in(tests DEPS lumo::scene ZLIB::ZLIB)
endif()
