# Validation of the coupled model with the real plate in the real water
# (issue 4): configs/ scenes at dx = 3 mm through the application's scene
# loader, one run per test.
seiche_add_gtest(coupled_validation_tests SOURCES test_plate_in_water.cc
                 LIBS seiche_app LABELS validation TIMEOUT 900)
# The contracts of coupling::Structure and coupling::ParticleSystem on each
# implementation (plate, rigid wall, SPH water, the coupler tests' fakes).
seiche_add_gtest(conformance_tests SOURCES test_structure_conformance.cc test_particles_conformance.cc
                 LIBS seiche_app LABELS unit TIMEOUT 120)
