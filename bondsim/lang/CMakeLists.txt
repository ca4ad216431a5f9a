# lang/: model text -> tokens -> syntax tree, and the files a model imports.
add_library(bondsim_lang
  lexer.cpp
  parser.cpp
  program.cpp
)
target_include_directories(bondsim_lang PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_lang PUBLIC bondsim_diagnostics PRIVATE bondsim_layout)
bondsim_defaults(bondsim_lang)
