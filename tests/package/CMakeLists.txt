# The installed package (cmake/ProctexInstall.cmake) used as a user uses it: package_test.sh.
# package.headers also compiles each installed header on its own (half a minute on two cores).
# A sanitizer build's libraries need the sanitizer runtime in the consumer too; its package is
# not what users install.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  return()
endif()
add_test(NAME package.install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.install PROPERTIES LABELS quick)
add_test(NAME package.headers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} --headers)
set_tests_properties(package.headers PROPERTIES LABELS slow)
