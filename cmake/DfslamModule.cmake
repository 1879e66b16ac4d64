# dfslam_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One static library per folder under src/ (DESIGN.md section 2), target df_NAME, with src/ on the
# include path so that headers are included as "core/se3.h".
function(dfslam_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(df_${name} STATIC ${ARG_SOURCES})
  else()
    add_library(df_${name} INTERFACE)  # header-only so far
    set(ARG_PUBLIC_DEPS INTERFACE ${ARG_PUBLIC_DEPS})
    set(ARG_PRIVATE_DEPS)
  endif()
  if(ARG_SOURCES)
    target_include_directories(df_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(df_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  else()
    target_include_directories(df_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(df_${name} ${ARG_PUBLIC_DEPS})
  endif()
  add_library(df::${name} ALIAS df_${name})
endfunction()

# dfslam_test(NAME SOURCES ... DEPS ...): one GoogleTest program per module, tests discovered by
# ctest, labelled with the module name so that `ctest -L core` runs one module's tests.
function(dfslam_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()  # a module whose tests are not written yet
  endif()
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    DFSLAM_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  # GOMP_SPINCOUNT as the dfslam program sets it for itself (apps/openmp_spin.h): under ctest -j2
  # libgomp's default spinning made two network-using tests slow each other down twentyfold.
  gtest_discover_tests(test_${name} PROPERTIES LABELS ${name} ENVIRONMENT GOMP_SPINCOUNT=${DFSLAM_GOMP_SPINCOUNT}
                       DISCOVERY_TIMEOUT 60)
endfunction()
