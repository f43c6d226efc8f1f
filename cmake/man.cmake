# Writes the man page usvplan.1.gz from the CLI's own help (cmake -P, called by the build):
#   cmake -DCLI=path/to/usvplan -DHELP2MAN=/usr/bin/help2man -DOUT=.../usvplan.1.gz -P man.cmake
# help2man turns `usvplan --help` and `usvplan --version` into the page; every subcommand's
# --help (the subcommands listed by `usvplan --help`) goes into a COMMANDS section, so a
# subcommand added to the CLI is in the page without editing this file.
foreach(v CLI HELP2MAN OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "man.cmake: -D${v}=... missing")
  endif()
endforeach()
get_filename_component(dir "${OUT}" DIRECTORY)
string(REGEX REPLACE "\\.gz$" "" page "${OUT}")
file(MAKE_DIRECTORY "${dir}")

execute_process(COMMAND "${CLI}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "man.cmake: ${CLI} --help failed (${rc})")
endif()

# roff-safe preformatted text: backslashes escaped, lines starting with . or ' defused.
function(roff_text in out)
  string(REPLACE "\\" "\\e" t "${in}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" t "\n${t}")
  string(REGEX REPLACE "^\n" "" t "${t}")
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

set(include "[COMMANDS]\nEach command has its own options; `usvplan COMMAND --help` prints them:\n")
string(REGEX MATCH "Subcommands:\n.*" subs "${help}")
string(REPLACE "\n" ";" lines "${subs}")
foreach(line IN LISTS lines)
  if(line MATCHES "^  ([a-z][a-z0-9-]*)( |$)")
    set(cmd "${CMAKE_MATCH_1}")
    execute_process(COMMAND "${CLI}" ${cmd} --help OUTPUT_VARIABLE sub RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "man.cmake: ${CLI} ${cmd} --help failed (${rc})")
    endif()
    string(REPLACE "${CLI}" "usvplan" sub "${sub}")  # CLI11 names the program as it was called
    roff_text("${sub}" sub)
    string(APPEND include ".SS \"usvplan ${cmd}\"\n.nf\n${sub}\n.fi\n")
  endif()
endforeach()
string(APPEND include "
[EXIT STATUS]
0 done, 1 no feasible plan or goal not reached, 2 bad input (one line on stderr naming the file,
the key path and the problem), 3 internal error.

[FILES]
.TP
.I share/usvplan/scenarios/
under the install prefix (/usr/share/usvplan/scenarios from the Debian package): the paper's
three scenes, the encounter set and the coast demo.
.TP
.I share/doc/usvplan/
the documentation (scenario format, planners, simulation, benchmarks, install).

[SEE ALSO]
The scenario file format: share/doc/usvplan/scenario-format.md. The Python module:
python3 -c 'import usvplan; help(usvplan)'.
")
file(WRITE "${dir}/usvplan.h2m" "${include}")

execute_process(COMMAND "${HELP2MAN}" --no-info --section 1
    --name "plan and simulate unmanned-surface-vessel voyages"
    --include "${dir}/usvplan.h2m" --output "${page}" "${CLI}"
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "man.cmake: help2man failed (${rc}): ${err}")
endif()
# gzip -n: no name or time stamp in the archive, so the same page gives the same bytes.
file(REMOVE "${OUT}")
execute_process(COMMAND gzip -9nf "${page}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}")
  message(FATAL_ERROR "man.cmake: gzip ${page} failed")
endif()
