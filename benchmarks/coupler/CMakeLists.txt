# Coupler speed benchmark next to real SPH water (prints a table; never a test).
add_executable(coupler_bench bench_coupler.cc)
target_link_libraries(coupler_bench PRIVATE seiche_coupler seiche_fluid)
