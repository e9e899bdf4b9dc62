# install.cmake - `cmake --install` and `cpack -G DEB` (share/doc/install.md).
# Layout (GNUInstallDirs):
#   bin/ballast                      the program
#   share/ballast/models/*.lua       the presets
#   share/ballast/plugins/...        the shipped plugins
#   share/ballast/studies/*.lua      the study scripts (ballast run; paper-reproduction.md)
#   share/man/man1/ballast.1         the manual page
#   share/doc/ballast/...            the documentation
#   lib/<multiarch>/libballast.a     the core (include/ballast/), lib/.../pkgconfig/ballast.pc
# The program finds its data relative to its own location (src/lua/datadir.c):
# bin/../share/ballast, so the tree can be installed or moved anywhere;
# BALLAST_DATA_DIR overrides, and the build tree uses the source tree.
include(GNUInstallDirs)

set(BALLAST_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/ballast")
file(RELATIVE_PATH BALLAST_INSTALL_DATA_REL "/_/${CMAKE_INSTALL_BINDIR}" "/_/${BALLAST_INSTALL_DATADIR}")
if(TARGET ballast_lua)
  target_compile_definitions(ballast_lua PRIVATE BALLAST_INSTALL_DATA_REL="${BALLAST_INSTALL_DATA_REL}")
endif()

install(TARGETS ballast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY share/ballast/models DESTINATION ${BALLAST_INSTALL_DATADIR})
install(DIRECTORY share/ballast/studies DESTINATION ${BALLAST_INSTALL_DATADIR})
install(DIRECTORY plugins/ DESTINATION ${BALLAST_INSTALL_DATADIR}/plugins)
install(FILES share/man/man1/ballast.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY share/doc/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# libballast: the pure core and its public headers, for C programs that embed it
install(TARGETS ballast_core ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ballast DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# relocatable: the prefix is found from the .pc file's own directory
file(RELATIVE_PATH BALLAST_PC_PREFIX_REL "/_/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/_")
configure_file(${CMAKE_CURRENT_LIST_DIR}/ballast.pc.in ${CMAKE_BINARY_DIR}/ballast.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/ballast.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# cpack -G DEB
set(CPACK_PACKAGE_NAME ballast)
set(CPACK_PACKAGE_VENDOR "ballast")
set(CPACK_PACKAGE_CONTACT "ballast maintainers <ballast@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "terminal workbench for ballasted railway bridges under high-speed trains")
set(CPACK_PACKAGE_DESCRIPTION
    "Dynamics of ballasted railway bridges crossed by high-speed trains with the longitudinal\n track-bridge interaction of Koenig & Adam (2024): command line, Lua 5.4 and an ncursesw workbench.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
find_program(BALLAST_FILE_EXE file)
find_program(BALLAST_SHLIBDEPS_EXE dpkg-shlibdeps)
if(BALLAST_FILE_EXE AND BALLAST_SHLIBDEPS_EXE)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON) # Depends from the linked shared libraries
else()                                   # without file(1) or dpkg-dev: the libraries by name
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libc6, libgomp1, liblapacke, libopenblas0 | libopenblas0-pthread, liblua5.4-0, libncursesw6, libtinfo6, libnettle8")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox | gnuplot")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
