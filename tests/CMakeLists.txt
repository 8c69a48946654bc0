# Test layout (one executable per file, found by glob so adding a test touches no shared file):
#   tests/math/test_*.cpp      pure C++ numerics, no GL
#   tests/renderer/test_*.cpp  need a GL 4.5 context: they make a headless EGL one, no display server
#   tests/app/test_*.cpp       Qt Widgets tests, run under Xvfb (xvfb-run -a, QT_QPA_PLATFORM=xcb)
#   tests/bench/test_*.cpp     the bench library (lookbench_bench) in process, with a GL context
#   tests/cli/test_*.cpp       run the built `lookbench` binary as a user would
# Every test is a Qt Test executable; shared helpers live in tests/support/.
set(CMAKE_AUTOMOC ON)
# tests/support/*: the helpers and the headless renderer fixture every group may use.
file(GLOB LOOKBENCH_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.h)
add_library(lookbench_test_support STATIC ${LOOKBENCH_TEST_SUPPORT})
target_include_directories(lookbench_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lookbench_test_support PUBLIC lookbench_renderer Qt6::Test)
target_compile_definitions(lookbench_test_support PUBLIC
  LOOKBENCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOOKBENCH_BINARY="$<TARGET_FILE:lookbench>")
# tests/support/editor/*: the editor fixture; it needs lookbench_editor, so only the app tests link it.
file(GLOB LOOKBENCH_EDITOR_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/editor/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/editor/*.h)
add_library(lookbench_editor_test_support STATIC ${LOOKBENCH_EDITOR_TEST_SUPPORT})
target_link_libraries(lookbench_editor_test_support PUBLIC lookbench_test_support lookbench_editor)

find_program(XVFB_RUN xvfb-run)

function(lookbench_add_tests group)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/test_*.cpp)
  foreach(src IN LISTS sources)
    get_filename_component(name ${src} NAME_WE)
    set(target ${group}_${name})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE lookbench_test_support ${ARGN})
    if(group STREQUAL "app")
      add_test(NAME ${target} COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:${target}>)
      set_tests_properties(${target} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb" LABELS app)
    else()
      add_test(NAME ${target} COMMAND ${target})
      set_tests_properties(${target} PROPERTIES LABELS ${group})
    endif()
    if(group STREQUAL "cli")
      add_dependencies(${target} lookbench)
    endif()
    # Preset tests read the generated preset library; a partial build must generate it first.
    add_dependencies(${target} lookbench_preset_textures)
    # QtTest's own watchdog (300 s a function) would abort a slow function on a loaded machine before
    # ctest's limit; ctest's 600 s is the one bound.
    set_tests_properties(${target} PROPERTIES TIMEOUT 600)
    set_property(TEST ${target} APPEND PROPERTY ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=590000")
  endforeach()
endfunction()

lookbench_add_tests(math)
lookbench_add_tests(renderer)
lookbench_add_tests(bench lookbench_bench)
# The renderer's folders include only folders before them in the layer order (renderer/CMakeLists.txt).
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DRENDERER=${CMAKE_SOURCE_DIR}/renderer
         -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake)
set_tests_properties(layering PROPERTIES LABELS math)
# One uniform convention: explicit layouts, u + CamelCase names, no look-ups by name (except OCIO's).
add_test(NAME shader_conventions COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_shader_conventions.cmake)
set_tests_properties(shader_conventions PROPERTIES LABELS math)
lookbench_add_tests(cli)
# The exchange validators run node tools from tests/node (packaging/install-npm-tools.sh installs them);
# without node or the packages the test exits 77, which ctest reports as skipped, with the reason.
target_compile_definitions(cli_test_exchange_validators PRIVATE
  LOOKBENCH_NODE_MODULES="${CMAKE_CURRENT_SOURCE_DIR}/node/node_modules"
  LOOKBENCH_NODE_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/node")
set_tests_properties(cli_test_exchange_validators PROPERTIES SKIP_RETURN_CODE 77)
lookbench_add_tests(app lookbench_editor_test_support)

# Google Benchmark targets for the CPU parts (not tests: timing never decides pass or fail here).
# Run them by hand: build/tests/bench_<name> --benchmark_repetitions=5 --benchmark_report_aggregates_only
find_package(benchmark REQUIRED)
file(GLOB LOOKBENCH_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bench_*.cpp)
foreach(src IN LISTS LOOKBENCH_BENCHMARKS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lookbench_test_support lookbench_bench benchmark::benchmark)
endforeach()

# The editor screenshots of the README and docs/ (docs/tools/take-screenshots.sh runs it under Xvfb).
add_executable(editor_screenshots ${CMAKE_CURRENT_SOURCE_DIR}/tools/editor_screenshots.cpp)
target_link_libraries(editor_screenshots PRIVATE lookbench_editor_test_support)
add_dependencies(editor_screenshots lookbench_preset_textures)
