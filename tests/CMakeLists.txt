find_package(GTest 1.12 CONFIG REQUIRED)
include(GoogleTest)

# Tiers as folders (style.md §9): unit, analytic, regression, validation, smoke.
file(GLOB LEGSIM_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analytic/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/smoke/*.cpp)
add_executable(legsim_tests ${LEGSIM_TEST_SOURCES})
target_link_libraries(legsim_tests PRIVATE legsim_lib GTest::gtest_main legsim_warnings)
target_include_directories(legsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(legsim_tests PRIVATE LEGSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  LEGSIM_BINARY="$<TARGET_FILE:legsim>")
add_dependencies(legsim_tests legsim)
gtest_discover_tests(legsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
