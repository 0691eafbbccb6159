# SPDX-License-Identifier: BSD-3-Clause
# Writes a section-1 manual page from a program's own --help (the reference
# text of every perch program), so that `man perch-companion` on the vehicle
# shows what `perch-companion --help` shows. Run as a script:
#
#   cmake -DPROGRAM=<exe> -DNAME=<name> -DSUMMARY=<one line> -DVERSION=<v>
#         [-DEMULATOR=<qemu ...>] -DOUT=<file.1.gz> -P cmake/manpage.cmake
#
# The help text goes in verbatim (.nf), with roff's escape character and
# line-leading control characters made literal (some programs print their
# help on stderr: both streams are taken); the date is the build's
# (SOURCE_DATE_EPOCH when set, so a package rebuild gives the same bytes).
foreach(v PROGRAM NAME SUMMARY VERSION OUT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "manpage.cmake: -D${v}= is required")
  endif()
endforeach()
separate_arguments(emulator UNIX_COMMAND "${EMULATOR}")
execute_process(COMMAND ${emulator} ${PROGRAM} --help
                OUTPUT_VARIABLE help ERROR_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR help STREQUAL "")
  message(FATAL_ERROR "manpage.cmake: `${PROGRAM} --help` exited ${rc}: ${help}")
endif()
string(REPLACE "\\" "\\e" help "${help}")
# A line that begins with . or ' would be a roff request.
string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
string(REGEX REPLACE "\n+$" "" help "${help}")
string(TIMESTAMP date "%Y-%m-%d" UTC)
string(TOUPPER "${NAME}" upper)
string(REPLACE "-" "\\-" name_roff "${NAME}")
set(page ".TH ${upper} 1 ${date} \"perch ${VERSION}\" \"perch manual\"
.SH NAME
${name_roff} \\- ${SUMMARY}
.SH SYNOPSIS AND OPTIONS
The text below is what
.B ${name_roff} \\-\\-help
prints.
.PP
.nf
${help}
.fi
.SH SEE ALSO
The README files in /usr/share/doc/perch\\-companion and
/usr/share/doc/perch\\-tools.
")
get_filename_component(out_dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
string(REGEX REPLACE "\\.gz$" "" plain "${OUT}")
file(WRITE "${plain}" "${page}")
execute_process(COMMAND gzip -9nf "${plain}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "manpage.cmake: gzip ${plain} failed")
endif()
