# FASC_SANITIZE=ON instruments everything we compile (and links the runtimes) with ASan+UBSan.
if(FASC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC's maybe-uninitialized is unreliable under the sanitizers' instrumentation (it fires inside
  # libstdc++ headers); the plain build keeps it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
