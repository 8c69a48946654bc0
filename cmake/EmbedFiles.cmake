# embed_files(TARGET <target> NAME <function> BASE_DIR <dir> FILES <files...>)
# Generates a C++ source that maps each file's path (relative to BASE_DIR) to its bytes, so an
# installed binary needs no source tree. The table is regenerated whenever one of the files changes.
function(embed_files)
  cmake_parse_arguments(EF "" "TARGET;NAME;BASE_DIR" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${EF_NAME}.cpp)
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/${EF_NAME}.files)
  # The list is a dependency too, so a file added to the set is embedded without touching it; it is
  # rewritten only when its content changes, so a re-configure alone re-embeds nothing.
  string(JOIN "\n" listed ${EF_FILES})
  file(CONFIGURE OUTPUT ${list_file} CONTENT "${listed}\n" @ONLY)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DLIST_FILE=${list_file} -DBASE_DIR=${EF_BASE_DIR} -DOUT=${out}
            -DNAME=${EF_NAME} -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFilesScript.cmake
    DEPENDS ${EF_FILES} ${list_file} ${CMAKE_SOURCE_DIR}/cmake/EmbedFilesScript.cmake
    COMMENT "Embedding ${EF_NAME}")
  target_sources(${EF_TARGET} PRIVATE ${out})
endfunction()
