# Speed benchmarks: executables that print tables; never run as tests.
foreach(sub core fluid coupler)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
if(SEICHE_WITH_DEALII AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/solid/CMakeLists.txt)
  add_subdirectory(solid)
endif()
