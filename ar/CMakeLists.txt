# posable::ar: camera pose sources (filled in with the AR work).
