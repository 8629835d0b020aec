# The sweep runner: plan -> oneTBB flow graph -> result cube, with the resume journal.
file(GLOB RS_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rs_runner STATIC ${RS_RUNNER_SOURCES})
target_include_directories(rs_runner PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rs_runner PUBLIC rs_sweep rs_engine rs_results_schema TBB::tbb)
add_dependencies(rs_runner version_header)
rs_use_pch(rs_pch_engine rs_runner)
