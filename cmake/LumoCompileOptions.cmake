# Warning and sanitizer flags shared by every lumo target (call lumo_target_options on each).
add_library(lumo_options INTERFACE)
target_compile_options(lumo_options INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
    -Wimplicit-fallthrough $<$<BOOL:${LUMO_WERROR}>:-Werror>
    # GCC 12 reports false -Wrestrict positives inside std::string concatenation at -O3 (GCC bug
    # 105329); clang does not know the flag.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(LUMO_SANITIZE)
    target_compile_options(lumo_options INTERFACE
        -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(lumo_options INTERFACE -fsanitize=address,undefined)
endif()
if(LUMO_FUZZ)
    # Every library gets coverage instrumentation; only fuzz targets link the fuzzer main.
    target_compile_options(lumo_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
    target_link_options(lumo_options INTERFACE -fsanitize=address,undefined)
endif()

# lumo_library(NAME [DEPS ...]) : libs/NAME with public headers in include/, sources in src/.
function(lumo_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(lumo_${name} STATIC ${ARG_SOURCES})
    add_library(lumo::${name} ALIAS lumo_${name})
    target_include_directories(lumo_${name}
        PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(lumo_${name} PUBLIC ${ARG_DEPS} PRIVATE lumo_options ${ARG_PRIVATE_DEPS})
endfunction()
