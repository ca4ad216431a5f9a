# Language tests: lexer, parser, imports.
foreach(name lexer parser imports)
  add_executable(test_lang_${name} test_${name}.cpp)
  target_link_libraries(test_lang_${name} PRIVATE bondsim_lang GTest::gtest_main)
  target_include_directories(test_lang_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  bondsim_defaults(test_lang_${name})
  gtest_discover_tests(test_lang_${name} DISCOVERY_TIMEOUT 60)
endforeach()
