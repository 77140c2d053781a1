# Every dependency comes from Debian 12's packages (scripts/install-deps.sh installs them).
find_package(antlr4-runtime 4.9 EXACT REQUIRED CONFIG)
find_package(fmt 9 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(CLI11 2 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
if(FASC_TESTS)
  find_package(doctest 2.4 REQUIRED CONFIG)
endif()

# The imported runtime targets carry no include directory and link -luuid, which they do not
# use (see shared notes/antlr-on-debian.md).
foreach(_antlr antlr4_shared antlr4_static)
  target_include_directories(${_antlr} INTERFACE ${ANTLR4_INCLUDE_DIR})
  set_property(TARGET ${_antlr} PROPERTY IMPORTED_LINK_INTERFACE_LIBRARIES_NONE "")
  set_property(TARGET ${_antlr} PROPERTY INTERFACE_LINK_LIBRARIES "")
endforeach()
