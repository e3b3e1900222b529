# The fuzz target (docs/reliability.md): configure with clang and -DCFQ_FUZZ=ON, e.g.
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCFQ_FUZZ=ON && cmake --build build-fuzz --target cfq_fuzz
#   ./build-fuzz/tests/fuzz/cfq_fuzz -max_total_time=60 -dict=tests/fuzz/yaml.dict build-fuzz/fuzz-corpus tests/fuzz/seeds
add_executable(cfq_fuzz fuzz_inputs.cpp)
target_link_libraries(cfq_fuzz PRIVATE cfq::cfq)
target_compile_options(cfq_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(cfq_fuzz PRIVATE -fsanitize=fuzzer)
