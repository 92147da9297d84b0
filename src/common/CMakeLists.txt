ehagp_add_piece(common SOURCES validate.cpp number_format.cpp field_error.cpp name_table.cpp random.cpp)
