# The version every program prints with --version (issue 14, part 4): project()'s VERSION and,
# when the source tree is a git checkout of its own, `git describe --always` with "-dirty" when
# tracked files differ from the commit, as of this configure. A commit or a checkout (HEAD or
# its branch moving) configures again, so the commit stays right; edits after the configure do
# not change "-dirty" until the next one. Written to <build>/generated/aloft/version.hpp, which
# the target aloft_version compiles; tools/aloft --version reads the same project() line and
# asks git the same questions.
set(ALOFT_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND)
  # Only a checkout of this tree: not a tarball unpacked inside some other repository.
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --show-toplevel
    RESULT_VARIABLE aloft_git_status OUTPUT_VARIABLE aloft_git_top ERROR_QUIET
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(aloft_git_status EQUAL 0)
    file(REAL_PATH "${aloft_git_top}" aloft_git_top)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" aloft_source_real)
  endif()
  if(aloft_git_status EQUAL 0 AND aloft_git_top STREQUAL aloft_source_real)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always
      RESULT_VARIABLE aloft_git_status OUTPUT_VARIABLE aloft_git_describe ERROR_QUIET
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(aloft_git_status EQUAL 0 AND NOT aloft_git_describe STREQUAL "")
      set(ALOFT_GIT_DESCRIBE "${aloft_git_describe}")
      # Dirty: tracked files changed. `status` rather than `describe --dirty`, which refreshes and
      # rewrites the index; --no-optional-locks leaves it alone.
      execute_process(
        COMMAND ${GIT_EXECUTABLE} --no-optional-locks -C ${PROJECT_SOURCE_DIR} status --porcelain
                --untracked-files=no
        RESULT_VARIABLE aloft_git_status OUTPUT_VARIABLE aloft_git_changes ERROR_QUIET
        OUTPUT_STRIP_TRAILING_WHITESPACE)
      if(aloft_git_status EQUAL 0 AND NOT aloft_git_changes STREQUAL "")
        string(APPEND ALOFT_GIT_DESCRIBE "-dirty")
      endif()
      # Configure again when HEAD or the branch it names moves.
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} symbolic-ref -q HEAD
        OUTPUT_VARIABLE aloft_git_branch ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(aloft_git_watched HEAD)
      if(NOT aloft_git_branch STREQUAL "")
        list(APPEND aloft_git_watched ${aloft_git_branch} packed-refs)
      endif()
      foreach(aloft_git_ref IN LISTS aloft_git_watched)
        execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --git-path
                                ${aloft_git_ref}
          OUTPUT_VARIABLE aloft_git_path ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
        if(NOT aloft_git_path STREQUAL "")
          if(NOT IS_ABSOLUTE "${aloft_git_path}")
            set(aloft_git_path "${PROJECT_SOURCE_DIR}/${aloft_git_path}")
          endif()
          if(EXISTS "${aloft_git_path}")
            set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${aloft_git_path}")
          endif()
        endif()
      endforeach()
    endif()
  endif()
endif()

if(ALOFT_GIT_DESCRIBE STREQUAL "")
  set(ALOFT_VERSION_STRING "${PROJECT_VERSION}")
  message(STATUS "aloft ${ALOFT_VERSION_STRING} (not a git checkout: no commit in --version)")
else()
  set(ALOFT_VERSION_STRING "${PROJECT_VERSION} (git ${ALOFT_GIT_DESCRIBE})")
  message(STATUS "aloft ${ALOFT_VERSION_STRING}")
endif()

configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
               ${CMAKE_BINARY_DIR}/generated/aloft/version.hpp @ONLY)
# Only tools/cli/version.cpp includes the generated header, so that a commit (which configures
# again) recompiles one file and relinks the programs; they ask aloft::cli::version_string()
# (tools/cli/version.hpp).
add_library(aloft_version STATIC ${PROJECT_SOURCE_DIR}/tools/cli/version.cpp)
target_include_directories(aloft_version PUBLIC ${PROJECT_SOURCE_DIR}/tools/cli
                           PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(aloft_version PRIVATE aloft_options)
