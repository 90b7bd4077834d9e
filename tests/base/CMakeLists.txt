posable_add_test(base_tests SOURCES atomic_file_test.cpp result_test.cpp LIBS posable::base)
