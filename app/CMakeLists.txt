# The `lookbench` binary: with a subcommand (bake, render, tonemap, ...) it runs headless on the
# renderer library and needs no display server; without one it opens the editor (Qt Widgets).
# Editor code lives in lookbench_editor so the widget tests can link it.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE LOOKBENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
file(GLOB_RECURSE LOOKBENCH_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.h)

add_library(lookbench_cli STATIC ${LOOKBENCH_CLI_SOURCES})
target_include_directories(lookbench_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lookbench_cli PUBLIC lookbench_renderer Qt6::Core Qt6::Gui PRIVATE lookbench_bench)

add_library(lookbench_editor STATIC ${LOOKBENCH_EDITOR_SOURCES})
target_include_directories(lookbench_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lookbench_editor PUBLIC lookbench_renderer Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent)

add_executable(lookbench main.cpp)
target_link_libraries(lookbench PRIVATE lookbench_cli lookbench_editor)
install(TARGETS lookbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The preset texture library is generated at build time (renderer/tools/CMakeLists.txt).
add_dependencies(lookbench lookbench_preset_textures)
