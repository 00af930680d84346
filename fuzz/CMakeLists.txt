# libFuzzer targets, one per parser or decoder (build with clang: ./run test does).
function(lumo_fuzzer name)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE lumo::image lumo_options)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

lumo_fuzzer(fuzz_rgbe)
lumo_fuzzer(fuzz_pfm)
lumo_fuzzer(fuzz_exr)
lumo_fuzzer(fuzz_tiff)
