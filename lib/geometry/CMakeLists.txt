target_sources(aloft PRIVATE
  polygon.cpp
  line_of_sight.cpp)
