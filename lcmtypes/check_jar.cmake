# Test of the Java jar (ctest lcmtypes_jar_contents): every type is in it as aloft/<type>.class,
# and lcm-spy's type discovery finds each by its fingerprint.
#   cmake -DJAR=... -DJAR_TOOL=... -DJAVA=... -DLCM_JAR=... -DTYPES=a_t,b_t -P check_jar.cmake
cmake_minimum_required(VERSION 3.25)
foreach(variable JAR JAR_TOOL JAVA LCM_JAR TYPES)
  if(NOT ${variable})
    message(FATAL_ERROR "check_jar.cmake: -D${variable}=... is required")
  endif()
endforeach()
if(NOT EXISTS ${JAR})
  message(FATAL_ERROR "${JAR} does not exist; build the aloft_lcmtypes_java target")
endif()
string(REPLACE "," ";" types "${TYPES}")

execute_process(COMMAND ${JAR_TOOL} tf ${JAR}
  OUTPUT_VARIABLE listing RESULT_VARIABLE listed)
if(NOT listed EQUAL 0)
  message(FATAL_ERROR "${JAR_TOOL} tf ${JAR} failed (${listed})")
endif()
string(REPLACE "\n" ";" entries "${listing}")
set(missing "")
foreach(type_name IN LISTS types)
  if(NOT "aloft/${type_name}.class" IN_LIST entries)
    list(APPEND missing aloft/${type_name}.class)
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "${JAR} lacks ${missing}")
endif()
list(LENGTH types type_count)
message(STATUS "${JAR}: all ${type_count} aloft/*.class present")

get_filename_component(here ${CMAKE_CURRENT_LIST_FILE} DIRECTORY)
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env CLASSPATH=${JAR}
          ${JAVA} -Djava.awt.headless=true -cp ${LCM_JAR} ${here}/SpyDiscoveryCheck.java
          ${JAR} ${types}
  RESULT_VARIABLE discovered)
if(NOT discovered EQUAL 0)
  message(FATAL_ERROR "lcm-spy's type discovery does not find every aloft type (${discovered})")
endif()
