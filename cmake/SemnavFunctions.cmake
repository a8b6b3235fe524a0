function(semnav_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(SEMNAV_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(SEMNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Tests on whole real logs may shorten their workload under the sanitizers (10-20x slower).
  add_compile_definitions(SEMNAV_SANITIZED=1)
endif()

# One test executable per module (unity batches: the tests of a module share one instantiation of
# GoogleTest's and Eigen's templates, which was most of their compile time) and still one CTest entry
# per foo_test.cc (Cartographer's google_test() habit): the entry runs the module's executable
# filtered to the test suites that file declares. Suite names must therefore be unique within a
# module; a clash is a configure error.
function(semnav_add_module_tests module)
  set(sources ${ARGN})
  set(target ${module}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE semnav_testing GTest::gtest_main)
  semnav_set_warnings(${target})
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${SEMNAV_UNITY} UNITY_BUILD_BATCH_SIZE ${SEMNAV_UNITY_BATCH})
  set(seen_suites "")
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    file(STRINGS ${source} declarations REGEX "^(TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P)\\([A-Za-z0-9_]+,")
    set(suites "")
    foreach(declaration ${declarations})
      string(REGEX REPLACE "^[A-Z_]+\\(([A-Za-z0-9_]+),.*" "\\1" suite "${declaration}")
      list(APPEND suites ${suite})
    endforeach()
    list(REMOVE_DUPLICATES suites)
    if(NOT suites)
      message(FATAL_ERROR "${source}: no TEST(Suite, Name) found at the start of a line")
    endif()
    set(filter "")
    foreach(suite ${suites})
      if(suite IN_LIST seen_suites)
        message(FATAL_ERROR "${source}: test suite '${suite}' is also declared by another ${module} test file; "
                            "suite names must be unique within a module")
      endif()
      list(APPEND seen_suites ${suite})
      # Parameterised suites run as Prefix/Suite.Test/N.
      string(APPEND filter "${suite}.*:*/${suite}.*:")
    endforeach()
    string(REGEX REPLACE ":$" "" filter "${filter}")
    add_test(NAME ${name} COMMAND ${target} --gtest_filter=${filter} WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  endforeach()
endfunction()
