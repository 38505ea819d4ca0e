# A key whose name holds control characters: the message shows them as \xNN
# and stays one line (it printed the raw CR; found by fuzz_path_loader).
camera-path: 1
"keys\r\n": []
