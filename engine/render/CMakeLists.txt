# posable::render: the OpenGL ES 3.0 / GL 3.3 renderer (filled in with the engine work).
