# Run at build time (cmake -P): writes OUTPUT with the source tree's git
# revision, touching it only when the revision changes, so that manifests
# never carry a stale revision and unchanged builds stay incremental.
#
# ODEVAL_SOURCE_TREE_HASH says which uncommitted change a "-dirty" revision
# was built from: the SHA-256 of `git diff HEAD --binary` (staged and
# unstaged edits to tracked files) followed by the path and SHA-256 of every
# untracked, not ignored file. It is empty for a clean tree. The reference
# cache keys on it, so a dirty build never serves a reference computed by
# other code.
execute_process(
  COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR revision STREQUAL "")
  set(revision "unknown")
endif()

set(tree_hash "")
if(revision MATCHES "-dirty$")
  # The diff goes through a file: it may hold bytes a CMake string cannot.
  set(diff_file "${OUTPUT}.diff")
  execute_process(
    COMMAND git -C "${SOURCE_DIR}" diff HEAD --binary --no-ext-diff --no-color
    OUTPUT_FILE "${diff_file}" ERROR_QUIET RESULT_VARIABLE diff_status)
  execute_process(
    COMMAND git -C "${SOURCE_DIR}" ls-files --others --exclude-standard
    OUTPUT_VARIABLE untracked OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE untracked_status)
  if(diff_status EQUAL 0 AND untracked_status EQUAL 0)
    file(SHA256 "${diff_file}" state)
    string(REPLACE "\n" ";" untracked "${untracked}")
    list(SORT untracked)
    foreach(path IN LISTS untracked)
      if(EXISTS "${SOURCE_DIR}/${path}" AND NOT IS_DIRECTORY "${SOURCE_DIR}/${path}")
        file(SHA256 "${SOURCE_DIR}/${path}" file_hash)
        string(APPEND state "\n${path} ${file_hash}")
      endif()
    endforeach()
    string(SHA256 tree_hash "${state}")
  else()
    # Cannot say which change: the cache will not trust this build.
    set(tree_hash "unknown")
  endif()
  file(REMOVE "${diff_file}")
endif()

set(content "#pragma once\n#define ODEVAL_GIT_REVISION \"${revision}\"\n#define ODEVAL_SOURCE_TREE_HASH \"${tree_hash}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
endif()
if(NOT previous STREQUAL content)
  file(WRITE "${OUTPUT}" "${content}")
endif()
