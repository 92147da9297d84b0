# Tests of the record piece: the CSV writers on real files.
ehagp_add_test(record_csv_writer_test csv_writer_test.cpp)
target_link_libraries(record_csv_writer_test PRIVATE ehagp_record)
