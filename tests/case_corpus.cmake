# One ctest test per case folder of a corpus of command-line cases (tests/regression/, tests/bad_input/):
# <corpus>.<case>, label <corpus>, run from the source root because the cases' arguments hold paths relative
# to it, by the corpus's own run_case.sh. CONFIGURE_DEPENDS: a new case folder is picked up by the next build
# without a manual re-configure. A folder without args is a half-written case: say so rather than silently
# test nothing. Most cases take at most 2 s under ASan, and a minute means a hang, not a slow machine; a case
# that is slow on purpose gives its own limit in `timeout_s`, and the label `slow` too (`ctest -LE slow`, the
# quick tier, leaves it for later). A case whose folder holds `release_only` (one
# line: which case runs the same work under the sanitizers) is registered in every build but disabled in the
# ASan/UBSan one (ERGOPOP_SANITIZE), where ctest lists it as "Not Run (Disabled)": the whole-shift cases that
# repeat a work-rest search another case already runs there cost minutes of the sanitizer run each.
function(ergopop_add_case_corpus corpus)
  file(GLOB case_entries LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(case_dir ${case_entries})
    if(NOT IS_DIRECTORY ${case_dir})
      continue()
    endif()
    get_filename_component(case ${case_dir} NAME)
    if(NOT EXISTS ${case_dir}/args)
      message(FATAL_ERROR "tests/${corpus}/${case}: a case folder needs an args file (tests/${corpus}/README.md)")
    endif()
    add_test(NAME ${corpus}.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:ergopop> ${case_dir}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set(timeout 60)
    set(labels ${corpus})
    if(EXISTS ${case_dir}/timeout_s)
      file(STRINGS ${case_dir}/timeout_s timeout LIMIT_COUNT 1)
      list(APPEND labels slow)
    endif()
    set_tests_properties(${corpus}.${case} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
    if(ERGOPOP_SANITIZE AND EXISTS ${case_dir}/release_only)
      set_tests_properties(${corpus}.${case} PROPERTIES DISABLED TRUE)
    endif()
  endforeach()
endfunction()
