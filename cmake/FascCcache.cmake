# Use ccache when it is installed; CCACHE_BASEDIR lets a fresh build folder hit the cache.
find_program(FASC_CCACHE ccache)
if(FASC_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${FASC_CCACHE})
endif()
