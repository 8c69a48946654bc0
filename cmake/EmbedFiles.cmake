# embed_files(TARGET <target> NAME <function> BASE_DIR <dir> FILES <files...>)
# Generates a C++ source that maps each file's path (relative to BASE_DIR) to its bytes, so an
# installed binary needs no source tree. The table is regenerated whenever one of the files changes.
function(embed_files)
  cmake_parse_arguments(EF "" "TARGET;NAME;BASE_DIR" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${EF_NAME}.cpp)
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/${EF_NAME}.files)
  file(WRITE ${list_file} "")
  foreach(f IN LISTS EF_FILES)
    file(APPEND ${list_file} "${f}\n")
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DLIST_FILE=${list_file} -DBASE_DIR=${EF_BASE_DIR} -DOUT=${out}
            -DNAME=${EF_NAME} -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFilesScript.cmake
    DEPENDS ${EF_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedFilesScript.cmake
    COMMENT "Embedding ${EF_NAME}")
  target_sources(${EF_TARGET} PRIVATE ${out})
endfunction()
