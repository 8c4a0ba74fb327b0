# seiche_core: types, errors, strict YAML config, excitations, signal analysis.
# seiche_io:   HDF5 time series and field snapshots with XDMF sidecars.
file(GLOB SEICHE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
list(FILTER SEICHE_CORE_SOURCES EXCLUDE REGEX ".*/io_[^/]*\\.cc$")
add_library(seiche_core STATIC ${SEICHE_CORE_SOURCES})
target_include_directories(seiche_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seiche_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_definitions(seiche_core PUBLIC SEICHE_VERSION="${PROJECT_VERSION}")

# HDF5: deal.II on Debian links the openmpi flavour; one process must not load
# two HDF5 libraries, so seiche_io uses the same one when deal.II is built.
find_package(PkgConfig REQUIRED)
if(SEICHE_WITH_DEALII)
  pkg_check_modules(SEICHE_HDF5 REQUIRED IMPORTED_TARGET GLOBAL hdf5-openmpi)
else()
  pkg_check_modules(SEICHE_HDF5 REQUIRED IMPORTED_TARGET GLOBAL hdf5-serial)
endif()
file(GLOB SEICHE_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io_*.cc)
add_library(seiche_io STATIC ${SEICHE_IO_SOURCES})
target_link_libraries(seiche_io PUBLIC seiche_core PRIVATE PkgConfig::SEICHE_HDF5)
add_dependencies(seiche_io seiche_git_revision)
target_include_directories(seiche_io PRIVATE ${PROJECT_BINARY_DIR}/generated)
