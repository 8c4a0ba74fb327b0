# Read by ctest in each test directory, after the discovered tests.
# `ctest -j` starts the costliest tests first. A fresh build has no timing
# history (build/Testing/Temporary/CTestCostData.txt), so without these the
# longest tests could start last and leave one core idle at the end. The
# costs are the seconds each took in a full `scripts/test.sh` run on 2 cores
# (its `ctest -j 2`, two tests at a time); they order the run and change no result. A name
# that no longer exists is ignored by ctest. ctest keeps weighing these
# fixed costs into its own timing history, so refresh them when a test's
# time changes much: scripts/refresh_test_costs.py rewrites the list from a
# full run's `ctest -j 2` output.
set(seiche_test_costs
  FluidValidation.ResonantSineForcingTenSeconds 121
  PlateInWater.UndampedWetFreeVibrationGainsNoEnergy 79
  FluidValidation.KernelCorrectionCarriesTheWeightAndSloshesAtTheLinearFrequency 37
  PlateInWater.WetPeriodIsLongerThanDry 37
  FluidValidation.FreeSloshingLowDissipation 35
  FluidValidation.ShiftingKeepsALowDissipationWaterAtRest 31
  FluidValidation.FreeSloshingPaperSettings 27
  PlateInWater.WaterOnRubberStaysStable 24
  PaperPulseC1Wet.CoarseRunMatchesReferenceAndFullResolutionPeak 23
  PlateInWater.SoftPlateBendsLikeACantileverUnderTheLevelDifference 22
  FluidValidation.WendlandKernelKeepsALowDissipationWaterOffPairs 17
  PlateInWater.StiffPlateKeepsTwoCompartments 16
  PlateInWater.SubmergedPlateAtRestStaysUpright 16
  Runs.SigkillLeavesAReadableRun 11
  FluidValidation.HydrostaticTank 11
  Runs.AKilledRunResumedRepeatsTheUninterruptedRun 11)
list(LENGTH seiche_test_costs n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET seiche_test_costs ${i} name)
  list(GET seiche_test_costs ${j} cost)
  set_tests_properties(${name} PROPERTIES COST ${cost})
endforeach()
