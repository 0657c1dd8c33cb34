target_sources(aloft PRIVATE
  road_network.cpp)
