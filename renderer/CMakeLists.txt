# Three layers, each a folder group, each depending only on the ones above it:
#
# lookbench_core: plain C++ on the CPU, no GL and no Qt. core (files, paths, JSON, display settings),
#   image (HDRI and texture I/O), math (the numerics and the CPU references the tests compare the GPU
#   passes against), geometry, material, scene (the scene description), gltf. Folder order, each
#   including only folders before it: core < image < math < geometry < material < scene < gltf.
#   tests/layering checks this.
set(LOOKBENCH_CORE_FOLDERS core image math geometry material scene gltf)
# lookbench_renderer: the GPU side on top of it, GL 4.5 core through libepoxy (any current context:
#   GLX in the editor, EGL headless), colour through OpenColorIO. gl, ibl, display, render, preview.
set(LOOKBENCH_GPU_FOLDERS gl ibl display render preview)
# lookbench_bench: what `lookbench bench` measures, with its own shaders; only the bench command and
#   its tests link it.

function(lookbench_sources out)
  set(globs)
  foreach(folder IN LISTS ARGN)
    list(APPEND globs ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  endforeach()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${globs})
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

lookbench_sources(LOOKBENCH_CORE_SOURCES ${LOOKBENCH_CORE_FOLDERS})
add_library(lookbench_core STATIC ${LOOKBENCH_CORE_SOURCES})
target_include_directories(lookbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(lookbench_core PUBLIC glm::glm PkgConfig::OIIO nlohmann_json::nlohmann_json
                      TinyGLTF::TinyGLTF PkgConfig::LIBZIP Threads::Threads)
target_compile_definitions(lookbench_core PUBLIC
  GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL
  LOOKBENCH_VERSION="${PROJECT_VERSION}"
  LOOKBENCH_SOURCE_RESOURCES="${LOOKBENCH_SOURCE_RESOURCES}"
  LOOKBENCH_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}/lookbench")
# The generated preset library (tools/CMakeLists.txt writes it at build time) is a data search root.
set_property(SOURCE core/data_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS LOOKBENCH_BUILD_DATA="${CMAKE_BINARY_DIR}/data")

lookbench_sources(LOOKBENCH_RENDERER_SOURCES ${LOOKBENCH_GPU_FOLDERS})
add_library(lookbench_renderer STATIC ${LOOKBENCH_RENDERER_SOURCES})
target_link_libraries(lookbench_renderer PUBLIC lookbench_core PkgConfig::EPOXY PkgConfig::EGL PkgConfig::OCIO)
target_compile_definitions(lookbench_renderer PUBLIC $<$<CONFIG:Debug>:LOOKBENCH_GL_DEBUG=1>)
file(GLOB_RECURSE LOOKBENCH_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
list(FILTER LOOKBENCH_SHADER_FILES EXCLUDE REGEX "/shaders/bench/")
embed_files(TARGET lookbench_renderer NAME shaderSource BASE_DIR ${CMAKE_SOURCE_DIR}/shaders
            FILES ${LOOKBENCH_SHADER_FILES})

file(GLOB LOOKBENCH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_library(lookbench_bench STATIC ${LOOKBENCH_BENCH_SOURCES})
target_link_libraries(lookbench_bench PUBLIC lookbench_renderer)
file(GLOB LOOKBENCH_BENCH_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/bench/*.glsl)
embed_files(TARGET lookbench_bench NAME benchShaderSource BASE_DIR ${CMAKE_SOURCE_DIR}/shaders
            FILES ${LOOKBENCH_BENCH_SHADER_FILES})

# The build-time generators (the BRDF LUT, the preset textures).
add_subdirectory(tools)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/brdf_lut_table.cpp
                   COMMAND lookbench_generate_brdf_lut ${CMAKE_CURRENT_BINARY_DIR}/brdf_lut_table.cpp
                   DEPENDS lookbench_generate_brdf_lut
                   COMMENT "Computing the BRDF LUT (CPU reference, build time)")
target_sources(lookbench_renderer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/brdf_lut_table.cpp)
