# Found by fuzzing: a backslash before a two-byte UTF-8 character in a
# quoted key; yaml-cpp names only the first byte of it.
camera-path: 1
"keys\Ԣ lr": []
