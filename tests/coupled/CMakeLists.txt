# Validation of the coupled model with the real plate in the real water
# (issue 4): configs/ scenes at dx = 3 mm through the application's scene
# loader, one run per test.
seiche_add_gtest(coupled_validation_tests SOURCES test_plate_in_water.cc
                 LIBS seiche_app LABELS validation TIMEOUT 900)
# The contract of coupling::Structure on each implementation (plate, rigid
# wall, the coupler tests' spring fake).
seiche_add_gtest(structure_conformance_tests SOURCES test_structure_conformance.cc
                 LIBS seiche_app LABELS unit TIMEOUT 120)
