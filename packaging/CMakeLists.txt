# Desktop integration, man pages, the sample and documentation, installed with the programs;
# and the Debian package (cpack -G DEB in the build folder, or the `package` target).
include(GNUInstallDirs)
# Debian's python3 (a pyenv python3 first in PATH would not see python3-torch, which
# `tofmpi-fpn --help` imports).
find_program(TOFMPI_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TOFMPI_SYSTEM_PYTHON)
  message(FATAL_ERROR "packaging needs Debian's /usr/bin/python3 (apt-get install python3)")
endif()

set(TOFMPI_APP_ID io.github.tofmpi.Studio)
if(TOFMPI_BUILD_GUI)
  install(FILES linux/${TOFMPI_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES linux/${TOFMPI_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/tofmpi.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${TOFMPI_APP_ID}.svg)
endif()

# Man pages: roff templates whose option lists are the installed programs' own --help texts.
set(man_dir ${PROJECT_BINARY_DIR}/man)
set(man_pages tofmpi)
set(man_programs tofmpi)
if(TOFMPI_WITH_MODEL)
  list(APPEND man_pages tofmpi-model)
  list(APPEND man_programs tofmpi-model)
endif()
if(TOFMPI_BUILD_GUI)
  list(APPEND man_pages tofmpi-studio)
  list(APPEND man_programs tofmpi-studio)
endif()
list(APPEND man_pages tofmpi-fpn)
set(man_args tofmpi=$<TARGET_FILE:tofmpi> tofmpi-fpn=${PROJECT_SOURCE_DIR}/app/tools/tofmpi-fpn.py)
if(TOFMPI_WITH_MODEL)
  list(APPEND man_args tofmpi-model=$<TARGET_FILE:tofmpi-model>)
endif()
if(TOFMPI_BUILD_GUI)
  list(APPEND man_args tofmpi-studio=$<TARGET_FILE:tofmpi-studio>)
endif()
set(man_outputs)
foreach(page IN LISTS man_pages)
  set(out ${man_dir}/${page}.1.gz)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${man_dir}
    COMMAND ${TOFMPI_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/man/make_manpage.py
            ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1.in ${out} ${PROJECT_VERSION} ${man_args}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1.in ${CMAKE_CURRENT_SOURCE_DIR}/man/make_manpage.py
            ${PROJECT_SOURCE_DIR}/app/tools/tofmpi-fpn.py ${man_programs}
    COMMENT "Writing the man page ${page}(1)"
    VERBATIM)
  list(APPEND man_outputs ${out})
endforeach()
add_custom_target(manpages ALL DEPENDS ${man_outputs})
install(FILES ${man_outputs} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The sample recording (app/CMakeLists.txt synthesizes it), opened by the studio without FILE.
install(FILES ${TOFMPI_SAMPLE} ${TOFMPI_SAMPLE}.camera.json ${TOFMPI_SAMPLE}.truth.json
              ${TOFMPI_SAMPLE}.truth.bin
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tofmpi/sample)

# Debian documentation: the copyright file and the Debian changelog (gzip -9n, as policy asks;
# the version 0.1.0-1 has a Debian revision, so it is changelog.Debian.gz).
set(doc_changelog ${PROJECT_BINARY_DIR}/packaging/changelog.Debian.gz)
add_custom_command(
  OUTPUT ${doc_changelog}
  COMMAND ${TOFMPI_SYSTEM_PYTHON} -c
          "import gzip,sys; d=open(sys.argv[1],'rb').read(); f=open(sys.argv[2],'wb'); g=gzip.GzipFile(filename='',mode='wb',fileobj=f,compresslevel=9,mtime=0); g.write(d); g.close(); f.close()"
          ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog ${doc_changelog}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog
  VERBATIM)
add_custom_target(debian_changelog ALL DEPENDS ${doc_changelog})
install(FILES debian/copyright ${doc_changelog} DESTINATION ${CMAKE_INSTALL_DOCDIR})

# CPack: one .deb, its Depends computed by dpkg-shlibdeps from the installed programs (so it is
# built against Debian's own libraries). Folders are 0755 whatever the builder's umask.
set(dir_mode OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS ${dir_mode})
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS ${dir_mode})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tofmpi)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(TOFMPI_PACKAGE_MAINTAINER "tofmpi developers <tofmpi@example.org>" CACHE STRING
    "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT "${TOFMPI_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TOFMPI_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# tofmpi-fpn is a Python script; PyTorch is needed only for it.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-torch, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The synopsis, then the long description (debian/description: plain text, paragraphs split
# by an empty line, no double quotes).
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ground truth for Time-of-Flight multipath planar correction")
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/debian/description description)
string(STRIP "${description}" description)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "${description}")
include(CPack)
