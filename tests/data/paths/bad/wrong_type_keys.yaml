camera-path: 1
keys: {t: 0}
