# The HTML reports in a real browser (report_in_browser.sh): label `browser`; needs Debian's chromium
# (scripts/install_deps.sh). Run from the source root like the golden cases.
add_test(NAME browser.report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.sh $<TARGET_FILE:ergopop>
                 ${CMAKE_CURRENT_BINARY_DIR}/report_in_browser
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Six browser starts of a few seconds each on a loaded machine; minutes mean a hang.
set_tests_properties(browser.report PROPERTIES LABELS browser TIMEOUT 300)
