find_package(Catch2 REQUIRED)
include(Catch)

file(GLOB SVO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(svo_tests ${SVO_TEST_SOURCES})
target_link_libraries(svo_tests PRIVATE svo_core Catch2::Catch2 nlohmann_json::nlohmann_json)
target_include_directories(svo_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(svo_tests PRIVATE
  SVO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
svo_set_warnings(svo_tests)

# One ctest entry per Catch2 test case, labelled by the tag that says what it needs:
# [cpu] needs no GL, [gl] needs an OpenGL 4.5 context (llvmpipe is enough).
catch_discover_tests(svo_tests TEST_SPEC "[cpu]" TEST_PREFIX "cpu: "
  PROPERTIES LABELS cpu TIMEOUT 600)
catch_discover_tests(svo_tests TEST_SPEC "[gl]" TEST_PREFIX "gl: "
  PROPERTIES LABELS gl TIMEOUT 900)

# The windowed (GLFW) context needs an X server: run it under Xvfb in its own process.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME "window: GLFW context under Xvfb"
           COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:svo_tests> "[window]")
  set_tests_properties("window: GLFW context under Xvfb" PROPERTIES LABELS "gl;window" TIMEOUT 300)
endif()
