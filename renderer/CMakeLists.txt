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
     ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp)
add_library(lookbench_renderer STATIC ${LOOKBENCH_RENDERER_SOURCES})
target_link_libraries(lookbench_renderer PUBLIC lookbench_math PkgConfig::EPOXY PkgConfig::EGL
                      PkgConfig::OIIO PkgConfig::OCIO nlohmann_json::nlohmann_json
                      TinyGLTF::TinyGLTF)
target_compile_definitions(lookbench_renderer PUBLIC
  LOOKBENCH_VERSION="${PROJECT_VERSION}"
  LOOKBENCH_SOURCE_RESOURCES="${LOOKBENCH_SOURCE_RESOURCES}"
  LOOKBENCH_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}/lookbench"
  $<$<CONFIG:Debug>:LOOKBENCH_GL_DEBUG=1>)

file(GLOB_RECURSE LOOKBENCH_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
embed_files(TARGET lookbench_renderer NAME shaderSource BASE_DIR ${CMAKE_SOURCE_DIR}/shaders
            FILES ${LOOKBENCH_SHADER_FILES})
