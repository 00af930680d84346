# libFuzzer targets, one per parser or decoder (build with clang: ./run test does).
function(lumo_fuzzer name decoder)
    add_executable(${name} fuzz_decoder.cpp)
    target_compile_definitions(${name} PRIVATE LUMO_FUZZ_DECODER=${decoder})
    target_link_libraries(${name} PRIVATE lumo::image lumo_options)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

lumo_fuzzer(fuzz_rgbe decodeRgbe)
lumo_fuzzer(fuzz_pfm decodePfm)
lumo_fuzzer(fuzz_exr decodeExr)
lumo_fuzzer(fuzz_tiff decodeTiff)

# The VRML / X3D classic lexer and field-value reader (libs/scene).
add_executable(fuzz_vrml_lexer fuzz_vrml_lexer.cpp)
target_link_libraries(fuzz_vrml_lexer PRIVATE lumo::scene lumo_options)
target_link_options(fuzz_vrml_lexer PRIVATE -fsanitize=fuzzer)

# The VRML / X3D classic parser over that lexer (libs/scene).
add_executable(fuzz_vrml_parser fuzz_vrml_parser.cpp)
target_link_libraries(fuzz_vrml_parser PRIVATE lumo::scene lumo_options)
target_link_options(fuzz_vrml_parser PRIVATE -fsanitize=fuzzer)

# The X3D XML reader over pugixml (libs/scene).
add_executable(fuzz_x3d_xml fuzz_x3d_xml.cpp)
target_link_libraries(fuzz_x3d_xml PRIVATE lumo::scene lumo_options)
target_link_options(fuzz_x3d_xml PRIVATE -fsanitize=fuzzer)

# The VRML97 / X3D classic writer: parse -> write -> parse round trips (libs/scene).
add_executable(fuzz_vrml_writer fuzz_vrml_writer.cpp)
target_link_libraries(fuzz_vrml_writer PRIVATE lumo::scene lumo_options)
target_link_options(fuzz_vrml_writer PRIVATE -fsanitize=fuzzer)

# Every fuzz target, without the rest of the tree.
add_custom_target(fuzzers DEPENDS fuzz_rgbe fuzz_pfm fuzz_exr fuzz_tiff fuzz_vrml_lexer
    fuzz_vrml_parser fuzz_x3d_xml fuzz_vrml_writer)
