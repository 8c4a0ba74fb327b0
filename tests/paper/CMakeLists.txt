# The paper's experiment as a validation case: a coarse pulse_c1_wet run
# (dx = 3 mm, 1 s) through bin/seiche, its tip history against a stored
# reference of the same run, and its peak against the full-resolution result.
# Budget: 6 minutes on 2 cores (docs/reproduction.md, "Validation test").
seiche_add_gtest(paper_validation_tests SOURCES test_pulse_c1_wet.cc
                 LIBS seiche_core PkgConfig::SEICHE_HDF5 LABELS validation TIMEOUT 900)
target_compile_definitions(paper_validation_tests PRIVATE SEICHE_EXE="$<TARGET_FILE:seiche>")
add_dependencies(paper_validation_tests seiche)
