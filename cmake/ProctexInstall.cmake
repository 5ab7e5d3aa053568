# `cmake --install build/release --prefix P`: the proctex program, the libraries and public
# headers, and the CMake and pkg-config packages that let other projects use them
# (docs/library.md). Everything installed is found relative to P, so the tree can be moved.
#
#   P/bin/proctex
#   P/lib/libproctex_*.a, P/include/proctex/<module>/*.h (no detail/ headers, no test helpers)
#   P/lib/proctex/            companion files proctex loads or starts (base/companion_files.h)
#   P/lib/cmake/proctex/      proctexConfig.cmake, proctexConfigVersion.cmake, proctexTargets.cmake
#   P/lib/pkgconfig/proctex.pc
#   P/share/proctex/web/      the live editor's page (when it was bundled)
include(CMakePackageConfigHelpers)

set(PROCTEX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/proctex)
set(PROCTEX_COMPANION_DIR ${CMAKE_INSTALL_LIBDIR}/proctex)

# The libraries in link order (a library before the ones it uses), with their exported names:
# proctex_noise is proctex::noise for users, as it is inside this build.
set(PROCTEX_EXPORTED_LIBRARIES
  render rd texture glsl glsl_noise synth surface mesh vm lang ir image noise base)
set(PROCTEX_EXPORTED_TARGETS proctex_options)
foreach(name ${PROCTEX_EXPORTED_LIBRARIES})
  set_target_properties(proctex_${name} PROPERTIES EXPORT_NAME ${name})
  list(APPEND PROCTEX_EXPORTED_TARGETS proctex_${name})
endforeach()
set_target_properties(proctex_options PROPERTIES EXPORT_NAME options)

install(TARGETS ${PROCTEX_EXPORTED_TARGETS} EXPORT proctexTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/proctex DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  COMPONENT development
  FILES_MATCHING PATTERN "*.h"
  PATTERN detail EXCLUDE
  PATTERN "*_test_*.h" EXCLUDE
  PATTERN "*_test.h" EXCLUDE
  PATTERN "test_*.h" EXCLUDE
  PATTERN "rd_pattern_analysis.h" EXCLUDE)
install(EXPORT proctexTargets NAMESPACE proctex:: DESTINATION ${PROCTEX_CMAKE_DIR}
  COMPONENT development)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/proctexConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/proctexConfig.cmake
  INSTALL_DESTINATION ${PROCTEX_CMAKE_DIR})
# 0.x: a new minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/proctexConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/proctexConfig.cmake
  ${PROJECT_BINARY_DIR}/package/proctexConfigVersion.cmake
  DESTINATION ${PROCTEX_CMAKE_DIR} COMPONENT development)

# pkg-config: every library and, because they are static, every library they use.
set(PROCTEX_PC_LIBS "")
foreach(name ${PROCTEX_EXPORTED_LIBRARIES})
  string(APPEND PROCTEX_PC_LIBS " -lproctex_${name}")
endforeach()
file(RELATIVE_PATH PROCTEX_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" PROCTEX_PC_TO_PREFIX "${PROCTEX_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/proctex.pc.in ${PROJECT_BINARY_DIR}/package/proctex.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/proctex.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
  COMPONENT development)

install(TARGETS proctex RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT program)
install(TARGETS proctex-mesh-import RUNTIME DESTINATION ${PROCTEX_COMPANION_DIR} COMPONENT program)
install(TARGETS proctex_image_oiio LIBRARY DESTINATION ${PROCTEX_COMPANION_DIR} COMPONENT program)
if(TARGET proctex_web)
  install(DIRECTORY ${PROJECT_BINARY_DIR}/web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/proctex/web
    COMPONENT program)
endif()
