posable_add_test(editor_tests
  SOURCES session_file_test.cpp editing_session_test.cpp pose_transfer_test.cpp
    io_worker_test.cpp
  LIBS posable::editor TinyGLTF::TinyGLTF)
