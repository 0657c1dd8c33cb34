# libaloft: the pure, single-threaded core, one static library per part (lib/PART, its headers in
# include/aloft/PART). lib/layers.txt says which parts each is built on; every part links those
# and sees only their headers and its own, so an include or a call across the layering fails to
# build (tests/layering). `aloft` is the whole library, what the programs and tests link.
include(GNUInstallDirs)

# lib/layers.txt → ALOFT_PARTS (bottom up), ALOFT_PART_<part>_ON (the parts it is built on) and
# ALOFT_PART_<part>_BELOW (every part under it).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/layers.txt layer_lines REGEX "^[a-z_]+:")
set(ALOFT_PARTS "")
foreach(line IN LISTS layer_lines)
  string(REGEX MATCH "^([a-z_]+):(.*)$" _ "${line}")
  set(part ${CMAKE_MATCH_1})
  string(STRIP "${CMAKE_MATCH_2}" on)
  separate_arguments(on UNIX_COMMAND "${on}")
  set(below "")
  foreach(lower IN LISTS on)
    if(NOT lower IN_LIST ALOFT_PARTS)
      message(FATAL_ERROR "lib/layers.txt: ${part} is built on '${lower}', which is not a part "
                          "listed above it")
    endif()
    list(APPEND below ${lower} ${ALOFT_PART_${lower}_BELOW})
  endforeach()
  list(REMOVE_DUPLICATES below)
  list(APPEND ALOFT_PARTS ${part})
  set(ALOFT_PART_${part}_ON ${on})
  set(ALOFT_PART_${part}_BELOW ${below})
endforeach()

# The part in this folder (lib/PART): the static library aloft_PART of its .cpp files (an
# INTERFACE library when it has none), linking the parts lib/layers.txt builds it on. Its sources
# compile against folders of the build that hold aloft/PART and aloft/LOWER for each part under it
# (links to include/aloft/...), and nothing else of include/, so that a header from beside or
# above does not compile. The whole include/ is `aloft`'s usage requirement, not a part's: what
# links `aloft` includes any part's headers, as the programs and tests always have.
function(aloft_add_part part)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  set(layers ${CMAKE_BINARY_DIR}/lib/layers)
  file(MAKE_DIRECTORY ${layers}/${part}/aloft)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/lib/include/aloft/${part} ${layers}/${part}/aloft/${part}
       SYMBOLIC)
  set(parts_below "")
  foreach(lower IN LISTS ALOFT_PART_${part}_ON)
    list(APPEND parts_below aloft_${lower})
  endforeach()
  if(sources)
    add_library(aloft_${part} STATIC ${sources})
    set(scope PUBLIC)
    set(visible ${layers}/${part})
    foreach(lower IN LISTS ALOFT_PART_${part}_BELOW)
      list(APPEND visible ${layers}/${lower})
    endforeach()
    target_include_directories(aloft_${part} PRIVATE ${visible})
    target_link_libraries(aloft_${part} PRIVATE $<BUILD_INTERFACE:aloft_options>)
  else()
    add_library(aloft_${part} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(aloft_${part} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(aloft_${part} ${scope} ${parts_below})
  target_compile_features(aloft_${part} ${scope} cxx_std_20)
endfunction()

foreach(part IN LISTS ALOFT_PARTS)
  add_subdirectory(${part})
  if(NOT TARGET aloft_${part})
    message(FATAL_ERROR "lib/${part}/CMakeLists.txt must call aloft_add_part(${part})")
  endif()
endforeach()

# The whole library. `ninja aloft` builds every part (an INTERFACE library builds only when it has
# sources: its headers, listed for IDEs).
file(GLOB_RECURSE ALOFT_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp)
add_library(aloft INTERFACE ${ALOFT_PUBLIC_HEADERS})
set(ALOFT_LIBRARY_TARGETS "")
foreach(part IN LISTS ALOFT_PARTS)
  list(APPEND ALOFT_LIBRARY_TARGETS aloft_${part})
endforeach()
target_include_directories(aloft INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aloft INTERFACE ${ALOFT_LIBRARY_TARGETS})
add_dependencies(aloft ${ALOFT_LIBRARY_TARGETS})
list(APPEND ALOFT_LIBRARY_TARGETS aloft)
# Every library target, in link order (the packaging installs and exports exactly these).
set(ALOFT_LIBRARY_TARGETS ${ALOFT_LIBRARY_TARGETS} PARENT_SCOPE)

# What each target links, as the build has it once every CMakeLists has run (a
# target_link_libraries anywhere counts), for tests/layering/check_layering.py to hold against
# lib/layers.txt: one line per target and property, the entries as written (generator expressions
# included).
set_property(GLOBAL PROPERTY ALOFT_PARTS ${ALOFT_PARTS})
function(aloft_write_part_links)
  get_property(parts GLOBAL PROPERTY ALOFT_PARTS)
  set(links "")
  foreach(part IN LISTS parts)
    foreach(property IN ITEMS LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(entries aloft_${part} ${property})
      if(NOT entries)
        set(entries "")
      endif()
      string(REPLACE ";" " " entries "${entries}")
      string(APPEND links "aloft_${part} ${property}: ${entries}\n")
    endforeach()
  endforeach()
  file(WRITE ${CMAKE_BINARY_DIR}/lib/layering-links.txt "${links}")
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL aloft_write_part_links)
