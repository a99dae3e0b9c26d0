# make test installs the package into a temporary prefix and builds the examples against it as
# separate projects (find_package and pkg-config), so a broken install fails CI. One fixture:
#   Package.Install -> Package.MinimalBuild -> Package.MinimalRun
#                   -> Package.PkgConfigBuild
#                   -> Package.ReadmeIsTheMinimalExample (no install needed)
set(UNILIGHT_PACKAGE_DIR "${CMAKE_BINARY_DIR}/package-test")
set(UNILIGHT_PACKAGE_PREFIX "${UNILIGHT_PACKAGE_DIR}/prefix")
find_program(UNILIGHT_PKG_CONFIG pkg-config REQUIRED)
# The examples build with the same compiler and launcher (ccache) as this build.
set(UNILIGHT_EXAMPLE_ARGS "-DCMAKE_PREFIX_PATH=${UNILIGHT_PACKAGE_PREFIX}" "-DCMAKE_BUILD_TYPE=Release"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND UNILIGHT_EXAMPLE_ARGS "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
list(JOIN UNILIGHT_EXAMPLE_ARGS " " UNILIGHT_EXAMPLE_ARGS)

add_test(NAME Package.Install
  COMMAND ${CMAKE_COMMAND} -E env --unset=DESTDIR
          sh -c "rm -rf '${UNILIGHT_PACKAGE_PREFIX}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${UNILIGHT_PACKAGE_PREFIX}'")
set_tests_properties(Package.Install PROPERTIES FIXTURES_SETUP unilight_package TIMEOUT 120)

add_test(NAME Package.MinimalBuild
  COMMAND sh -c "rm -rf '${UNILIGHT_PACKAGE_DIR}/minimal' && '${CMAKE_COMMAND}' -S '${PROJECT_SOURCE_DIR}/examples/minimal' -B '${UNILIGHT_PACKAGE_DIR}/minimal' ${UNILIGHT_EXAMPLE_ARGS} && '${CMAKE_COMMAND}' --build '${UNILIGHT_PACKAGE_DIR}/minimal'")
set_tests_properties(Package.MinimalBuild PROPERTIES FIXTURES_REQUIRED unilight_package
  FIXTURES_SETUP unilight_minimal TIMEOUT 300)

# Runs as written: it must leave frame.png (a PNG) in its working folder.
add_test(NAME Package.MinimalRun
  COMMAND sh -c "rm -f frame.png && '${UNILIGHT_PACKAGE_DIR}/minimal/minimal' && head -c 8 frame.png | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
  WORKING_DIRECTORY "${UNILIGHT_PACKAGE_DIR}")
set_tests_properties(Package.MinimalRun PROPERTIES FIXTURES_REQUIRED unilight_minimal TIMEOUT 120)

# The same example through pkg-config and a plain compiler line.
add_test(NAME Package.PkgConfigBuild
  COMMAND sh -c "PKG_CONFIG_PATH='${UNILIGHT_PACKAGE_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig' && export PKG_CONFIG_PATH && '${UNILIGHT_PKG_CONFIG}' --validate unilight && ${CMAKE_CXX_COMPILER_LAUNCHER} '${CMAKE_CXX_COMPILER}' -std=c++20 -O1 '${PROJECT_SOURCE_DIR}/examples/minimal/main.cpp' -o '${UNILIGHT_PACKAGE_DIR}/minimal-pkgconfig' $('${UNILIGHT_PKG_CONFIG}' --cflags --libs unilight)")
set_tests_properties(Package.PkgConfigBuild PROPERTIES FIXTURES_REQUIRED unilight_package TIMEOUT 300)

# The README's Library block is examples/minimal/main.cpp from its #include on, line for line.
add_test(NAME Package.ReadmeIsTheMinimalExample
  COMMAND sh -c "sed -n '/^#include <unilight/,$p' '${PROJECT_SOURCE_DIR}/examples/minimal/main.cpp' > '${UNILIGHT_PACKAGE_DIR}-example.txt' && awk '/^## Library/{s=1} s&&/^```cpp/{c=1;next} c&&/^```/{exit} c' '${PROJECT_SOURCE_DIR}/README.md' | diff '${UNILIGHT_PACKAGE_DIR}-example.txt' -")
