# Included by the viewer's window tests: defines `launcher`, what runs a command with a
# display (empty when there is one, else xvfb-run -a). When there is neither, `launcher`
# stays undefined after printing "SKIPPED: ..." (SKIP_REGULAR_EXPRESSION), and the
# including script returns: `return()` here would only leave this file.
unset(launcher)
if("$ENV{DISPLAY}" STREQUAL "" AND "$ENV{WAYLAND_DISPLAY}" STREQUAL "")
  find_program(XVFB_RUN xvfb-run)
  if(NOT XVFB_RUN)
    message("SKIPPED: no DISPLAY and no xvfb-run (Debian package xvfb): cannot open a window")
  else()
    set(launcher "${XVFB_RUN}" -a -s "-screen 0 1024x768x24")
  endif()
else()
  set(launcher "")
endif()
