# tests/support/: header-only independent references the tests compare against
# (include them as "tests/support/<name>.h").  bondsim_test_support carries the include
# path and Eigen for them.
add_library(bondsim_test_support INTERFACE)
target_include_directories(bondsim_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_test_support INTERFACE Eigen3::Eigen)
