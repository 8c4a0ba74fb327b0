# Coupler tests with fakes (tests/coupler/fakes.h): no SPH, no deal.II.
seiche_add_gtest(coupler_unit_tests
  SOURCES test_geometry.cc test_invader_block.cc test_held_structure.cc
  LIBS seiche_coupler LABELS unit TIMEOUT 120)
seiche_add_gtest(coupler_component_tests
  SOURCES test_detection.cc test_coupled_model.cc test_coupling_params.cc
  LIBS seiche_coupler LABELS component TIMEOUT 300)
# Real SPH water (fluid_sph) against a rigid plate: no deal.II needed.
seiche_add_gtest(coupler_validation_tests
  SOURCES test_rigid_plate_validation.cc
  LIBS seiche_coupler seiche_fluid LABELS validation TIMEOUT 300)
