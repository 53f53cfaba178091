# Edits of C++ source text that survive clang-format: a quoted fragment is found "modulo white
# space", so that a typical mistake (rt_mistake in cmake/RtTests.cmake) still applies after the
# solution it edits has been reformatted (a line broken in two, indentation or spaces changed).
#
# The fragment is read as tokens: between two word characters (letters, digits, _ and any
# non-ASCII byte) a run of white space in the fragment matches any run of white space in the
# text, line breaks included, and no white space matches none (`unsigned int` stays two
# words, `ab` never matches `a b`); next to punctuation, any white space or none matches any
# or none, since the formatter adds and removes it there (`f(a,b)` matches `f(\n    a, b)`).
# White space at either end of the fragment is ignored. Used by tests/common/edit_test.cmake.

set(RT_EDIT_PUNCTUATION "!\"#$%&'()*+,-./:;<=>?@[\\]^`{|}~")
set(RT_EDIT_SPACE "[ \t\r\n]")

# rt_edit_pattern(<out-var> <fragment>): the CMake regular expression that matches <fragment>
# as described above (every punctuation character escaped, so no regex specials remain).
function(rt_edit_pattern out fragment)
  string(LENGTH "${fragment}" length)
  set(pattern "")
  set(previous "")  # kind of the previous non-space character: "", word or punct
  set(space_before FALSE)
  if(length GREATER 0)
    math(EXPR last "${length} - 1")
    foreach(i RANGE 0 ${last})
      string(SUBSTRING "${fragment}" ${i} 1 c)
      if(c STREQUAL " " OR c STREQUAL "\t" OR c STREQUAL "\n" OR c STREQUAL "\r")
        set(space_before TRUE)
        continue()
      endif()
      string(FIND "${RT_EDIT_PUNCTUATION}" "${c}" punct)
      if(punct EQUAL -1)
        set(kind word)
      else()
        set(kind punct)
      endif()
      if(previous STREQUAL "word" AND kind STREQUAL "word")
        if(space_before)
          string(APPEND pattern "${RT_EDIT_SPACE}+")
        endif()
      elseif(NOT previous STREQUAL "")
        string(APPEND pattern "${RT_EDIT_SPACE}*")
      endif()
      if(kind STREQUAL "punct")
        string(APPEND pattern "\\${c}")
      else()
        string(APPEND pattern "${c}")
      endif()
      set(previous ${kind})
      set(space_before FALSE)
    endforeach()
  endif()
  set(${out} "${pattern}" PARENT_SCOPE)
endfunction()

# rt_edit_find(<text> <fragment> <start-var> <length-var> <count-var>): where <fragment> first
# occurs in <text> modulo white space (byte offset and length of the text it matched, -1 and 0
# when it does not occur) and how many times it occurs (non-overlapping).
function(rt_edit_find text fragment start_var length_var count_var)
  rt_edit_pattern(pattern "${fragment}")
  set(start -1)
  set(match_length 0)
  set(count 0)
  if(NOT pattern STREQUAL "")
    set(offset 0)
    set(rest "${text}")
    while(TRUE)
      string(REGEX MATCH "${pattern}" found "${rest}")
      if(found STREQUAL "")
        break()
      endif()
      # The leftmost match is also the first place where its exact text occurs.
      string(FIND "${rest}" "${found}" at)
      string(LENGTH "${found}" found_length)
      if(count EQUAL 0)
        math(EXPR start "${offset} + ${at}")
        set(match_length ${found_length})
      endif()
      math(EXPR count "${count} + 1")
      math(EXPR skip "${at} + ${found_length}")
      math(EXPR offset "${offset} + ${skip}")
      string(SUBSTRING "${rest}" ${skip} -1 rest)
    endwhile()
  endif()
  set(${start_var} ${start} PARENT_SCOPE)
  set(${length_var} ${match_length} PARENT_SCOPE)
  set(${count_var} ${count} PARENT_SCOPE)
endfunction()

# rt_edit_once(<text-var> <from> <to> <error-var> WHERE <name of the text>): replaces the one
# place where <from> occurs in the text modulo white space by <to>, verbatim. <error-var> is
# empty on success; otherwise the text is unchanged and <error-var> says why: <from> does not
# occur, or occurs more than once (the edit would be ambiguous).
function(rt_edit_once text_var from to error_var where_keyword where)
  if(NOT where_keyword STREQUAL "WHERE")
    message(FATAL_ERROR "rt_edit_once: WHERE <name of the text> is required")
  endif()
  set(text "${${text_var}}")
  rt_edit_find("${text}" "${from}" start length count)
  if(count EQUAL 0)
    set(${error_var} "'${from}' is not in ${where} any more (white space aside)" PARENT_SCOPE)
    return()
  elseif(count GREATER 1)
    string(CONCAT error "'${from}' is in ${where} ${count} times (white space aside); "
                        "quote enough to name one place")
    set(${error_var} "${error}" PARENT_SCOPE)
    return()
  endif()
  string(SUBSTRING "${text}" 0 ${start} before)
  math(EXPR end "${start} + ${length}")
  string(SUBSTRING "${text}" ${end} -1 after)
  set(${text_var} "${before}${to}${after}" PARENT_SCOPE)
  set(${error_var} "" PARENT_SCOPE)
endfunction()

# rt_edit_pairs(<text-var> <pairs-var> <error-var> WHERE <name>): every edit of the list
# <pairs-var> (from, to, from, to, ... as rt_mistake's REPLACE holds them) made once with
# rt_edit_once, in order; <error-var> is "" or the first edit's error.
function(rt_edit_pairs text_var pairs_var error_var where_keyword where)
  set(text "${${text_var}}")
  list(LENGTH ${pairs_var} count)
  math(EXPR last "${count} - 1")
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET ${pairs_var} ${i} from)
    list(GET ${pairs_var} ${j} to)
    rt_edit_once(text "${from}" "${to}" error ${where_keyword} "${where}")
    if(NOT error STREQUAL "")
      set(${error_var} "${error}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${text_var} "${text}" PARENT_SCOPE)
  set(${error_var} "" PARENT_SCOPE)
endfunction()
