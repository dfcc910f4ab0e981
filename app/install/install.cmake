# What `cmake --install build --prefix P` puts under P, and the Debian package of it
# (`cpack -G DEB` in the build folder): the tools, their bash completion and manual pages
# (made from the tools' --help after each is linked; the pages only when help2man is
# installed), the GUI's desktop entry, icon and log MIME type, the docs, the sample logs
# and the variants.
include(GNUInstallDirs)
set(SKILLSCOPE_SHARE_OUT "${PROJECT_BINARY_DIR}/share")
find_program(SKILLSCOPE_HELP2MAN help2man)

# Completion and manual page of one tool, written when it is linked. `gui_flag` is "" or
# "--gui".
function(skillscope_tool_extras target gui_flag)
  set(cmds COMMAND ${CMAKE_COMMAND} -E make_directory "${SKILLSCOPE_SHARE_OUT}/completions"
      COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/make-completion.sh" ${gui_flag}
              "$<TARGET_FILE:${target}>" > "${SKILLSCOPE_SHARE_OUT}/completions/${target}")
  if(SKILLSCOPE_HELP2MAN)
    list(APPEND cmds COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/make-manpages.sh"
         "${SKILLSCOPE_SHARE_OUT}/man" ${gui_flag} "$<TARGET_FILE:${target}>")
  endif()
  add_custom_command(TARGET ${target} POST_BUILD ${cmds} VERBATIM)
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} OPTIONAL)
  install(FILES "${SKILLSCOPE_SHARE_OUT}/completions/${target}"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions OPTIONAL)
  install(FILES "${SKILLSCOPE_SHARE_OUT}/man/${target}.1"
          DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 OPTIONAL)
endfunction()

skillscope_tool_extras(skillscope "")
if(SKILLSCOPE_BUILD_GUI)
  skillscope_tool_extras(skillscope-gui "--gui")
  install(FILES "${CMAKE_CURRENT_LIST_DIR}/skillscope-gui.desktop"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES "${CMAKE_CURRENT_LIST_DIR}/skillscope.svg"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES "${CMAKE_CURRENT_LIST_DIR}/skillscope-log.xml"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
endif()

install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION ${CMAKE_INSTALL_DOCDIR}
        PATTERN "variants" EXCLUDE)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/variants/"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/skillscope/variants)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/sample_logs/"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/skillscope/sample_logs)

# The Debian package. Its runtime dependencies are the Debian 12 packages of the shared
# libraries the tools link (ldd, then dpkg -S), written out so that the package does not
# depend on the machine that builds it.
set(CPACK_PACKAGE_NAME skillscope)
set(CPACK_PACKAGE_VENDOR "skillscope")
set(CPACK_PACKAGE_CONTACT "skillscope maintainers <skillscope@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "RoboCup SSL log analysis, skill replay and match reports")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
set(skillscope_deb_depends libc6 libstdc++6 libgcc-s1 zlib1g libprotobuf32 libsqlite3-0
    libisal2 libbox2d2 libxxhash0)
if(SKILLSCOPE_BUILD_GUI)
  list(APPEND skillscope_deb_depends libqt6core6 libqt6gui6 libqt6widgets6 libqt6svg6
       libqt6charts6)
endif()
list(JOIN skillscope_deb_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Reads RoboCup Small Size League match logs, re-executes the CMDragons skill decision\n algorithm, produces the paper's Table 1, compares skill variants, writes HTML match\n reports, and replays a game in a Qt 6 GUI with skill overlays.")
set(CPACK_GENERATOR DEB)
include(CPack)
