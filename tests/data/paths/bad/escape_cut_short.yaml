# An escape cut short by the end of the file: yaml-cpp's mark lies past the
# end of the text; the error is at the end of the last line (found by fuzz_yaml).
camera-path: 1
keys: "\U0
