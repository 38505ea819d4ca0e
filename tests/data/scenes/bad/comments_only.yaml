# a scene file with nothing in it
# (only comments)
