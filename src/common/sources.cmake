target_sources(tiplab PRIVATE
  common/input_error.cpp
  common/yaml_reader.cpp
  common/text_escape.cpp
  common/csv_table.cpp
)
