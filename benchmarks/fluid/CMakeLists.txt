# Fluid benchmarks (print tables; never run as tests).
add_executable(fluid_bench bench_fluid.cc)
target_link_libraries(fluid_bench PRIVATE seiche_fluid)

# Speed against error (writes run.h5 for tools/plot_fluid_accuracy.py).
add_executable(fluid_accuracy fluid_accuracy.cc)
target_link_libraries(fluid_accuracy PRIVATE seiche_fluid seiche_io)
