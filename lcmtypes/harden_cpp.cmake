# Hardens lcm-gen 1.3.1's C++ decoders against hostile input, run on the generated headers right
# after lcm-gen (cmake -DHEADER_DIR=<dir> -P harden_cpp.cmake).
#
# Why: the generated _decodeNoHash trusts array counts and string lengths read off the wire. A
# buffer with a valid fingerprint and a count of -1 makes std::vector::resize throw, a count of
# 2^31-1 allocates gigabytes before the bounds check, a count of 2^29+1 doubles overflows the
# `int` byte count in lcm_coretypes.h and reads past the buffer, and a string length of 0 or less
# makes std::string::assign throw. aloftd decodes whatever arrives on the bus, so each of these
# must be a clean decode failure (< 0) instead. Every array element and every string takes at
# least one byte on the wire, so a count or length above the bytes left is always a truncated or
# forged message. Bounding counts by the bytes left keeps lcm_coretypes.h's `int` byte sizes from
# overflowing only while buffers stay under 2^28 bytes, so decode() also refuses buffers of 256 MiB
# or more, far above any aloft message.
#
# The script fails the build if the generated code no longer has the shapes it patches, so an
# lcm-gen upgrade cannot silently drop the guards.
cmake_minimum_required(VERSION 3.25)
if(NOT HEADER_DIR)
  message(FATAL_ERROR "harden_cpp.cmake: pass -DHEADER_DIR=<folder of generated .hpp files>")
endif()
file(GLOB headers ${HEADER_DIR}/*.hpp)
if(NOT headers)
  message(FATAL_ERROR "harden_cpp.cmake: no generated headers in ${HEADER_DIR}")
endif()

foreach(header IN LISTS headers)
  file(READ ${header} code)

  string(REGEX MATCHALL "\\.resize\\(" resizes "${code}")
  string(REGEX REPLACE
    "this->([A-Za-z_0-9]+)\\.resize\\(this->([A-Za-z_0-9]+)\\);"
    "if(this->\\2 < 0 || this->\\2 > maxlen - pos) return -1; this->\\1.resize(this->\\2);"
    code "${code}")
  # (Patterns counted here must not contain ';': CMake would split a match into list items.)
  string(REGEX MATCHALL "< 0 \\|\\| this->[A-Za-z_0-9]+ > maxlen - pos\\) return -1" guarded_resizes
         "${code}")
  list(LENGTH resizes resize_count)
  list(LENGTH guarded_resizes guarded_resize_count)
  if(NOT resize_count EQUAL guarded_resize_count)
    message(FATAL_ERROR "harden_cpp.cmake: ${header}: ${resize_count} resize calls but "
                        "${guarded_resize_count} guarded; lcm-gen's output changed shape")
  endif()

  string(REGEX MATCHALL "&__[A-Za-z_0-9]+_len[_]*, 1\\)" string_lengths "${code}")
  string(REGEX REPLACE
    "if\\((__[A-Za-z_0-9]+_len[_]*) > maxlen - pos\\) return -1;"
    "if(\\1 < 1 || \\1 > maxlen - pos) return -1;"
    code "${code}")
  # Each string decode reads its length into a local __<name>_len(__) and then checks it; the
  # encode and size functions use strlen and have no such read.
  string(REGEX MATCHALL "_len[_]* < 1 \\|\\|" guarded_lengths "${code}")
  list(LENGTH string_lengths string_length_count)
  list(LENGTH guarded_lengths guarded_length_count)
  if(NOT string_length_count EQUAL guarded_length_count)
    message(FATAL_ERROR "harden_cpp.cmake: ${header}: ${string_length_count} string lengths read "
                        "but ${guarded_length_count} guarded; lcm-gen's output changed shape")
  endif()

  string(REPLACE
    "::decode(const void *buf, int offset, int maxlen)\n{\n"
    "::decode(const void *buf, int offset, int maxlen)\n{\n    \
if(maxlen < 0 || maxlen >= (1 << 28)) return -1; // aloft: see harden_cpp.cmake\n"
    code "${code}")
  string(REGEX MATCHALL "maxlen >= \\(1 << 28\\)" size_guards "${code}")
  list(LENGTH size_guards size_guard_count)
  if(NOT size_guard_count EQUAL 1)
    message(FATAL_ERROR "harden_cpp.cmake: ${header}: decode() not found in the expected form; "
                        "lcm-gen's output changed shape")
  endif()

  # decode() leaves its fingerprint uninitialised when the read fails; it returns before using it,
  # but GCC cannot see that once inlined and warns (-Wmaybe-uninitialized) in every caller.
  string(REPLACE "int64_t msg_hash;" "int64_t msg_hash = 0;" code "${code}")

  file(WRITE ${header} "${code}")
endforeach()
