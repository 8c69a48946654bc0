cmake_minimum_required(VERSION 3.25)
project(lookbench VERSION 0.1.0 DESCRIPTION "Material authoring and look development" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(LOOKBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOOKBENCH_BUILD_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra)
# GCC 12 reports false -Wrestrict positives inside libstdc++ for std::string concatenation at -O2
# (GCC bug 105329, fixed in 13); they are not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(LOOKBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui OpenGL OpenGLWidgets Widgets Test Concurrent)
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake config also demands the openimageio-tools binaries.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip) # material .zip archives
find_package(TinyGLTF REQUIRED)

# Where the data files (HDRIs, OCIO config, presets) live in the source tree; an installed binary
# finds them relative to itself instead (see renderer/core/data_paths.cpp).
set(LOOKBENCH_SOURCE_RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/resources)

include(GNUInstallDirs)
include(EmbedFiles)

add_subdirectory(renderer)
add_subdirectory(app)
if(LOOKBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(packaging)
