# Speed against error of the plate solver (prints a table, writes run.h5 for the plot).
add_executable(bench_solid_plate bench_solid_plate.cc)
target_link_libraries(bench_solid_plate PRIVATE seiche_solid seiche_io seiche_core)
