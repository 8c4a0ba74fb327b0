# Tests mirror the source tree. Labels: "unit" (quick), "component",
# "validation" (a scene, its reference values and a tolerance).
# Helper: seiche_add_gtest(NAME SOURCES... LIBS ... LABELS ...)
function(seiche_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # test_sinks.h
  target_compile_definitions(${name} PRIVATE
    SEICHE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEICHE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(fluid)
add_subdirectory(coupler)
if(SEICHE_WITH_DEALII)
  add_subdirectory(solid)
  add_subdirectory(app)
  add_subdirectory(coupled)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/paper/CMakeLists.txt)
    add_subdirectory(paper)
  endif()
endif()

# The long tests' costs, so that `ctest -j` starts them first on a fresh build
# (test_costs.cmake). Each directory reads it after its discovered tests.
get_property(seiche_test_dirs DIRECTORY PROPERTY SUBDIRECTORIES)
foreach(dir ${seiche_test_dirs})
  set_property(DIRECTORY ${dir} APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake)
endforeach()
