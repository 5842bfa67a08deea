# Benchmarks (Google Benchmark): figures printed by scripts/bench, never timed
# assertions in tests.
add_custom_target(benchmarks)
function(skinview_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE engine skinview_cpu_test_support benchmark::benchmark benchmark::benchmark_main
    skinview_warnings)
  add_dependencies(benchmarks ${name})
endfunction()

skinview_add_benchmark(bench_render render_bench.cpp)
skinview_add_benchmark(bench_image image_compare_bench.cpp)
skinview_add_benchmark(bench_skinning skinning_bench.cpp)
skinview_add_benchmark(bench_vs11 vs11_bench.cpp)
target_compile_definitions(bench_vs11 PRIVATE SKINVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skinview_add_benchmark(bench_gpu_skinning gpu_skinning_bench.cpp bench_skin_pipeline.cpp)
target_compile_definitions(bench_gpu_skinning PRIVATE SKINVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skinview_add_benchmark(bench_model_import model_import_bench.cpp)
target_compile_definitions(bench_model_import PRIVATE SKINVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
