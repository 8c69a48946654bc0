# Packaging (issue 8): the install tree and the Debian package.
#
#   <prefix>/bin/lookbench                                 (app/CMakeLists.txt installs the binary)
#   <prefix>/share/lookbench/{hdri,ocio,presets,schema}/   resources/, found by renderer/core/data_paths.cpp
#                                                          as <binary>/../../share/lookbench
#   <prefix>/share/applications/io.github.lookbench.Lookbench.desktop
#   <prefix>/share/icons/hicolor/scalable/apps/lookbench.svg
#   <prefix>/share/metainfo/io.github.lookbench.Lookbench.metainfo.xml
#   <prefix>/share/man/man1/lookbench.1.gz
#   <prefix>/share/doc/lookbench/changelog.gz             (points at the metainfo release notes)
#
# Shaders are embedded in the binary, so they are not installed.
# `cpack -G DEB` in the build folder (or packaging/dev.sh package) writes lookbench_<version>_<arch>.deb.

set(LOOKBENCH_APP_ID io.github.lookbench.Lookbench)

# Data files. The trailing slash installs the folder's contents, not a folder named resources.
# resources/presets/<name>.json are the generator's input: app/CMakeLists.txt installs the complete
# presets (presets/<name>/<name>.json beside their generated textures), so a flat copy of the JSON
# files, whose relative texture paths point nowhere, stays out.
install(DIRECTORY ${LOOKBENCH_SOURCE_RESOURCES}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lookbench
        REGEX "/presets/[^/]+\\.json$" EXCLUDE)

# Desktop integration. The desktop file is named after the AppStream id so software centres can pair
# the two (AppStream's launchable desktop-id).
install(FILES lookbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
        RENAME ${LOOKBENCH_APP_ID}.desktop)
install(FILES lookbench.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${LOOKBENCH_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# The newest <release> in the metainfo file must be this version, so a version bump cannot ship with
# stale release notes.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${LOOKBENCH_APP_ID}.metainfo.xml LOOKBENCH_METAINFO)
string(REGEX MATCH "<release version=\"([^\"]+)\" date=\"([0-9-]+)\"" _release "${LOOKBENCH_METAINFO}")
set(LOOKBENCH_RELEASE_DATE "${CMAKE_MATCH_2}")
if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "packaging/${LOOKBENCH_APP_ID}.metainfo.xml: the first <release> is "
                      "'${CMAKE_MATCH_1}' but the project version is ${PROJECT_VERSION}; add a <release> entry "
                      "(version=\"X.Y.Z\" date=\"YYYY-MM-DD\")")
endif()

# Man page with the version filled in, gzipped as Debian policy asks. Made at configure time
# (configure_file re-runs CMake after any edit of lookbench.1) so `cmake --install` works after building
# only the lookbench target. gzip -n keeps the name and time stamp out, so the package is reproducible.
configure_file(lookbench.1 ${CMAKE_CURRENT_BINARY_DIR}/lookbench.1 @ONLY)
find_program(GZIP_EXECUTABLE gzip REQUIRED)
execute_process(COMMAND ${GZIP_EXECUTABLE} -9 -n -c ${CMAKE_CURRENT_BINARY_DIR}/lookbench.1
                OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/lookbench.1.gz
                RESULT_VARIABLE _gzip_result)
if(NOT _gzip_result EQUAL 0)
  message(FATAL_ERROR "packaging/lookbench.1: gzip failed (${_gzip_result})")
endif()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lookbench.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

set(LOOKBENCH_PACKAGE_MAINTAINER "Lookbench developers <lookbench@users.noreply.github.com>"
    CACHE STRING "Maintainer field of the Debian package")
# Debian wants a changelog in every package; the release notes live in the metainfo file, so this one
# points there, dated by the release (not the build) to keep the package reproducible.
execute_process(COMMAND date -u -R -d "${LOOKBENCH_RELEASE_DATE}" OUTPUT_VARIABLE _release_rfc2822
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _date_result)
if(NOT _date_result EQUAL 0)
  message(FATAL_ERROR "packaging/${LOOKBENCH_APP_ID}.metainfo.xml: release date '${LOOKBENCH_RELEASE_DATE}' is not YYYY-MM-DD")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/changelog
     "lookbench (${PROJECT_VERSION}) unstable; urgency=medium\n\n"
     "  * Release ${PROJECT_VERSION}; the notes are in its AppStream metainfo file.\n\n"
     " -- ${LOOKBENCH_PACKAGE_MAINTAINER}  ${_release_rfc2822}\n")
execute_process(COMMAND ${GZIP_EXECUTABLE} -9 -n -c ${CMAKE_CURRENT_BINARY_DIR}/changelog
                OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# CPack: one Debian package. Run-time library dependencies come from dpkg-shlibdeps on the installed
# binary; the Depends line below adds what is loaded with dlopen and so is invisible to it.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lookbench)
set(CPACK_PACKAGE_VENDOR "Lookbench")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${LOOKBENCH_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "PBR material authoring and look development")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # lookbench_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${LOOKBENCH_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/lookbench/lookbench")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# qt6-qpa-plugins: the editor's xcb platform plugin and the offscreen one `lookbench report` draws
# with. libegl1: libepoxy opens libEGL.so.1 at run time, so the binary has no NEEDED entry for it.
# libgl1-mesa-dri: the llvmpipe software driver the headless commands fall back to on machines
# without a GPU driver.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libegl1, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The long description; CPack puts the summary line first and indents these lines as Debian's control
# format wants (an empty line becomes " .").
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Lookbench previews physically based materials (base colour, normal, ORM and
height maps) on a sphere, a plane or a glTF model lit by an HDRI, with
GPU-baked image-based lighting, exposure, tonemapping and OpenColorIO display
transforms.

The same binary runs headless from the command line (bake, render, ...) on any
OpenGL 4.5 driver, including Mesa's llvmpipe, with no display server.")
include(CPack)

# tests/cli/test_package.cpp packs and unpacks this build tree; it learns where things are from here
# (packaging is added after tests/, so the target exists when the suite is built).
if(TARGET cli_test_package)
  target_compile_definitions(cli_test_package PRIVATE
    LOOKBENCH_BUILD_DIR="${CMAKE_BINARY_DIR}"
    LOOKBENCH_CMAKE_COMMAND="${CMAKE_COMMAND}"
    LOOKBENCH_CPACK_COMMAND="${CMAKE_CPACK_COMMAND}"
    LOOKBENCH_PACKAGING_PREFIX="${CPACK_PACKAGING_INSTALL_PREFIX}")
endif()
