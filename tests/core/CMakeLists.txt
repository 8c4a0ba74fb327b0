# Every tests/core/test_*.cc goes into one quick executable.
file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
if(CORE_TEST_SOURCES)
  seiche_add_gtest(core_tests SOURCES ${CORE_TEST_SOURCES} LIBS seiche_core LABELS unit)
endif()

# The HDF5 run writer (links seiche_io and HDF5).
seiche_add_gtest(io_tests SOURCES io_test_run_writer.cc LIBS seiche_io PkgConfig::SEICHE_HDF5 LABELS unit)
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)  # io_h5.h

# tools/plot.py on synthetic run files (Debian's /usr/bin/python3 with
# python3-matplotlib and python3-h5py; about 8 s).
if(EXISTS /usr/bin/python3)
  add_test(NAME plot_tool COMMAND sh ${PROJECT_SOURCE_DIR}/tools/test_plot.sh)
  set_tests_properties(plot_tool PROPERTIES LABELS component TIMEOUT 120)
endif()
