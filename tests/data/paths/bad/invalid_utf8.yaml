camera-path: 1
keys: été
