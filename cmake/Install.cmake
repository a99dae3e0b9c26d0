# `cmake --install build --prefix P` installs the library as a CMake package and a pkg-config file:
#   P/include/unilight/*.h, techniques.inc  the public API
#   P/include/unilight/glsl/*              GLSL includes for the caller's own shaders
#   P/lib/libunilight*.a                   the library (static) and the layers it is built from
#   P/lib/cmake/unilight/                  unilightConfig.cmake + version file: unilight::unilight
#   P/lib/pkgconfig/unilight.pc
include(CMakePackageConfigHelpers)

# unilight is built from layers (core <- loaders, gpu <- techniques); each is a static archive, so
# each is installed and exported, and unilight::unilight brings them along.
set(UNILIGHT_INSTALLED_TARGETS unilight unilight_gpu unilight_core unilight_loaders unilight_shaders)
install(TARGETS ${UNILIGHT_INSTALLED_TARGETS} EXPORT unilightTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/unilight" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
 FILES_MATCHING PATTERN "*.h" PATTERN "*.inc")
# GLSL for the caller's shaders: the culled lights' loop, the point-light equation and the surface
# response it calls (GLSL and C++ in one header each) and the shared struct layouts it reads.
install(FILES "${PROJECT_SOURCE_DIR}/src/culling/lights.glsl"
  "${PROJECT_SOURCE_DIR}/shaders/common/point_light.h" "${PROJECT_SOURCE_DIR}/shaders/common/brdf.h"
  "${PROJECT_SOURCE_DIR}/shaders/common/shared_types.h"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/unilight/glsl)
install(EXPORT unilightTargets NAMESPACE unilight:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/unilight)

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/unilightConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/unilightConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/unilight
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/unilightConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/unilightConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/unilightConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/unilight)

file(RELATIVE_PATH UNILIGHT_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" UNILIGHT_PC_TO_PREFIX "${UNILIGHT_PC_TO_PREFIX}")
configure_file("${CMAKE_CURRENT_LIST_DIR}/unilight.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/unilight.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/unilight.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
