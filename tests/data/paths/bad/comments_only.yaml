# A camera path file with nothing in it
# but comments.
