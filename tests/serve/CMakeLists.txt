# The live editor's server: security rules and a load test (Python against the real server),
# and the browser tests of the page (puppeteer-core driving Debian's Chromium).
add_test(NAME serve.security
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.py $<TARGET_FILE:proctex>
    ${PROJECT_SOURCE_DIR}/examples/textures security)
set_tests_properties(serve.security PROPERTIES LABELS quick TIMEOUT 300)
add_test(NAME serve.load
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.py $<TARGET_FILE:proctex>
    ${PROJECT_SOURCE_DIR}/examples/textures load)
set_tests_properties(serve.load PROPERTIES LABELS quick TIMEOUT 300)
add_test(NAME serve.editor_browser
  COMMAND node ${PROJECT_SOURCE_DIR}/web/tests/editor_test.mjs $<TARGET_FILE:proctex>
    ${PROJECT_SOURCE_DIR}/examples/textures)
set_tests_properties(serve.editor_browser PROPERTIES LABELS browser TIMEOUT 300
  ENVIRONMENT "PROCTEX_WEB_DIR=${PROJECT_BINARY_DIR}/web")
