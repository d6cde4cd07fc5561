# ptvr_forbid_links(<target> <regex>...): configuration fails when anything <target>
# links, directly or through the libraries it links (PUBLIC, PRIVATE or INTERFACE), is a
# target whose name matches one of the regexes. Keeps a layer's promise checkable, e.g.
# that ptvr_sort builds without GL. Checked once every target of the project exists.
function(ptvr_forbid_links target)
  cmake_language(EVAL CODE "
    cmake_language(DEFER DIRECTORY \"${PROJECT_SOURCE_DIR}\" CALL
      _ptvr_check_forbidden_links [[${target}]] [[${ARGN}]])")
endfunction()

# The targets `target` links, transitively; $<LINK_ONLY:x> counts as x, and other
# generator expressions (configuration-dependent flags) are left out.
function(_ptvr_link_closure target out)
  set(seen "")
  set(todo "${target}")
  while(todo)
    list(POP_FRONT todo t)
    if(NOT TARGET "${t}" OR "${t}" IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${t}")
    get_target_property(alias "${t}" ALIASED_TARGET)
    if(alias)
      list(APPEND todo "${alias}")
    endif()
    set(links "")
    foreach(prop INTERFACE_LINK_LIBRARIES LINK_LIBRARIES)
      get_target_property(l "${t}" ${prop})
      if(l AND NOT (prop STREQUAL "LINK_LIBRARIES" AND NOT t STREQUAL target))
        list(APPEND links ${l})
      endif()
    endforeach()
    foreach(l IN LISTS links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      if(NOT l MATCHES "\\$<")
        list(APPEND todo "${l}")
      endif()
    endforeach()
  endwhile()
  list(REMOVE_ITEM seen "${target}")
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()

function(_ptvr_check_forbidden_links target regexes)
  _ptvr_link_closure("${target}" closure)
  foreach(dep IN LISTS closure)
    foreach(re IN LISTS regexes)
      if(dep MATCHES "${re}")
        message(FATAL_ERROR "${target} must not link ${dep} (matches '${re}'); it links: ${closure}")
      endif()
    endforeach()
  endforeach()
endfunction()
