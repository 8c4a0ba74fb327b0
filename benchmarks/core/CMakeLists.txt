# Speed of the core signal analysis and excitation evaluation (prints a table).
add_executable(bench_core_analysis bench_analysis.cc)
target_link_libraries(bench_core_analysis PRIVATE seiche_core)
