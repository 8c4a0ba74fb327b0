# seiche_coupler: node-to-line contact between SPH particles and structures
# (detection, invader block, rigid walls, CoupledModel). Depends only on
# seiche_core and on the interfaces in include/seiche/coupler/interfaces.h.
file(GLOB SEICHE_COUPLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(seiche_coupler STATIC ${SEICHE_COUPLER_SOURCES})
target_include_directories(seiche_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seiche_coupler PUBLIC seiche_core PRIVATE OpenMP::OpenMP_CXX)
