saphari_unit_test(core
  SOURCES diagnostic_test.cpp atomic_file_test.cpp interner_test.cpp rng_test.cpp file_header_test.cpp
          exit_code_test.cpp sha256_test.cpp toml_table_test.cpp
  DEPENDS saphari::core)
