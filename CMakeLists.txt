# walkmech: a header-only C99 library. This file makes it a CMake package:
#   add_subdirectory(walkmech) or FetchContent, then target_link_libraries(app walkmech::walkmech);
#   cmake --install puts the headers in include/walkmech/, the package in share/walkmech/cmake
#   (find_package(walkmech)), walkmech.pc in share/pkgconfig and LICENSE in share/doc/walkmech.
# Consumers include "walkmech.h", "prosthesis.h", "muscle.h", "cmg.h", "bodies.h" (headers.txt,
# the one list of them). The tests are `make test`.
cmake_minimum_required(VERSION 3.14)
project(walkmech VERSION 0.1.0 LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/headers.txt WALKMECH_HEADERS) # the one list of headers

add_library(walkmech INTERFACE)
add_library(walkmech::walkmech ALIAS walkmech)
target_include_directories(walkmech INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/walkmech>)
target_compile_features(walkmech INTERFACE c_std_99)
if(UNIX)
    target_link_libraries(walkmech INTERFACE m) # sin, cos, exp, sqrt: libm outside libc
endif()

install(FILES ${WALKMECH_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/walkmech)
install(TARGETS walkmech EXPORT walkmechTargets)
# arch-independent: a header-only package lives under share/
set(WALKMECH_CMAKE_DIR ${CMAKE_INSTALL_DATAROOTDIR}/walkmech/cmake)
install(EXPORT walkmechTargets NAMESPACE walkmech:: DESTINATION ${WALKMECH_CMAKE_DIR})
configure_package_config_file(cmake/walkmechConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/walkmechConfig.cmake INSTALL_DESTINATION ${WALKMECH_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/walkmechConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/walkmechConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/walkmechConfigVersion.cmake
        DESTINATION ${WALKMECH_CMAKE_DIR})
set(WALKMECH_PC_PREFIX ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/walkmech.pc.in ${CMAKE_CURRENT_BINARY_DIR}/walkmech.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/walkmech.pc DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/pkgconfig)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/walkmech)
