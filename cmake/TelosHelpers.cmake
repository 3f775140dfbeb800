# telos_warnings(target): the project's own warning set, private to each target.
function(telos_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  # GCC 12 at -O3 reports -Wrestrict inside libstdc++'s own std::string concatenation (GCC bug
  # 105329, fixed in GCC 13): a false positive in inlined library code, so off for GCC 12 only.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# telos_library(name [INTERFACE] [EXPORT set] [NO_INSTALL] SOURCES ... DEPS ...): one static
# library per folder, aliased telos::<name>, with its public headers under <folder>/include. The
# libraries are static and position-independent, so the Python module (a shared object) can link
# them. Unless NO_INSTALL, `cmake --install` puts the archive under lib/ and the headers under
# include/, and the target joins the export set `EXPORT` (default telosTargets), which an
# installed telosConfig.cmake imports as telos::<name>. INTERFACE: no sources, no archive, only
# the DEPS in one name (an umbrella such as telos::scenarios over its sub-libraries).
# tests/lint/layering_test.py reads the DEPS of every telos_library call and checks them against
# the dependency table of docs/design.md.
function(telos_library name)
  cmake_parse_arguments(ARG "NO_INSTALL;INTERFACE" "EXPORT" "SOURCES;DEPS" ${ARGN})
  if(ARG_INTERFACE)
    if(ARG_SOURCES)
      message(FATAL_ERROR "telos_library(${name} INTERFACE) takes no SOURCES")
    endif()
    add_library(telos_${name} INTERFACE)
    add_library(telos::${name} ALIAS telos_${name})
    target_link_libraries(telos_${name} INTERFACE ${ARG_DEPS})
    set_target_properties(telos_${name} PROPERTIES EXPORT_NAME ${name})
    if(NOT ARG_NO_INSTALL)
      if(NOT ARG_EXPORT)
        set(ARG_EXPORT telosTargets)
      endif()
      install(TARGETS telos_${name} EXPORT ${ARG_EXPORT})
    endif()
    return()
  endif()
  add_library(telos_${name} STATIC ${ARG_SOURCES})
  add_library(telos::${name} ALIAS telos_${name})
  target_include_directories(telos_${name} PUBLIC
                             $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(telos_${name} PUBLIC ${ARG_DEPS})
  set_target_properties(telos_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  telos_warnings(telos_${name})
  if(ARG_NO_INSTALL)
    return()
  endif()
  if(NOT ARG_EXPORT)
    set(ARG_EXPORT telosTargets)
  endif()
  install(TARGETS telos_${name} EXPORT ${ARG_EXPORT}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  # Each folder's headers once, even when a folder holds more than one library.
  get_property(installed GLOBAL PROPERTY TELOS_INSTALLED_HEADER_DIRS)
  set(headers ${CMAKE_CURRENT_SOURCE_DIR}/include)
  if(EXISTS ${headers} AND NOT headers IN_LIST installed)
    install(DIRECTORY ${headers}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
    set_property(GLOBAL APPEND PROPERTY TELOS_INSTALLED_HEADER_DIRS ${headers})
  endif()
endfunction()

# telos_module(name LOADED_BY library MACRO PREFIX SOURCES ... LINKS ...): a shared object that
# `library` opens with dlopen on first use (telos/core/shared_module.hpp), so that no program maps
# what it LINKS before it needs it. It links no telos code (its interface is header-only: the
# include directories of the folder and of telos::core), exports only its C entry point (hidden
# visibility otherwise), is built into <build>/<libdir>/telos/ and installed into
# <prefix>/<libdir>/telos/ (the same path relative to the program's directory: tools/ in the
# build tree, bin/ installed). `library` gets PREFIX_RELATIVE_DIR, PREFIX_INSTALL_PATH and
# PREFIX_BUILD_PATH, where it looks for the module, and building it builds the module.
function(telos_module name)
  cmake_parse_arguments(ARG "" "LOADED_BY;MACRO" "SOURCES;LINKS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                             $<TARGET_PROPERTY:telos_core,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(${name} PRIVATE ${ARG_LINKS})
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/telos
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  telos_warnings(${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/telos)
  add_dependencies(${ARG_LOADED_BY} ${name})
  file(RELATIVE_PATH relative ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/telos)
  target_compile_definitions(${ARG_LOADED_BY} PRIVATE
    ${ARG_MACRO}_RELATIVE_DIR="${relative}"
    ${ARG_MACRO}_INSTALL_PATH="${CMAKE_INSTALL_FULL_LIBDIR}/telos/${name}.so"
    ${ARG_MACRO}_BUILD_PATH="$<TARGET_FILE:${name}>")
endfunction()

# telos_test(name SOURCES ... DEPS ...): one GoogleTest binary, discovered by ctest.
function(telos_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} rapidcheck_gtest rapidcheck GTest::gmock
                                        GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  telos_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT
                       "TELOS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TELOS_PLAN_CACHE=${TELOS_TEST_PLAN_CACHE}")
endfunction()

# telos_benchmark(name SOURCES ... DEPS ...): one Google Benchmark binary under bench/.
function(telos_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  telos_warnings(${name})
endfunction()

# telos_program_link_options(target [STATIC_CXX_RUNTIME]): link options that shorten a program's
# start-up (docs/performance.md, start-up): `-O1` (optimised hash tables of the symbols it
# exports), `-z pack-relative-relocs` (its relative relocations as a compact DT_RELR bitmap,
# when the linker knows it) and, with STATIC_CXX_RUNTIME, the C++ runtime linked into the program
# (`-static-libstdc++`): the dynamic loader then maps and relocates one shared object fewer and
# binds about 1,700 fewer symbols at start-up. STATIC_CXX_RUNTIME is for a program that links no
# shared C++ library: the modules it opens later with dlopen bring the shared runtime along for
# their own code, and nothing C++ is shared between the two but what the modules' header-only,
# virtual interfaces pass (std::string, std::vector, std::unique_ptr, all allocated through
# malloc). The unwinder stays shared (libgcc_s), so an exception crosses a module's frames with
# one unwinder. Sanitizer builds keep the shared runtime: their runtime intercepts its entry
# points.
include(CheckLinkerFlag)
check_linker_flag(CXX "LINKER:-z,pack-relative-relocs" TELOS_HAVE_PACK_RELATIVE_RELOCS)
function(telos_program_link_options target)
  cmake_parse_arguments(ARG "STATIC_CXX_RUNTIME" "" "" ${ARGN})
  target_link_options(${target} PRIVATE LINKER:-O1)
  if(TELOS_HAVE_PACK_RELATIVE_RELOCS)
    target_link_options(${target} PRIVATE LINKER:-z,pack-relative-relocs)
  endif()
  if(ARG_STATIC_CXX_RUNTIME AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    target_link_options(${target} PRIVATE -static-libstdc++)
  endif()
endfunction()
