# lookbench_math: the numerics in plain C++ (GLM only). It is the CPU reference the tests compare the
# GPU passes against, and the documentation of what the GLSL computes. No GL, no Qt.
file(GLOB_RECURSE LOOKBENCH_MATH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp)
add_library(lookbench_math STATIC ${LOOKBENCH_MATH_SOURCES})
target_include_directories(lookbench_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lookbench_math PUBLIC glm::glm)
target_compile_definitions(lookbench_math PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

# lookbench_renderer: GL 4.5 core through libepoxy (works with any current context: GLX in the editor,
# EGL headless), image I/O through OpenImageIO, colour through OpenColorIO. No Qt Widgets; no Qt at all.
file(GLOB_RECURSE LOOKBENCH_RENDERER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ibl/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/display/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/material/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gltf/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/preview/*.cpp)
add_library(lookbench_renderer STATIC ${LOOKBENCH_RENDERER_SOURCES})
target_link_libraries(lookbench_renderer PUBLIC lookbench_math PkgConfig::EPOXY PkgConfig::EGL
                      PkgConfig::OIIO PkgConfig::OCIO nlohmann_json::nlohmann_json
                      TinyGLTF::TinyGLTF PkgConfig::LIBZIP)
target_compile_definitions(lookbench_renderer PUBLIC
  LOOKBENCH_VERSION="${PROJECT_VERSION}"
  LOOKBENCH_SOURCE_RESOURCES="${LOOKBENCH_SOURCE_RESOURCES}"
  LOOKBENCH_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}/lookbench"
  $<$<CONFIG:Debug>:LOOKBENCH_GL_DEBUG=1>)

file(GLOB_RECURSE LOOKBENCH_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
embed_files(TARGET lookbench_renderer NAME shaderSource BASE_DIR ${CMAKE_SOURCE_DIR}/shaders
            FILES ${LOOKBENCH_SHADER_FILES})
# The generated preset library (app/CMakeLists.txt writes it at build time) is a data search root.
set_property(SOURCE core/data_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS LOOKBENCH_BUILD_DATA="${CMAKE_BINARY_DIR}/data")

# The BRDF LUT is scene-independent: computed once at build time by the CPU reference and embedded.
add_executable(lookbench_generate_brdf_lut tools/generate_brdf_lut.cpp)
target_link_libraries(lookbench_generate_brdf_lut PRIVATE lookbench_math)
find_package(Threads REQUIRED)
target_link_libraries(lookbench_math PUBLIC Threads::Threads)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/brdf_lut_table.cpp
                   COMMAND lookbench_generate_brdf_lut ${CMAKE_CURRENT_BINARY_DIR}/brdf_lut_table.cpp
                   DEPENDS lookbench_generate_brdf_lut
                   COMMENT "Computing the BRDF LUT (CPU reference, build time)")
target_sources(lookbench_renderer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/brdf_lut_table.cpp)
