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

# One executable and one CTest entry per foo_test.cc (Cartographer's google_test() habit).
function(semnav_add_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE semnav_testing GTest::gtest_main)
  semnav_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endfunction()
