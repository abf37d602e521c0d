cmake_minimum_required(VERSION 3.20)
project(vernacopter VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Natural-language drone planning through Signal Temporal Logic")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(VERNACOPTER_BUILD_TESTS "Build the Boost.Test suites" ${PROJECT_IS_TOP_LEVEL})
option(VERNACOPTER_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(VERNACOPTER_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(VERNACOPTER_BUILD_TOOLS "Build the vernacopter command-line program" ${PROJECT_IS_TOP_LEVEL})
option(VERNACOPTER_WITH_HTTP "Build the HTTP chat backend (vernacopter::http: agent/openai.hpp, libcurl)"
       ${PROJECT_IS_TOP_LEVEL})
# Install rules only when this is the top-level project (as {fmt} does): a parent that pulls
# vernacopter in with add_subdirectory or FetchContent decides what it installs.
option(VERNACOPTER_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_CXX_EXTENSIONS OFF)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

# The library: headers only, Eigen and Boost. Headers that need another dependency get a
# target of their own that declares it, so a consumer never relies on what happens to sit in
# /usr/include:
#   vernacopter::vernacopter  formulas, parser, encoder, solver, planner, simulation, SVG: no JSON
#   vernacopter::json         what reads or writes JSON: scenario files, the exports for
#                             flight stacks (exports/), run records and transcripts, the
#                             agent loops with the offline and replay backends,
#                             eval/: + nlohmann/json
#   vernacopter::http         agent/openai.hpp, the OpenAI-compatible chat backend
#                             (VERNACOPTER_WITH_HTTP): + libcurl
add_library(vernacopter INTERFACE)
add_library(vernacopter::vernacopter ALIAS vernacopter)
target_compile_features(vernacopter INTERFACE cxx_std_20)
include(cmake/vernacopterPages.cmake)
target_include_directories(vernacopter INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${VERNACOPTER_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vernacopter INTERFACE Eigen3::Eigen Boost::headers)

find_package(nlohmann_json 3 QUIET)
if(nlohmann_json_FOUND)
  add_library(vernacopter_json INTERFACE)
  add_library(vernacopter::json ALIAS vernacopter_json)
  set_target_properties(vernacopter_json PROPERTIES EXPORT_NAME json)
  target_link_libraries(vernacopter_json INTERFACE vernacopter nlohmann_json::nlohmann_json)
endif()

# Warnings for our own targets only; users of the installed headers choose their own.
add_library(vernacopter_warnings INTERFACE)
target_compile_options(vernacopter_warnings INTERFACE -Wall -Wextra -Wpedantic)
# CI's presets turn this on, so a new warning fails the run instead of scrolling past.
option(VERNACOPTER_WARNINGS_AS_ERRORS "Compile our own targets with -Werror" OFF)
if(VERNACOPTER_WARNINGS_AS_ERRORS)
  target_compile_options(vernacopter_warnings INTERFACE -Werror)
endif()

set(VERNACOPTER_SHARE_DIR "${PROJECT_SOURCE_DIR}/share")

# The HTTP chat backend (include/vernacopter/agent/openai.hpp): the rest of agent/ needs JSON only.
if(VERNACOPTER_WITH_HTTP)
  find_package(CURL REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(vernacopter_http INTERFACE)
  add_library(vernacopter::http ALIAS vernacopter_http)
  set_target_properties(vernacopter_http PROPERTIES EXPORT_NAME http)
  target_link_libraries(vernacopter_http INTERFACE vernacopter::json CURL::libcurl)
  # Code that can do without the HTTP backend (the `plan` command, tests) asks for it by this.
  target_compile_definitions(vernacopter_http INTERFACE VERNACOPTER_AGENT_HTTP=1)
endif()

# The Python module `vernacopter` (python/: pybind11, numpy), on when they are found.
if(PROJECT_IS_TOP_LEVEL OR VERNACOPTER_PYTHON)
  include(cmake/vernacopterPython.cmake)
endif()
option(VERNACOPTER_PYTHON "Build the Python module (python/; pybind11, numpy)"
       ${vernacopter_python_found})

# The API reference (Doxygen over the header comments): `--target docs`; tests/ runs it too.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
                    COMMENT "API reference: ${PROJECT_BINARY_DIR}/docs/html/index.html" VERBATIM)
endif()

# The tool before the tests: its translation unit is among the longest, and Ninja starts the
# compiles in the order they are defined (tests/CMakeLists.txt puts test_planning first too).
if(VERNACOPTER_BUILD_TOOLS)
  add_subdirectory(tools)
  # `vernacopter plan` (tools/vernacopter/plan.cpp) uses the HTTP backend when it is built. The
  # tool opens libcurl when it makes one (agent/curl_api.hpp): `solve` and the other commands
  # start without loading libcurl and its 30 libraries.
  if(TARGET vernacopter_http)
    target_link_libraries(vernacopter_cli PRIVATE vernacopter::json ${CMAKE_DL_LIBS})
    target_include_directories(vernacopter_cli SYSTEM PRIVATE
                               $<TARGET_PROPERTY:CURL::libcurl,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_definitions(vernacopter_cli PRIVATE VERNACOPTER_AGENT_HTTP=1
                                                       VERNACOPTER_CURL_DLOPEN=1)
  endif()
endif()
if(VERNACOPTER_PYTHON)
  add_subdirectory(python)
endif()
if(VERNACOPTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERNACOPTER_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(VERNACOPTER_BUILD_BENCHMARKS)
  # Built on request only (the scripts under benchmarks/ name their targets; `--target
  # benchmarks` builds all): they are measurements, not tests, and the whole-suite build (CI)
  # does not pay for them.
  add_subdirectory(benchmarks EXCLUDE_FROM_ALL)
endif()

if(VERNACOPTER_INSTALL)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/vernacopter)
  # One export set per dependency set: the package config loads a component's targets only
  # after finding what that component needs.
  install(TARGETS vernacopter EXPORT vernacopterTargets)
  install(DIRECTORY include/ ${VERNACOPTER_GENERATED_INCLUDE}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY share/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/vernacopter)
  install(EXPORT vernacopterTargets NAMESPACE vernacopter:: DESTINATION ${config_dir})
  install(DIRECTORY share/vernacopter/prompts share/vernacopter/corpus share/vernacopter/pages
          DESTINATION ${CMAKE_INSTALL_DATADIR}/vernacopter)
  if(TARGET vernacopter_json)
    install(TARGETS vernacopter_json EXPORT vernacopterJsonTargets)
    install(EXPORT vernacopterJsonTargets NAMESPACE vernacopter:: DESTINATION ${config_dir})
  endif()
  if(TARGET vernacopter_http)
    install(TARGETS vernacopter_http EXPORT vernacopterHttpTargets)
    install(EXPORT vernacopterHttpTargets NAMESPACE vernacopter:: DESTINATION ${config_dir})
  endif()
  configure_package_config_file(cmake/vernacopterConfig.cmake.in
    ${PROJECT_BINARY_DIR}/vernacopterConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/vernacopterConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/vernacopterConfig.cmake
                ${PROJECT_BINARY_DIR}/vernacopterConfigVersion.cmake DESTINATION ${config_dir})
endif()
