target_sources(tiplab PRIVATE
  estimation/differentiator.cpp
  estimation/filters.cpp
  estimation/noise.cpp
)
