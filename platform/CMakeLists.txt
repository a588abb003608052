add_library(ubd_platform STATIC
  cpu_features.cpp
  arena.cpp
  clock.cpp
  file_map.cpp)
