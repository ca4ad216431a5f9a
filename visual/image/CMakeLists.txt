# PNG encoding (libpng) and the frame writer that runs it off the render thread.
add_library(bondsim_visual_image STATIC
  png_encode.cpp
  png_decode.cpp
  atomic_file.cpp
  frame_writer.cpp)
target_include_directories(bondsim_visual_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_image PUBLIC PNG::PNG Threads::Threads)
bondsim_defaults(bondsim_visual_image)
