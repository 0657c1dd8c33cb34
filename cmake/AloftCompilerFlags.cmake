# Warnings and sanitizers applied to every aloft target through the aloft_options interface.
add_library(aloft_options INTERFACE)
target_compile_options(aloft_options INTERFACE -Wall -Wextra -Wpedantic)
if(ALOFT_SANITIZE)
  target_compile_options(aloft_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(aloft_options INTERFACE -fsanitize=address,undefined)
endif()
if(ALOFT_SANITIZE_THREAD)
  target_compile_options(aloft_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(aloft_options INTERFACE -fsanitize=thread)
endif()
